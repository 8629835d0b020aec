#pragma once
// Each sub-command of `rotorsweep` registers itself on the top-level CLI11 app. A command reports
// failure by throwing rs::cli::Exit with the process status it wants (2 bad input, 3 no solution).
#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>

#include "sweeps/spec/plan.hpp"
#include "sweeps/spec/shard_partition.hpp"

namespace rs::cli {

struct Exit : std::runtime_error {
  int status;
  Exit(int s, const std::string& what) : std::runtime_error(what), status(s) {}
};

void register_case_command(CLI::App& app);
void register_modes_command(CLI::App& app);
void register_section_command(CLI::App& app);
void register_keys_command(CLI::App& app);
void register_rom_command(CLI::App& app);
// run, validate, plan, inspect (argv is kept for the cube's provenance).
void register_run_commands(CLI::App& app, int argc, char** argv);
void register_merge_command(CLI::App& app, int argc, char** argv);
void register_slurm_command(CLI::App& app);

// The plan of a spec, with the tables its base configuration names checked (exit 2 naming the
// [base] line), and the cube of shard K of N when no -o names it: OUT.h5 -> OUT.shard-K-of-N.h5
// (cmd_run.cpp).
sweep::Plan load_checked_plan(const std::string& spec_path);
std::string shard_cube_name(const std::string& cube, const sweep::ShardId& s);

}  // namespace rs::cli
