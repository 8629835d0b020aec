// rotorsweep: batch engine for helicopter-rotor vibration studies. See README.md.
#include <iostream>
#include <stdexcept>
#include <string>

#include "engine/config/config_error.hpp"
#include "kernels/simd_archs.hpp"
#include "rotorsweep/version.hpp"
#include "sweeps/cli/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"rotorsweep: trimmed aeroelastic rotor cases and sweeps of them"};
  app.set_version_flag("--version",
                       std::string("rotorsweep ") + rs::kVersion + " (" + rs::kGitRevision + ")");
  app.require_subcommand(0, 1);
  rs::cli::register_case_command(app);
  rs::cli::register_modes_command(app);
  rs::cli::register_section_command(app);
  rs::cli::register_keys_command(app);
  rs::cli::register_rom_command(app);
  rs::cli::register_run_commands(app, argc, argv);
  rs::cli::register_merge_command(app, argc, argv);
  rs::cli::register_slurm_command(app);
  // A bad ROTORSWEEP_SIMD is refused before a command that computes starts (inside a sweep it would
  // fail every case). Help, the version and the commands that run no kernel (reading cubes and
  // specs, listing keys, the modes) do not look at it.
  bool computes = true, command_seen = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h" || a == "--version") computes = false;
    if (!command_seen && !a.empty() && a[0] != '-') {
      command_seen = true;
      if (a == "keys" || a == "modes" || a == "validate" || a == "plan" || a == "inspect" || a == "merge" ||
          a == "slurm")
        computes = false;
    }
  }
  if (computes) {
    try {
      rs::kernels::kernels_use_avx512();
    } catch (const std::invalid_argument& e) {
      std::cerr << "rotorsweep: " << e.what() << '\n';
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
    if (app.get_subcommands().empty()) {
      // The built-in default job: the default sweep (trimmed baseline at mu = 0.20 ... 0.35).
      const char* args[] = {"rotorsweep", "run"};
      CLI::App def{"default"};
      rs::cli::register_run_commands(def, argc, argv);
      def.parse(2, const_cast<char**>(args));
    }
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const rs::ConfigError& e) {
    std::cerr << "rotorsweep: " << e.what() << '\n';
    return 2;
  } catch (const rs::cli::Exit& e) {
    if (*e.what()) std::cerr << "rotorsweep: " << e.what() << '\n';
    return e.status;
  } catch (const std::exception& e) {
    std::cerr << "rotorsweep: internal error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
