#pragma once
// The sweep tests' plans: a spec's text written to a scratch file and planned, and every case id of a
// plan (what a fresh run computes).
#include <fstream>
#include <numeric>
#include <string>
#include <vector>

#include "sweeps/spec/sweep_spec.hpp"
#include "tests/support/scratch_path.hpp"

namespace rs::test {

inline sweep::Plan plan_of(const std::string& text, const std::string& name) {
  const auto path = scratch_path(name);
  std::ofstream(path) << text;
  return sweep::make_plan(sweep::load_sweep_spec(path.string()));
}

inline std::vector<std::size_t> all_ids(const sweep::Plan& p) {
  std::vector<std::size_t> ids(p.size());
  std::iota(ids.begin(), ids.end(), std::size_t{0});
  return ids;
}

}  // namespace rs::test
