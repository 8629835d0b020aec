#include "sweeps/runner/sweep_runner.hpp"

#include <oneapi/tbb/flow_graph.h>
#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/info.h>
#include <oneapi/tbb/version.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <type_traits>

#include "engine/config/config_loader.hpp"
#include "engine/config/table_files.hpp"
#include "engine/tsan_annotations.hpp"
#include "kernels/simd_archs.hpp"
#include "rotorsweep/version.hpp"
#include "sweeps/runner/baseline_schema.hpp"
#include "sweeps/runner/closed_loop_schema.hpp"
#include "sweeps/runner/closed_loop_study.hpp"
#include "sweeps/runner/journal.hpp"
#include "sweeps/runner/open_loop_schema.hpp"
#include "sweeps/runner/prerequisites.hpp"
#include "sweeps/runner/progress.hpp"
#include "sweeps/runner/run_outputs.hpp"
#include "sweeps/runner/sensitivity_runs.hpp"
#include "sweeps/runner/sensitivity_schema.hpp"
#include "sweeps/runner/stop_signals.hpp"
#include "sweeps/spec/case_cost.hpp"

namespace rs::runner {
namespace {

cube::Schema study_schema(const sweep::Plan& plan) {
  switch (plan.spec.study) {
    case sweep::Study::open_loop:
      return open_loop_schema(plan);
    case sweep::Study::sensitivity:
      return sensitivity_schema(plan);
    case sweep::Study::closed_loop:
      return closed_loop_schema(plan);
    case sweep::Study::baseline:
      break;
  }
  return baseline_schema(plan);
}

}  // namespace

std::string shard_fingerprint(const std::string& plan_fingerprint, const sweep::ShardId& shard) {
  return plan_fingerprint + "/shard-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count);
}

int run(const sweep::Plan& plan, const RunOptions& opt) {
  namespace flow = oneapi::tbb::flow;
  if (opt.retry < 0 || opt.retry > kMaxRetry)
    throw std::invalid_argument("--retry " + std::to_string(opt.retry) +
                                ": must be >= 0 and <= " + std::to_string(kMaxRetry));
  if (opt.threads < 0 || opt.threads > kMaxThreads)
    throw std::invalid_argument("--threads " + std::to_string(opt.threads) +
                                ": must be >= 1 and <= " + std::to_string(kMaxThreads));
  // Before anything is created: a stop signal while the outputs are made lets them be made whole,
  // then the run ends with nothing computed (exit 10, resumable). The command installs them earlier
  // still, before it reads the spec (stop_signals.hpp).
  StopSignals signals;
  auto stop_requested = [] { return StopSignals::requested(); };

  const bool open_loop = plan.spec.study == sweep::Study::open_loop;
  const bool sensitivity = plan.spec.study == sweep::Study::sensitivity;
  const bool closed_loop = plan.spec.study == sweep::Study::closed_loop;
  const std::size_t runs_per_case = sensitivity ? sweep::sensitivity_runs(plan.base) : 1;
  OutputRequest request;
  request.cube = opt.cube;
  request.events = opt.events;
  request.cmdline = opt.cmdline;
  request.continuing = opt.resume || opt.rerun_failed;
  request.rerun_failed = opt.rerun_failed;
  {
    std::string files;
    for (const auto& f : table_files(plan.base))
      files += (files.empty() ? "" : ", ") + std::string(f.key) + " '" + f.path + "'";
    if (!plan.spec.list_file.empty())
      files += (files.empty() ? "" : ", ") + ("the list file '" + plan.spec.list_file + "'");
    request.plan_inputs = files.empty() ? "the spec or the engine version"
                                        : "the spec, the engine version or a file it names (" + files + ")";
    if (opt.shard) request.plan_inputs += ", or --shard";
  }
  request.plan_size = plan.size();
  request.schema = study_schema(plan);
  request.kernels_matter = uses_free_wake(plan);
  cube::Provenance& prov = request.provenance;
  prov.config_toml = plan.spec.text;
  prov.cmdline = opt.cmdline;
  prov.host = host_name();
  prov.started_utc = utc_now();
  prov.engine_version = kVersion;
  prov.git_revision = kGitRevision;
  prov.libraries = std::string("oneTBB ") + TBB_runtime_version() + "; kernels " + kernels::kernel_arch();
  prov.plan_fingerprint = opt.shard ? shard_fingerprint(plan.fingerprint, *opt.shard) : plan.fingerprint;
  // The spec text is in /provenance/config_toml; the base configuration every point started from,
  // fully resolved (every key), goes beside it.
  prov.attributes = {{"resolved_base_toml", to_toml(plan.base)}};
  // A shard's cases (all of the plan's without --shard).
  std::vector<bool> mine(plan.size(), !opt.shard);
  std::size_t shard_size = plan.size();
  if (opt.shard) {
    const sweep::ShardPartition part = sweep::partition_shards(plan, opt.shard->count);
    const auto& ids = part.cases[static_cast<std::size_t>(opt.shard->index)];
    for (const std::size_t id : ids) mine[id] = true;
    shard_size = ids.size();
    prov.attributes.push_back(
        {"shard", std::to_string(opt.shard->index) + "/" + std::to_string(opt.shard->count)});
    prov.attributes.push_back({"shard_cases", std::to_string(shard_size)});
  }

  RunOutputs outputs = open_outputs(request);
  for (const auto& note : outputs.notes) std::fprintf(stderr, "rotorsweep: %s\n", note.c_str());
  cube::CubeWriter& writer = outputs.writer;
  Journal& journal = outputs.journal;

  // What to compute: everything not committed; with --rerun-failed, also the committed failures.
  std::vector<std::size_t> to_run;
  to_run.reserve(plan.size());
  std::size_t already = 0;
  for (std::size_t id = 0; id < plan.size(); ++id) {
    if (!mine[id]) continue;
    const auto it = outputs.committed.find(id);
    if (it == outputs.committed.end())  // --rerun-failed: its failures are no longer committed
      to_run.push_back(id);
    else
      ++already;
  }

  int threads = opt.threads > 0 ? opt.threads : plan.spec.threads;
  if (threads <= 0) threads = oneapi::tbb::info::default_concurrency();
  oneapi::tbb::global_control gc(oneapi::tbb::global_control::max_allowed_parallelism, threads);
  Progress progress(shard_size, already, outputs.events.get());
  // An output that cannot be written (a full disk): the intake and the solvers stop as after a
  // signal, the writer takes no more, and the run ends with what was committed (exit 2).
  std::atomic<bool> io_stop{false};
  std::optional<cube::CubeIoError> io_error;
  auto stopping = [&] { return stop_requested() || io_stop; };

  // Cases of one prerequisite run together, after it; case ids stay the plan's (the writer writes by
  // id), only the order of execution changes. The groups start costliest first (case_cost.hpp).
  const sweep::PrerequisiteGroups groups = sweep::group_by_prerequisite(plan, to_run);
  const std::vector<std::size_t> group_order = sweep::costliest_first(plan, groups);
  // Messages are plain pointers and indices (trivially copyable), so that TBB's copies of them are
  // not instrumented accesses a ThreadSanitizer build would report (tsan_annotations.hpp). The
  // prerequisites live in `held` until the run ends; an outcome is owned by the writer once it
  // receives it.
  std::deque<std::shared_ptr<Prerequisite>> held;  // appended by the (serial) intake only
  struct CaseWork {
    std::size_t id;
    Prerequisite* prerequisite;
    std::size_t run = 0;  // sensitivity: which perturbed run of the point
  };
  static_assert(std::is_trivially_copyable_v<CaseWork>);

  actuators::TableCache tables;  // loaded once, read by every case (a pure function of its file)
  flow::graph g;
  std::size_t next = 0;
  flow::input_node<Prerequisite*> intake(g, [&](oneapi::tbb::flow_control& fc) -> Prerequisite* {
    const TsanBody order(&g);
    if (stopping() || next >= groups.size()) {
      fc.stop();
      return nullptr;
    }
    const std::size_t group = group_order[next];
    auto p = std::make_shared<Prerequisite>();
    p->first = groups.cases.data() + groups.starts[group];
    p->last = groups.cases.data() + groups.starts[group + 1];
    p->key = sweep::prerequisite_key(plan, sweep::point(plan, *p->first));
    p->shared = groups.shared(group);
    p->runs_per_case = runs_per_case;
    ++next;
    held.push_back(p);
    return p.get();
  });
  // Prerequisites ahead of their cases are bounded too: each holds its result (trim, Jacobian,
  // state) until the writer has its last case.
  const auto bound = static_cast<std::size_t>(2 * threads);
  flow::limiter_node<Prerequisite*> ahead(g, bound);
  flow::function_node<Prerequisite*, Prerequisite*> trimming(g, flow::unlimited, [&](Prerequisite* p) {
    const TsanBody order(&g);
    if (stopping() || !p->shared) return p;  // stopping: its cases will be skipped
    compute_prerequisite(plan, *p, opt.retry, &tables);
    if (closed_loop) identify_sensitivity(*p, &tables);
    progress.prerequisite(p->key, p->cases(), p->error, p->result ? p->result->revolutions : 0, p->wall_s);
    return p;
  });
  using Expand = flow::multifunction_node<Prerequisite*, std::tuple<CaseWork>>;
  Expand expand(g, flow::unlimited, [&g](Prerequisite* p, Expand::output_ports_type& out) {
    const TsanBody order(&g);
    for (const std::size_t* c = p->first; c != p->last; ++c)
      for (std::size_t r = 0; r < p->runs_per_case; ++r) {
        tsan_release(&g);  // the receiving body may start before this one ends
        std::get<0>(out).try_put(CaseWork{*c, p, r});
      }
  });
  flow::queue_node<CaseWork> waiting(g);
  // Bounded in flight: memory stays flat whatever the number of cases.
  flow::limiter_node<CaseWork> limiter(g, bound);
  // Returns a new outcome, or null for a case skipped after a stop.
  flow::function_node<CaseWork, Outcome*> solver(g, flow::unlimited, [&](const CaseWork& w) -> Outcome* {
    const TsanBody order(&g);
    const std::shared_ptr<Prerequisite> p = w.prerequisite->shared_from_this();
    // After a stop signal only what is already computed is committed: a case that is its own,
    // trimmed prerequisite costs nothing more.
    const bool free = p->result && sweep::is_own_prerequisite(plan, sweep::point(plan, w.id));
    if ((stop_requested() && !free) || io_stop) return nullptr;
    if (w.run == 0) progress.started(w.id);
    if (sensitivity) {
      auto o = std::make_unique<Outcome>();
      o->point = sweep::point(plan, w.id);
      o->prerequisite = p;
      o->start = kStartFromPrerequisite;
      o->run = std::make_shared<const RunOutcome>(compute_sensitivity_run(w.id, *p, w.run, &tables));
      return o.release();
    }
    if (closed_loop) return std::make_unique<Outcome>(compute_closed_loop_case(plan, w.id, p)).release();
    return std::make_unique<Outcome>(compute_case(plan, w.id, p, opt.retry, &tables)).release();
  });
  double writer_s = 0.0;  // time in the serial writer (cube, flush, journal): its share of the wall time
  const auto run_start = std::chrono::steady_clock::now();
  // Commits are grouped: cases written since the last commit are flushed into the cube, then journaled
  // and reported, at most every 0.2 s (and at the end). A slow case is committed as soon as it is
  // written; thousands of fast ones do not pay a flush and an fsync each.
  struct Done {
    std::size_t id;
    std::vector<std::size_t> index;  // along the cube's case dims
    int status, start;
    double wall;
    std::string error, note;
  };
  std::vector<Done> uncommitted;
  std::size_t written = 0;
  auto last_commit = std::chrono::steady_clock::now();
  const std::string snapshot_path = opt.cube + ".snapshot";
  bool snapshots = opt.snapshot_s > 0;
  auto last_snapshot = last_commit;
  auto io_failed = [&](const cube::CubeIoError& e) {
    if (!io_error) io_error = e;
    io_stop = true;
    uncommitted.clear();
  };
  auto commit = [&] {
    if (uncommitted.empty() || io_stop) return;
    const auto w0 = std::chrono::steady_clock::now();
    std::vector<std::pair<std::size_t, int>> lines;
    for (const auto& d : uncommitted) lines.push_back({d.id, d.status});
    // A case's values are synced before its case_status is written, and its status before its
    // journal line: a status other than pending in the cube, as a line in the journal, proves the
    // values are whole on disk, whatever moment a kill or a power loss came (a resume relies on it).
    try {
      writer.sync();
      for (const auto& d : uncommitted) writer.write_status(d.index, static_cast<std::int8_t>(d.status));
      writer.sync();
    } catch (const cube::CubeIoError& e) {
      io_failed(e);
      return;
    }
    try {
      journal.commit(lines);
    } catch (const cube::CubeIoError& e) {
      // The cube keeps to what the journal says: these cases are not committed.
      try {
        for (const auto& d : uncommitted) writer.write_status(d.index, cube::kStatusPending);
      } catch (const cube::CubeIoError&) {
      }
      io_failed(e);
      return;
    }
    last_commit = std::chrono::steady_clock::now();
    if (snapshots && std::chrono::duration<double>(last_commit - last_snapshot).count() >= opt.snapshot_s) {
      try {
        writer.snapshot(snapshot_path);
      } catch (const cube::CubeIoError& e) {
        // A copy for readers is not worth the run: say so once and take no more.
        std::fprintf(stderr, "rotorsweep: no more snapshots: %s\n", e.what());
        snapshots = false;
      }
      last_snapshot = last_commit = std::chrono::steady_clock::now();
    }
    writer_s += std::chrono::duration<double>(last_commit - w0).count();
    for (const auto& d : uncommitted)
      progress.finished(d.id, d.status == kStatusOk, d.start, d.wall, d.error, d.note);
    uncommitted.clear();
  };
  // Output 0 frees a place in flight; output 1 a place for a prerequisite, once its last case is in.
  using Sink = flow::multifunction_node<Outcome*, std::tuple<flow::continue_msg, flow::continue_msg>>;
  // Sensitivity points whose runs are still coming in, by case id (the writer's alone).
  std::map<std::size_t, SensitivityPoint> points;
  Sink sink(g, flow::serial, [&](Outcome* received, Sink::output_ports_type& out) {
    const TsanBody order(&g);
    const std::unique_ptr<Outcome> o(received);
    if (o && !io_stop) {
      const auto w0 = std::chrono::steady_clock::now();
      Prerequisite& p = *o->prerequisite;
      std::optional<CaseRecord> rec;
      int status = o->status;
      double wall = o->wall_s;
      std::string error = o->error;
      if (o->run) {
        auto it = points.try_emplace(o->point.case_id, runs_per_case).first;
        it->second.add(*o->run);
        if (it->second.complete()) {
          const auto a = it->second.assemble(p.config.config, p.result.get());
          status = a.ok ? kStatusOk : kStatusFailed;
          error = a.ok ? std::string{} : a.error;
          wall = p.wall_s + a.wall_s;
          rec =
              baseline_record(plan, o->point, status, a.ok ? p.result.get() : nullptr, error, wall, o->start);
          add_sensitivity_record(*rec, a);
          points.erase(it);
        }
      } else {
        rec = baseline_record(plan, o->point, o->status, o->result.get(), o->error, o->wall_s, o->start);
        if (open_loop)
          add_open_loop_record(*rec, o->status, o->result.get(), o->prerequisite->result.get(), o->actuation);
        if (closed_loop) add_closed_loop_record(*rec, o->status, o->closed_loop.get());
      }
      if (rec) {
        // case_status goes in at the commit, after the values are synced.
        std::erase_if(rec->numeric, [](const auto& v) { return v.first == "case_status"; });
        try {
          writer.write_case(o->point.index, rec->numeric, rec->strings);
          uncommitted.push_back({o->point.case_id, o->point.index, status, o->start, wall, error, o->note});
          ++written;
        } catch (const cube::CubeIoError& e) {
          io_failed(e);
        }
      }
      writer_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
      if (rec && (std::chrono::duration<double>(w0 - last_commit).count() >= 0.2 || wall >= 0.2)) commit();
    }
    // Every outcome frees its places, written or not (after an I/O error nothing more is written).
    if (o) {
      Prerequisite& p = *o->prerequisite;
      if (++p.written == p.cases() * p.runs_per_case) {
        p.result.reset();  // every case that needs it has been computed
        tsan_release(&g);
        std::get<1>(out).try_put(flow::continue_msg());
      }
    }
    tsan_release(&g);
    std::get<0>(out).try_put(flow::continue_msg());
  });
  flow::make_edge(intake, ahead);
  flow::make_edge(ahead, trimming);
  flow::make_edge(trimming, expand);
  flow::make_edge(std::get<0>(expand.output_ports()), waiting);
  flow::make_edge(waiting, limiter);
  flow::make_edge(limiter, solver);
  flow::make_edge(solver, sink);
  flow::make_edge(std::get<0>(sink.output_ports()), limiter.decrementer());
  flow::make_edge(std::get<1>(sink.output_ports()), ahead.decrementer());
  intake.activate();
  g.wait_for_all();
  tsan_acquire(&g);
  commit();

  const bool interrupted = stop_requested() && written < to_run.size();
  ::unlink(snapshot_path.c_str());  // the cube itself is readable once this run lets it go
  ::unlink((snapshot_path + ".part").c_str());
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start).count();
  if (!io_error) {
    try {
      writer.set_attribute(interrupted ? "interrupted_utc" : "finished_utc", utc_now());
      writer.close();  // flushed and synced: every case of the journal is in the file
    } catch (const cube::CubeIoError& e) {
      io_error = e;
    }
  }
  if (io_error) {
    // What the journal commits was synced before its lines were written; the salvage makes the file
    // whole again around it, so a resume continues from there once there is room.
    const bool whole = writer.salvage();
    try {
      writer.close();
    } catch (const cube::CubeIoError&) {
    }
    progress.summary("stopped");
    const std::string committed = std::to_string(progress.committed()) + " of " + std::to_string(shard_size);
    throw cube::CubeIoError(
        std::string(io_error->what()) + "\n" +
            (whole ? committed + " cases are committed in '" + opt.cube +
                         "'; make room and run the same command with --resume to compute the rest"
                   : "the last writes of '" + opt.cube + "' could not be completed; " + committed +
                         " cases are committed in its journal: make room and run the same command with "
                         "--resume"),
        io_error->no_space);
  }
  // Exit 0 means every value is in the cube: it is read back whole (every variable, each chunk's
  // checksum) and holds exactly the cases its journal commits.
  try {
    const cube::CubeSummary back = cube::inspect_cube(opt.cube);
    const std::size_t held = back.ok + back.failed;
    if (held != progress.committed())
      throw std::runtime_error("it holds " + std::to_string(held) + " finished cases, its journal commits " +
                               std::to_string(progress.committed()));
  } catch (const std::exception& e) {
    progress.summary("stopped");
    throw cube::CubeIoError(
        "'" + opt.cube + "' does not read back after the run: " + std::string(e.what()) +
            "; its journal still records the committed cases: move the cube aside and run the "
            "same command with --resume to compute them again",
        false);
  }
  progress.summary(interrupted ? "interrupted" : "finished");
  std::fprintf(stderr, "rotorsweep: writer %.3f s of %.3f s wall (%.1f %%), %d threads\n", writer_s, wall,
               wall > 0 ? 100.0 * writer_s / wall : 0.0, threads);
  return interrupted ? kExitInterrupted : 0;
}

}  // namespace rs::runner
