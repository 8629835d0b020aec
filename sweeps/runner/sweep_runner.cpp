#include "sweeps/runner/sweep_runner.hpp"

#include <oneapi/tbb/flow_graph.h>
#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/info.h>
#include <oneapi/tbb/version.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>

#include "engine/config/config_loader.hpp"
#include "rotorsweep/version.hpp"
#include "sweeps/runner/baseline_schema.hpp"
#include "sweeps/runner/closed_loop_schema.hpp"
#include "sweeps/runner/closed_loop_study.hpp"
#include "sweeps/runner/journal.hpp"
#include "sweeps/runner/open_loop_schema.hpp"
#include "sweeps/runner/prerequisites.hpp"
#include "sweeps/runner/progress.hpp"
#include "sweeps/runner/sensitivity_runs.hpp"
#include "sweeps/runner/sensitivity_schema.hpp"

namespace rs::runner {
namespace {

// Set by the signal handler, read by the intake and the solvers (other threads, hence a lock-free
// atomic rather than volatile sig_atomic_t): the only process-wide state, as a signal demands.
std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free);
extern "C" void on_stop_signal(int) {
  g_stop = true;
}

struct SignalGuard {
  struct sigaction old_term {
  }, old_int{}, old_usr1{};
  SignalGuard() {
    g_stop = false;
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGTERM, &sa, &old_term);
    sigaction(SIGINT, &sa, &old_int);
    sigaction(SIGUSR1, &sa, &old_usr1);
  }
  ~SignalGuard() {
    sigaction(SIGTERM, &old_term, nullptr);
    sigaction(SIGINT, &old_int, nullptr);
    sigaction(SIGUSR1, &old_usr1, nullptr);
  }
};

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

std::string hostname() {
  char buf[256] = {0};
  ::gethostname(buf, sizeof buf - 1);
  return buf;
}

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

