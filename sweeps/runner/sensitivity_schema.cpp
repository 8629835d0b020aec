#include "sweeps/runner/sensitivity_schema.hpp"

#include <cmath>

#include "engine/control/control_layout.hpp"
#include "sweeps/runner/sensitivity_runs.hpp"

namespace rs::runner {

cube::Schema sensitivity_schema(const sweep::Plan& plan) {
  cube::Schema s = baseline_schema(plan);
  std::vector<std::string> out(control::kHubOutputNames.begin(), control::kHubOutputNames.end());
  std::vector<std::string> in(control::kControlInputNames.begin(), control::kControlInputNames.end());
  s.dimensions.push_back({"output", "", "N_b/rev hub load, cosine or sine part (z)", {}, out, 0});
  s.dimensions.push_back({"input", "", "control harmonic amplitude (u, seed 5.24)", {}, in, 0});
  std::vector<double> harmonics(control::kControlHarmonics.begin(), control::kControlHarmonics.end());
  s.dimensions.push_back({"control_harmonic", "1", "control harmonic N, per revolution", harmonics, {}, 0});
  auto add = [&](std::string name, std::vector<std::string> trailing, std::string units, std::string ln,
                 cube::Variable::Type type = cube::Variable::Type::f64) {
    add_case_variable(s, std::move(name), std::move(trailing), std::move(units), std::move(ln), type);
  };
  add("T", {"output", "input"}, "1",
      "sensitivity dz/du of the nondimensional N_b/rev hub loads to the control harmonics (per unit of full "
      "strength), at the point's trim");
  add("fd_step", {"input"}, "1", "finite-difference step of each control harmonic");
  add("fd_linearity", {"input"}, "1",
      "linearity diagnostic per input: |forward - central| / |central| difference of T's column (forward: "
      "half step against full step)");
  add("T_block_determinant", {"control_harmonic", "component"}, "1",
      "determinant of the 2 x 2 block of T for (control harmonic, hub-load component), seed 6.6-6.7");
  add("fd_revolutions", {}, "1", "revolutions of the perturbed runs");
  add("fd_wall_time_s", {}, "s", "wall-clock time of the perturbed runs, summed");
  s.attributes.push_back(
      {"fd_stencil", plan.base.control.fd_stencil == FdStencil::central ? "central" : "forward"});
  s.attributes.push_back({"fd_runs_per_point", std::to_string(sweep::sensitivity_runs(plan.base))});
  s.attributes.push_back({"T_layout",
                          "T[output, input] = dz_output / du_input; outputs Fx4c..Mz4s, inputs "
                          "u2c..u5s (DESIGN.md 4); trim held at the base control's"});
  return s;
}

void add_sensitivity_record(CaseRecord& rec, const SensitivityPoint::Assembled& a) {
  const double nan = NAN;
  const int nz = control::kHubOutputs, nu = control::kControlInputs;
  std::vector<double> T(nz * nu, nan), step(nu, nan), lin(nu, nan), det(4 * 6, nan);
  if (a.ok) {
    for (int i = 0; i < nz; ++i)
      for (int j = 0; j < nu; ++j) T[i * nu + j] = a.fd.T(i, j);
    for (int j = 0; j < nu; ++j) {
      step[j] = a.fd.steps[j];
      lin[j] = a.fd.linearity.size() == nu ? a.fd.linearity[j] : nan;
    }
    for (int h = 0; h < 4; ++h)
      for (int c = 0; c < 6; ++c) det[h * 6 + c] = a.determinants(h, c);
  }
  rec.numeric.push_back({"T", T});
  rec.numeric.push_back({"fd_step", step});
  rec.numeric.push_back({"fd_linearity", lin});
  rec.numeric.push_back({"T_block_determinant", det});
  rec.numeric.push_back({"fd_revolutions", {static_cast<double>(a.revolutions)}});
  rec.numeric.push_back({"fd_wall_time_s", {a.wall_s}});
}

}  // namespace rs::runner
