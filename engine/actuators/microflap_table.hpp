#pragma once
// The microflap's aerodynamic increments at full deployment as functions of the Mach number
// (seed §5.3; the seed gives no numbers for them). At deflection delta the increments are
// (delta / delta_max) times these: linear in delta (physics-defaults.md "Microflap", E).
//
// Table (CSV, docs/microflap_table.md): '#' comment lines, then the header
//   mach,dcl_full,dcm_full,dcd_full
// (each column exactly once, any order, no others) and one row per Mach number, strictly increasing.
// Between rows the increments are interpolated linearly in M; outside the rows they are the first or
// last row's (clamped). Errors are rs::ConfigError "file:line: column 'name': what".
#include <string>
#include <vector>

namespace rs::actuators {

struct MicroflapIncrements {
  double dcl = 0.0, dcm = 0.0, dcd = 0.0;  // at full deployment; C_m about the quarter chord, nose up
};

class MicroflapTable {
 public:
  MicroflapTable() = default;  // no rows: evaluate() gives zeros
  // path empty: the built-in estimate (ESTIMATE, not the seed's data): dC_l = +0.30, dC_m = -0.06,
  // dC_d = +0.005 at every M, from the general Gurney-flap literature (1-2 %c flaps add ~0.2-0.4 to C_l).
  static MicroflapTable load(const std::string& path);
  static MicroflapTable parse(const std::string& csv_text, const std::string& source_name);

  // Increments at full deployment at Mach number mach (linear in M, clamped to the rows). No allocation.
  MicroflapIncrements evaluate(double mach) const;

  const std::string& source() const { return source_; }  // "built-in estimate" or the file path
  bool is_builtin() const { return builtin_; }
  int rows() const { return static_cast<int>(mach_.size()); }

 private:
  std::string source_;
  bool builtin_ = false;
  std::vector<double> mach_;
  std::vector<MicroflapIncrements> inc_;
};

}  // namespace rs::actuators
