#pragma once
// A cube opened read-only (no lock, no reserve, nothing written): its schema, provenance and case
// values, for `rotorsweep merge` (sweeps/runner/shard_merge.hpp). HDF5 lets several readers open a
// file that no writer holds.
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "results_schema/cube.hpp"

namespace rs::cube {

class CubeReader {
 public:
  // std::runtime_error naming the file when it is not a readable rotorsweep cube.
  explicit CubeReader(const std::string& path);
  CubeReader(CubeReader&&) noexcept;
  CubeReader& operator=(CubeReader&&) noexcept;
  ~CubeReader();

  const std::string& path() const;
  const Schema& schema() const;
  const std::string& schema_text() const;  // /provenance/schema as written
  // The global string attributes (plan_fingerprint, host, run_id, ...) and /provenance's datasets.
  std::string attribute(const std::string& name) const;  // "" when absent
  std::vector<std::pair<std::string, std::string>> attributes() const;
  std::string provenance(const std::string& dataset) const;  // config_toml, cmdline, libraries
  // case_status of every case, row-major over case_dims.
  std::vector<std::int8_t> case_status() const;
  // A per-case variable whole, row-major over its dims, as double (integers exactly; their fill
  // values as numbers).
  std::vector<double> numeric(const Variable& v) const;
  std::vector<std::string> strings(const Variable& v) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rs::cube
