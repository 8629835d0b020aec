// `rotorsweep run|validate|plan|inspect`: sweeps of cases into result cubes (README "Sweeps").
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <vector>

#include "engine/case/table_check.hpp"
#include "engine/config/table_files.hpp"
#include "results_schema/cube.hpp"
#include "sweeps/cli/commands.hpp"
#include "sweeps/cli/mpi_session.hpp"
#include "sweeps/runner/run_outputs.hpp"
#include "sweeps/runner/run_status.hpp"
#include "sweeps/runner/shard_merge.hpp"
#include "sweeps/runner/stop_signals.hpp"
#include "sweeps/runner/sweep_runner.hpp"
#include "sweeps/spec/plan.hpp"

namespace rs::cli {
namespace {

// The built-in default sweep: the trimmed baseline at the seed's four advance ratios.
constexpr const char* kDefaultSpec =
    R"(# rotorsweep built-in default sweep: trimmed baseline, seed's advance ratios
[sweep]
name = "default-baseline"
study = "baseline"
output = "rotorsweep-default.h5"

[axes]
"flight.mu" = [0.20, 0.25, 0.30, 0.35]
)";

std::string default_spec_path() {
  const auto p = std::filesystem::temp_directory_path() / "rotorsweep-default-sweep.toml";
  std::ofstream(p) << kDefaultSpec;
  return p.string();
}

// An output must not overwrite what the run reads: the spec, its list file, its tables.
void check_not_an_input(const std::string& output, const std::string& what, const sweep::Plan& plan,
                        const std::string& spec) {
  if (output.empty()) return;
  namespace fs = std::filesystem;
  std::vector<std::pair<std::string, std::string>> inputs;
  if (!spec.empty()) inputs.push_back({"the spec", spec});
  if (!plan.spec.list_file.empty()) inputs.push_back({"the list file", plan.spec.list_file});
  for (const auto& t : rs::table_files(plan.base)) inputs.push_back({std::string(t.key), t.path});
  std::error_code ec;
  for (const auto& [name, path] : inputs)
    if (fs::exists(output, ec) && fs::equivalent(output, path, ec))
      throw Exit(2, what + " '" + output + "' is " + name + " of this run: choose another file");
}

struct RunArgs {
  std::string spec, cube, events;
  int threads = 0, retry = 0;
  double snapshot_s = runner::kDefaultSnapshotSeconds;
  bool resume = false, rerun_failed = false, mpi = false;
  std::string shard;
};

}  // namespace

// The plan of a spec, with the tables its base configuration names loaded once: a missing or malformed
// table is a bad spec (naming the [base] line), not a failure of every case.
sweep::Plan load_checked_plan(const std::string& spec_path) {
  try {
    sweep::Plan plan = sweep::make_plan(sweep::load_sweep_spec(spec_path));
    rs::check_table_files(plan.base, [&](std::string_view key) {
      const auto it = plan.spec.base_where.find(std::string(key));
      return it != plan.spec.base_where.end() ? it->second : spec_path + ": [base]";
    });
    return plan;
  } catch (const std::invalid_argument& e) {
    throw Exit(2, e.what());
  }  // rs::ConfigError (file:line:col messages) reaches main, which exits with status 2
}

