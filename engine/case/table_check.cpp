#include "engine/case/table_check.hpp"

#include "engine/actuators/afc_schedule.hpp"
#include "engine/actuators/microflap_table.hpp"
#include "engine/aero/rfa_table.hpp"
#include "engine/aero/static_airfoil.hpp"
#include "engine/config/config_error.hpp"
#include "engine/config/input_file.hpp"
#include "engine/config/table_files.hpp"
#include "engine/structure/mass_distribution.hpp"
#include "engine/structure/stiffness_distribution.hpp"

namespace rs {

void check_table_files(const CaseConfig& cfg, const std::function<std::string(std::string_view key)>& where) {
  for (const auto& f : table_files(cfg)) {
    try {
      if (f.key == "aero.rfa_table") {
        (void)aero::RfaTable::load(f.path);
      } else if (f.key == "aero.airfoil_table") {
        (void)aero::StaticAirfoil(aero::C81Table::load(f.path), cfg.aero.airfoil_fit_min_deg,
                                  cfg.aero.airfoil_fit_max_deg, f.path);
      } else if (f.key == "blade.stiffness_table") {
        (void)structure::StiffnessDistribution::load(f.path, cfg.rotor.root_offset);
      } else if (f.key == "blade.mass_table") {
        (void)structure::MassDistribution::load(f.path, cfg.rotor.root_offset);
      } else if (f.key == "actuator.afc_table") {
        (void)actuators::AfcSchedule::load(f.path);
      } else if (f.key == "actuator.microflap_table") {
        (void)actuators::MicroflapTable::load(f.path);
      } else {
        // A string key without a loader here: at least it must be a readable file.
        (void)read_input_file(f.path, kMaxTableFileBytes, std::string(f.key));
      }
    } catch (const ConfigError& e) {
      throw ConfigError(where(f.key) + ": " + std::string(f.key) + " = '" + f.path + "': " + e.what());
    }
  }
}

}  // namespace rs
