// Writes a small demo cube for the interop test: cube_demo OUT.h5 [grid|sampled]
// Grid: mu (3) x phase_offset (4); cases (0,*) and (1,0..1) ok, (1,2) failed, the rest pending; case (0,0) is
// written twice (the second write wins), and case (1,1) is written after a reopen (resume).
#include <cstdio>
#include <exception>
#include <string>

#include "results_schema/cube.hpp"

namespace {
using namespace rs::cube;

std::vector<std::pair<std::string, std::vector<double>>> ok_case(double id, double mu, double phase) {
  std::vector<double> h(12), hnd(12), mean(6);
  for (int i = 0; i < 12; ++i) {
    hnd[i] = 1e-4 * (i + 1) * mu + 1e-6 * phase;
    h[i] = 1000.0 * hnd[i];
  }
  for (int i = 0; i < 6; ++i) mean[i] = 10.0 * i + mu;
  return {{"hub_loads_4p_nd", hnd},
          {"hub_loads_4p", h},
          {"hub_loads_mean", mean},
          {"vibration_objective_nd", {mu + phase / 1000.0}},
          {"CT", {0.005 + 0.001 * mu}},
          {"rotor_power_kw", {300.0 + 100.0 * mu}},
          {"trim", {8.0 + mu, 1.5, -2.0 - mu}},
          {"revolutions", {12.0}},
          {"wall_time_s", {0.25}},
          {"case_status", {kStatusOk}},
          {"case_id", {id}}};
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: cube_demo OUT.h5 [grid|sampled]\n");
    return 2;
  }
  const std::string out = argv[1];
  const std::string mode = argc > 2 ? argv[2] : "grid";
  try {
    Dimension mu{"mu", "1", "advance ratio", {0.1, 0.2, 0.3}, {}, 0};
    Dimension ph{"phase_offset", "degree", "actuation phase offset", {0, 90, 180, 270}, {}, 0};
    Provenance prov{"[sweep]\nname = \"demo\"\n# é unicode\n",
                    "cube_demo " + out,
                    "demo-host",
                    "2024-01-01T00:00:00Z",
                    "0.1.0",
                    "abc123",
                    "demo",
                    "fp-demo",
                    "run-demo",
                    {}};
    const std::vector<std::string> trim_vars{"theta_0", "theta_1c", "theta_1s"};
    if (mode == "grid") {
      {
        auto w = CubeWriter::create(out, rotor_sweep_schema({mu, ph}, std::nullopt, trim_vars), prov);
        std::size_t k = 0;
        for (std::size_t j = 0; j < 4; ++j) {
          std::size_t idx[2] = {0, j};
          w.write_case(idx, ok_case(static_cast<double>(j), 0.1, 90.0 * j), {});
          ++k;
        }
        std::size_t idx00[2] = {0, 0};
        w.write_case(idx00, ok_case(0, 0.1, 45.0), {});  // overwrite
        std::size_t idx10[2] = {1, 0};
        w.write_case(idx10, ok_case(4, 0.2, 0.0), {});
        std::size_t idx12[2] = {1, 2};
        w.write_case(idx12, {{"case_status", {kStatusFailed}}, {"case_id", {6}}, {"wall_time_s", {1.5}}},
                     {{"error_message", "trim diverged"}});
        w.flush();
      }
      auto w = CubeWriter::open(out);
      std::size_t idx11[2] = {1, 1};
      w.write_case(idx11, ok_case(5, 0.2, 90.0), {});
      w.set_attribute("finished_utc", "2024-01-01T00:01:00Z");
      w.flush();
    } else {
      auto w = CubeWriter::create(out, rotor_sweep_schema({mu, ph}, std::size_t{5}, trim_vars), prov);
      for (std::size_t c = 0; c < 4; ++c) {
        auto v = ok_case(static_cast<double>(c), 0.1 + 0.05 * c, 30.0 * c);
        v.push_back({"mu", {0.1 + 0.05 * c}});
        v.push_back({"phase_offset", {30.0 * c}});
        std::size_t idx[1] = {c};
        w.write_case(idx, v, {});
      }
      w.flush();
    }
    std::fputs(describe(inspect_cube(out)).c_str(), stdout);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cube_demo: %s\n", e.what());
    return 1;
  }
  return 0;
}