// The cube of shard K of N when no -o names it: OUT.h5 -> OUT.shard-K-of-N.h5.
std::string shard_cube_name(const std::string& cube, const sweep::ShardId& s) {
  const std::string tag = ".shard-" + std::to_string(s.index) + "-of-" + std::to_string(s.count);
  const std::size_t dot = cube.rfind('.');
  const std::size_t slash = cube.rfind('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return cube + tag + ".h5";
  return cube.substr(0, dot) + tag + cube.substr(dot);
}

namespace {

void print_cube(const std::string& cube) {
  std::printf("cube: %s\n", cube.c_str());
  std::printf("open it with: python3 -c \"import xarray; print(xarray.open_dataset('%s'))\"\n", cube.c_str());
}

// `run --mpi` after the outputs are named (mpi_session.hpp): this rank's shard, then every rank's
// status gathered, and rank 0's merge when all finished. Every rank ends with the same status; no
// rank leaves a collective call early, whatever its run threw.
void run_ranks(const sweep::Plan& plan, const runner::RunOptions& o, const MpiSession& mpi,
               const std::string& merged, const std::string& cmdline) {
  int status = 0;
  std::string message;
  try {
    status = runner::run(plan, o);
  } catch (const std::exception& e) {
    status = 2;
    message = e.what();
  }
  const int worst = mpi.max_over_ranks(status);
  if (worst == 0) {
    int merge_status = 0;
    const std::string out = runner::resolve_output_path(merged);
    if (mpi.rank() == 0) {
      std::vector<std::string> shards;
      for (int k = 0; k < mpi.size(); ++k)
        shards.push_back(runner::resolve_output_path(shard_cube_name(merged, {k, mpi.size()})));
      try {
        const runner::MergeReport rep = runner::merge_shards(out, shards, {false, cmdline});
        merge_status = rep.exit_status();
        if (merge_status != 0) message = rep.text();
      } catch (const std::exception& e) {
        merge_status = 2;
        message = std::string("merge: ") + e.what();
      }
    }
    status = mpi.from_rank0(merge_status);
    if (status == 0) {
      if (mpi.rank() == 0) print_cube(out);
      return;
    }
  } else {
    status = worst;
  }
  if (status == runner::kExitInterrupted)
    throw Exit(status, "interrupted: resubmit the same mpirun command with --resume");
  throw Exit(status, !message.empty()
                         ? "rank " + std::to_string(mpi.rank()) + ": " + message
                         : "rank " + std::to_string(mpi.rank()) + ": another rank failed (status " +
                               std::to_string(status) + "); its message is in the job's output");
}

}  // namespace

void register_run_commands(CLI::App& app, int argc, char** argv) {
  auto a = std::make_shared<RunArgs>();
  std::string cmdline;
  for (int i = 0; i < argc; ++i) cmdline += (i ? " " : "") + std::string(argv[i]);
  auto* run =
      app.add_subcommand("run", "run a sweep spec into a result cube (no SPEC: the built-in default sweep)");
  run->add_option("spec", a->spec, "sweep spec (TOML)");
  run->add_option("-o,--output", a->cube, "cube path (default: the spec's [sweep] output)");
  run->add_option("--threads", a->threads, "worker threads (default: the spec's, else all cores)")
      ->check(CLI::Range(1, runner::kMaxThreads));
  run->add_flag("--resume", a->resume, "continue a killed or interrupted run of the same spec");
  run->add_flag("--rerun-failed", a->rerun_failed, "recompute only the cases recorded as failed");
  run->add_option("--retry", a->retry, "extra attempts for a failed case (0-100)")
      ->check(CLI::Range(0, runner::kMaxRetry));
  run->add_option("--events", a->events, "write case events as JSON lines to this file");
  run->add_option("--snapshot-every", a->snapshot_s,
                  "seconds between readable copies of the cube (CUBE.snapshot) while it runs; 0: none")
      ->check(CLI::Range(0.0, 1e9));
  run->add_option(
      "--shard", a->shard,
      "run shard K/N of the plan (K = 0 .. N-1; balanced by the plan's cost estimate; its own "
      "cube, SPEC_OUTPUT.shard-K-of-N.h5 unless -o, and journal; join them with `rotorsweep merge`)");
  run->add_flag("--mpi", a->mpi,
                "under mpirun: rank K of N runs shard K/N into its shard cube beside the cube (-o or the "
                "spec's output), then rank 0 merges them into it; --resume continues every shard");
  run->callback([a, cmdline] {
    const runner::StopSignals signals;  // from here on a stop signal is a stop (exit 10), not a death
    const bool builtin = a->spec.empty();
    // The default job can be run again: it continues (or just reports) its own cube.
    const sweep::Plan plan = load_checked_plan(builtin ? default_spec_path() : a->spec);
    if (!std::isfinite(a->snapshot_s) || (a->snapshot_s != 0.0 && a->snapshot_s < 0.1)) {
      char v[32];
      std::snprintf(v, sizeof v, "%g", a->snapshot_s);
      throw Exit(2, "--snapshot-every " + std::string(v) + ": 0 (none) or at least 0.1 s");
    }
    runner::RunOptions o;
    if (!a->shard.empty()) {
      if (a->mpi) throw Exit(2, "--mpi and --shard: under --mpi the ranks are the shards; give one of them");
      try {
        o.shard = sweep::parse_shard(a->shard);
      } catch (const std::invalid_argument& e) {
        throw Exit(2, e.what());
      }
    }
    // Under --mpi every rank runs its shard beside the one cube the ranks then merge into.
    const std::string merged = a->cube.empty() ? plan.spec.output : a->cube;
    std::optional<MpiSession> mpi;
    if (a->mpi) {
      mpi.emplace();
      o.shard = sweep::ShardId{mpi->rank(), mpi->size()};
    }
    const std::string named = a->cube.empty() && o.shard ? shard_cube_name(plan.spec.output, *o.shard)
                              : mpi                      ? shard_cube_name(a->cube, *o.shard)
                              : a->cube.empty()          ? plan.spec.output
                                                         : a->cube;
    o.cube = runner::resolve_output_path(named);
    if (mpi) {
      const std::string out = runner::resolve_output_path(merged);
      check_not_an_input(out, "the cube", plan, builtin ? std::string() : a->spec);
      if (std::filesystem::exists(out))
        throw Exit(a->resume ? 0 : 2, a->resume
                                          ? "'" + out + "' is the merged cube of this job: nothing to resume"
                                          : "'" + out +
                                                "' exists: the merged cube of an earlier --mpi run; "
                                                "move it aside to run again");
      if (!a->events.empty()) a->events = shard_cube_name(a->events, *o.shard);
    }
    check_not_an_input(a->events, "--events", plan, builtin ? std::string() : a->spec);
    check_not_an_input(o.cube, "the cube", plan, builtin ? std::string() : a->spec);
    o.threads = a->threads;
    o.resume = a->resume || (builtin && std::filesystem::exists(o.cube + ".journal"));
    o.rerun_failed = a->rerun_failed;
    o.retry = a->retry;
    o.events = a->events;
    o.snapshot_s = a->snapshot_s;
    o.cmdline = cmdline;
    int status = 0;
    if (mpi) {
      run_ranks(plan, o, *mpi, merged, cmdline);
      return;
    }
    try {
      status = runner::run(plan, o);
    } catch (const std::invalid_argument& e) {
      throw Exit(2, e.what());
    } catch (const std::runtime_error& e) {
      throw Exit(2, e.what());
    }
    std::printf("cube: %s\n", o.cube.c_str());
    std::printf("open it with: python3 -c \"import xarray; print(xarray.open_dataset('%s'))\"\n",
                o.cube.c_str());
    if (status == runner::kExitInterrupted)
      throw Exit(status, "interrupted: resubmit the same command with --resume");
  });

  auto* val = app.add_subcommand("validate", "check a sweep spec without running it");
  val->add_option("spec", a->spec, "sweep spec (TOML)")->required();
  val->callback([a] {
    const sweep::Plan plan = load_checked_plan(a->spec);
    std::printf("%s: valid, %zu cases\n", a->spec.c_str(), plan.size());
  });

  auto* pl =
      app.add_subcommand("plan", "print a sweep's cases, shared prerequisites, run time and cube size");
  pl->add_option("spec", a->spec, "sweep spec (TOML)")->required();
  auto shards = std::make_shared<int>(0);
  pl->add_option("--shards", *shards, "also print how `run --shard K/N` splits the plan into N shards")
      ->check(CLI::Range(1, sweep::kMaxShards));
  pl->callback([a, shards] {
    const sweep::Plan plan = load_checked_plan(a->spec);
    std::printf("%s", sweep::describe_plan(plan).c_str());
    if (*shards > 0) std::printf("%s", sweep::describe_shards(plan, *shards).c_str());
  });

  auto* in = app.add_subcommand("inspect", "print a cube's axes, completion, failures and summary numbers");
  in->add_option("cube", a->cube, "result cube (HDF5)")->required();
  in->callback([a] {
    try {
      if (const auto busy = runner::describe_run_in_progress(a->cube)) {
        std::printf("%s", busy->c_str());
        return;
      }
      std::printf("%s", cube::describe(cube::inspect_cube(a->cube)).c_str());
    } catch (const std::runtime_error& e) {
      throw Exit(2, e.what());
    }
  });
}

}  // namespace rs::cli