int run(const sweep::Plan& plan, const RunOptions& opt) {
  namespace flow = oneapi::tbb::flow;
  const std::string journal_path = opt.cube + ".journal";
  const bool continuing = opt.resume || opt.rerun_failed;
  const bool exists = std::filesystem::exists(opt.cube);
  if (!continuing && (exists || std::filesystem::exists(journal_path)))
    throw std::invalid_argument("'" + opt.cube +
                                "' already exists: use --resume to continue it, or remove it");

  const bool open_loop = plan.spec.study == sweep::Study::open_loop;
  const bool sensitivity = plan.spec.study == sweep::Study::sensitivity;
  const bool closed_loop = plan.spec.study == sweep::Study::closed_loop;
  const std::size_t runs_per_case = sensitivity ? sweep::sensitivity_runs(plan.base) : 1;
  cube::Provenance prov;
  prov.config_toml = plan.spec.text;
  prov.cmdline = opt.cmdline;
  prov.host = hostname();
  prov.started_utc = utc_now();
  prov.engine_version = kVersion;
  prov.git_revision = kGitRevision;
  prov.libraries = std::string("oneTBB ") + TBB_runtime_version();
  prov.plan_fingerprint = plan.fingerprint;

  Journal journal = continuing ? Journal::resume(journal_path, plan.fingerprint)
                               : Journal::create(journal_path, plan.fingerprint);
  cube::CubeWriter writer = exists && continuing
                                ? cube::CubeWriter::open(opt.cube)
                                : cube::CubeWriter::create(opt.cube, study_schema(plan), prov);
  if (writer.plan_fingerprint() != plan.fingerprint)
    throw std::invalid_argument("cannot resume: '" + opt.cube + "' was written for another plan");
  // The spec text is in /provenance/config_toml; the base configuration every point started from,
  // fully resolved (every key), goes beside it.
  if (!(exists && continuing)) writer.set_attribute("resolved_base_toml", to_toml(plan.base));

  // What to compute: everything not committed; with --rerun-failed, also the committed failures.
  std::vector<std::size_t> to_run;
  to_run.reserve(plan.size());
  std::size_t already = 0;
  for (std::size_t id = 0; id < plan.size(); ++id) {
    const auto it = journal.committed().find(id);
    const bool committed = it != journal.committed().end();
    if (!committed || (opt.rerun_failed && it->second != kStatusOk))
      to_run.push_back(id);
    else
      ++already;
  }

  int threads = opt.threads > 0 ? opt.threads : plan.spec.threads;
  if (threads <= 0) threads = oneapi::tbb::info::default_concurrency();
  oneapi::tbb::global_control gc(oneapi::tbb::global_control::max_allowed_parallelism, threads);
  SignalGuard signals;
  Progress progress(plan.size(), already, opt.events);

  // Cases of one prerequisite run together, after it; case ids stay the plan's (the writer writes by
  // id), only the order of execution changes.
  const sweep::PrerequisiteGroups groups = sweep::group_by_prerequisite(plan, to_run);
  using Shared = std::shared_ptr<Prerequisite>;
  struct CaseWork {
    std::size_t id;
    Shared prerequisite;
    std::size_t run = 0;  // sensitivity: which perturbed run of the point
  };

  actuators::TableCache tables;  // loaded once, read by every case (a pure function of its file)
  flow::graph g;
  std::size_t next = 0;
  flow::input_node<Shared> intake(g, [&](oneapi::tbb::flow_control& fc) -> Shared {
    if (g_stop || next >= groups.size()) {
      fc.stop();
      return {};
    }
    auto p = std::make_shared<Prerequisite>();
    p->first = groups.cases.data() + groups.starts[next];
    p->last = groups.cases.data() + groups.starts[next + 1];
    p->key = sweep::prerequisite_key(plan, sweep::point(plan, *p->first));
    p->shared = groups.shared(next);
    p->runs_per_case = runs_per_case;
    ++next;
    return p;
  });
  // Prerequisites ahead of their cases are bounded too: each holds its result (trim, Jacobian,
  // state) until the writer has its last case.
  const auto bound = static_cast<std::size_t>(2 * threads);
  flow::limiter_node<Shared> ahead(g, bound);
  flow::function_node<Shared, Shared> trimming(g, flow::unlimited, [&](const Shared& p) {
    if (g_stop || !p->shared) return p;  // stopping: its cases will be skipped
    compute_prerequisite(plan, *p, opt.retry, &tables);
    if (closed_loop) identify_sensitivity(*p, &tables);
    progress.prerequisite(p->key, p->cases(), p->error, p->result ? p->result->revolutions : 0, p->wall_s);
    return p;
  });
  using Expand = flow::multifunction_node<Shared, std::tuple<CaseWork>>;
  Expand expand(g, flow::unlimited, [](const Shared& p, Expand::output_ports_type& out) {
    for (const std::size_t* c = p->first; c != p->last; ++c)
      for (std::size_t r = 0; r < p->runs_per_case; ++r) std::get<0>(out).try_put(CaseWork{*c, p, r});
  });
  flow::queue_node<CaseWork> waiting(g);
  // Bounded in flight: memory stays flat whatever the number of cases.
  flow::limiter_node<CaseWork> limiter(g, bound);
  flow::function_node<CaseWork, std::optional<Outcome>> solver(
      g, flow::unlimited, [&](const CaseWork& w) -> std::optional<Outcome> {
        // After a stop signal only what is already computed is committed: a case that is its own,
        // trimmed prerequisite costs nothing more.
        const bool free =
            w.prerequisite->result && sweep::is_own_prerequisite(plan, sweep::point(plan, w.id));
        if (g_stop && !free) return std::nullopt;
        if (w.run == 0) progress.started(w.id);
        if (sensitivity) {
          Outcome o;
          o.point = sweep::point(plan, w.id);
          o.prerequisite = w.prerequisite;
          o.start = kStartFromPrerequisite;
          o.run = std::make_shared<const RunOutcome>(
              compute_sensitivity_run(w.id, *w.prerequisite, w.run, &tables));
          return o;
        }
        if (closed_loop) return compute_closed_loop_case(plan, w.id, w.prerequisite);
        return compute_case(plan, w.id, w.prerequisite, opt.retry, &tables);
      });
  double writer_s = 0.0;  // time in the serial writer (cube, flush, journal): its share of the wall time
  const auto run_start = std::chrono::steady_clock::now();
  // Commits are grouped: cases written since the last commit are flushed into the cube, then journaled
  // and reported, at most every 0.2 s (and at the end). A slow case is committed as soon as it is
  // written; thousands of fast ones do not pay a flush and an fsync each.
  struct Done {
    std::size_t id;
    int status, start;
    double wall;
    std::string error, note;
  };
  std::vector<Done> uncommitted;
  std::size_t written = 0;
  auto last_commit = std::chrono::steady_clock::now();
  auto commit = [&] {
    if (uncommitted.empty()) return;
    const auto w0 = std::chrono::steady_clock::now();
    writer.flush();  // the values are on disk ...
    std::vector<std::pair<std::size_t, int>> lines;
    for (const auto& d : uncommitted) lines.push_back({d.id, d.status});
    journal.commit(lines);  // ... before the cases count as done
    last_commit = std::chrono::steady_clock::now();
    writer_s += std::chrono::duration<double>(last_commit - w0).count();
    for (const auto& d : uncommitted)
      progress.finished(d.id, d.status == kStatusOk, d.start, d.wall, d.error, d.note);
    uncommitted.clear();
  };
  // Output 0 frees a place in flight; output 1 a place for a prerequisite, once its last case is in.
  using Sink =
      flow::multifunction_node<std::optional<Outcome>, std::tuple<flow::continue_msg, flow::continue_msg>>;
  // Sensitivity points whose runs are still coming in, by case id (the writer's alone).
  std::map<std::size_t, SensitivityPoint> points;
  Sink sink(g, flow::serial, [&](const std::optional<Outcome>& o, Sink::output_ports_type& out) {
    if (o) {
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
        writer.write_case(o->point.index, rec->numeric, rec->strings);
        uncommitted.push_back({o->point.case_id, status, o->start, wall, error, o->note});
        ++written;
      }
      writer_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
      if (rec && (std::chrono::duration<double>(w0 - last_commit).count() >= 0.2 || wall >= 0.2)) commit();
      if (++p.written == p.cases() * p.runs_per_case) {
        p.result.reset();  // every case that needs it has been computed
        std::get<1>(out).try_put(flow::continue_msg());
      }
    }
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
  commit();

  const bool interrupted = g_stop && written < to_run.size();
  writer.set_attribute(interrupted ? "interrupted_utc" : "finished_utc", utc_now());
  writer.flush();
  progress.summary(interrupted);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start).count();
  std::fprintf(stderr, "rotorsweep: writer %.3f s of %.3f s wall (%.1f %%), %d threads\n", writer_s, wall,
               wall > 0 ? 100.0 * writer_s / wall : 0.0, threads);
  return interrupted ? kExitInterrupted : 0;
}

}  // namespace rs::runner
