// bench_cube_writer: the sweep's serial writer alone. Drives rs::cube::CubeWriter with the real baseline
// schema (rs::runner::baseline_schema of a plan) and the runner's records (baseline_record) through
// 10^3, 10^4 and 10^5 synthetic cases, for a grid plan (mu x damping) and a sampled one (lhs, a `case`
// dimension). Cases arrive nearly in case_id order, as from the runner's bounded flow graph (a window
// of 4 in flight, reversed pairs), every other case failed (NaN values and an error message), and
// they are flushed in groups of --group cases (default 8: the runner commits every 0.2 s, about 7
// cheap cases on 2 threads). Each size runs in a forked child, so its peak memory (VmHWM) is its own.
// Prints per size: us per write_case, ms per flush, peak RSS, and the growth of peak RSS over the RSS
// before the first case; then the ratios of the largest size against 10^3 (target: flat, ~1.00x).
// The grid+journal rows add the runner's journal (sweeps/runner/journal.hpp), committed as the runner
// does after each flush, to tell the writer's memory from the journal's.
// The grid-nosum rows are the grid rows without Fletcher32 checksums: the last line gives their cost.
// Best of N runs (--repeat N, default 1) for the times, the highest peak for memory.
// A timing program, not a test.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "engine/case/case_result.hpp"
#include "results_schema/cube.hpp"
#include "sweeps/runner/baseline_schema.hpp"
#include "sweeps/runner/journal.hpp"
#include "sweeps/spec/plan.hpp"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct Result {
  double write_us = 0.0;    // per write_case
  double flush_ms = 0.0;    // per flush (one group)
  double total_s = 0.0;     // all write_case + flush
  double rss0_kb = 0.0;     // VmRSS after create, before the first case
  double hwm_kb = 0.0;      // VmHWM at the end
  double file_bytes = 0.0;  // cube size
  bool ok = false;
};

long status_kb(const char* key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  const std::size_t n = std::strlen(key);
  while (std::getline(in, line))
    if (line.compare(0, n, key) == 0) return std::atol(line.c_str() + n + 1);
  return -1;
}

std::string spec_text(bool sampled, std::size_t cases) {
  std::string t =
      "[sweep]\nname = \"bench_cube_writer\"\nstudy = \"baseline\"\n\n[base]\npreset = \"bo105\"\n\n";
  if (sampled) {
    t += "[sampling]\nmethod = \"lhs\"\nsamples = " + std::to_string(cases) + "\nseed = 7\n\n";
    t += "[axes]\nflight.mu = {lower = 0.10, upper = 0.35}\nblade.damping_ratio = {lower = 0.01, upper = "
         "0.10}\n";
  } else {
    t += "[axes]\nflight.mu = {start = 0.10, stop = 0.35, num = 100}\n";
    t += "blade.damping_ratio = {start = 0.01, stop = 0.10, num = " + std::to_string(cases / 100) + "}\n";
  }
  return t;
}

// The order in which cases reach the writer: ids ascending, with neighbours swapped (cases of a
// window of in-flight cases finish in any order).
std::size_t arrival(std::size_t k, std::size_t n) {
  const std::size_t j = k ^ 1u;
  return j < n ? j : k;
}

// with_journal: also commit every group to the runner's journal (sweeps/runner/journal.hpp) after the
// flush, as the runner does; groups are then 0.2 s of writing, as in the runner, since each commit
// fsyncs (the times are then not comparable with the rows without it; the memory is).
Result run_once(bool sampled, std::size_t cases, std::size_t group, bool with_journal, bool checksums,
                const std::string& dir) {
  Result res;
  const std::string spec_path = dir + "/spec.toml";
  { std::ofstream(spec_path) << spec_text(sampled, cases); }
  const rs::sweep::Plan plan = rs::sweep::make_plan(rs::sweep::load_sweep_spec(spec_path));
  const std::string cube_path = dir + "/cube.h5";
  fs::remove(cube_path);
  rs::cube::Provenance prov;
  prov.config_toml = plan.spec.text;
  prov.cmdline = "bench_cube_writer";
  prov.host = "bench";
  prov.started_utc = "2024-01-01T00:00:00Z";
  prov.engine_version = "bench";
  prov.git_revision = "bench";
  prov.plan_fingerprint = plan.fingerprint;
  rs::cube::Schema schema = rs::runner::baseline_schema(plan);
  schema.checksums = checksums;
  auto writer = rs::cube::CubeWriter::create(cube_path, schema, prov);
  fs::remove(cube_path + ".journal");
  std::optional<rs::runner::Journal> journal;
  if (with_journal)
    journal.emplace(
        rs::runner::Journal::create(cube_path + ".journal", {plan.fingerprint, "bench", plan.size()}));
  std::vector<std::pair<std::size_t, int>> uncommitted;
  auto last_commit = Clock::now();

  rs::CaseResult good;
  good.converged = true;
  for (int k = 0; k < 6; ++k) good.trim_deg[k] = 1.0 + k, good.hub_mean_si[k] = 100.0 * k;
  for (int k = 0; k < 12; ++k) good.hub_harmonics_nd[k] = 1e-5 * k, good.hub_harmonics_si[k] = 10.0 * k;
  good.vibration_objective_nd = 1e-4, good.CT = 0.005, good.power_kw = 400.0, good.lambda_mean = 0.03;
  good.revolutions = 12;
  const std::string why =
      "trim did not converge: residual evaluation failed at the initial point (no periodic steady state "
      "within 1 revolutions (last change 0.252602))";

  res.rss0_kb = static_cast<double>(status_kb("VmRSS:"));
  const std::size_t n = plan.size();
  double write_s = 0.0, flush_s = 0.0;
  std::size_t flushes = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t id = arrival(k, n);
    const rs::sweep::CasePoint p = rs::sweep::point(plan, id);
    const bool ok = id % 2 == 0;
    const rs::runner::CaseRecord rec = rs::runner::baseline_record(
        plan, p, ok ? rs::runner::kStatusOk : rs::runner::kStatusFailed, ok ? &good : nullptr,
        ok ? std::string() : why + " #" + std::to_string(id), 0.06);
    const auto t0 = Clock::now();
    writer.write_case(p.index, rec.numeric, rec.strings);
    const auto t1 = Clock::now();
    write_s += std::chrono::duration<double>(t1 - t0).count();
    uncommitted.push_back({id, ok ? rs::runner::kStatusOk : rs::runner::kStatusFailed});
    const bool due =
        journal ? std::chrono::duration<double>(t1 - last_commit).count() >= 0.2 : (k + 1) % group == 0;
    if (due || k + 1 == n) {
      writer.sync();  // as the runner commits: values synced, then their journal lines
      if (journal) journal->commit(uncommitted);
      uncommitted.clear();
      last_commit = Clock::now();
      flush_s += std::chrono::duration<double>(last_commit - t1).count();
      ++flushes;
    }
  }
  writer.set_attribute("finished_utc", "2024-01-01T00:01:00Z");
  writer.close();
  res.hwm_kb = static_cast<double>(status_kb("VmHWM:"));
  res.write_us = 1e6 * write_s / static_cast<double>(n);
  res.flush_ms = flushes ? 1e3 * flush_s / static_cast<double>(flushes) : 0.0;
  res.total_s = write_s + flush_s;
  res.file_bytes = static_cast<double>(fs::file_size(cube_path));
  res.ok = true;
  return res;
}

// One run in a forked child: its VmHWM is not inflated by the sizes before it.
Result run_child(bool sampled, std::size_t cases, std::size_t group, bool with_journal, bool checksums,
                 const std::string& dir) {
  int fds[2];
  if (::pipe(fds) != 0) return {};
  const pid_t pid = ::fork();
  if (pid < 0) return {};
  if (pid == 0) {
    ::close(fds[0]);
    Result r;
    try {
      r = run_once(sampled, cases, group, with_journal, checksums, dir);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench_cube_writer: %s\n", e.what());
    }
    const ssize_t w = ::write(fds[1], &r, sizeof r);
    ::_exit(w == static_cast<ssize_t>(sizeof r) && r.ok ? 0 : 1);
  }
  ::close(fds[1]);
  Result r;
  const ssize_t got = ::read(fds[0], &r, sizeof r);
  ::close(fds[0]);
  int st = 0;
  ::waitpid(pid, &st, 0);
  if (got != static_cast<ssize_t>(sizeof r) || !WIFEXITED(st) || WEXITSTATUS(st) != 0) return {};
  return r;
}

int usage(const char* argv0) {
  std::fprintf(stderr, "usage: %s [--repeat N] [--group G] [--max-cases N]   (defaults 1, 8, 100000)\n",
               argv0);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 1;
  std::size_t group = 8, max_cases = 100000;
  for (int i = 1; i < argc; ++i) {
    auto num = [&](long lo) -> long {
      if (i + 1 >= argc) return -1;
      char* end = nullptr;
      const long v = std::strtol(argv[++i], &end, 10);
      return *end == '\0' && v >= lo ? v : -1;
    };
    long v = 0;
    if (std::strcmp(argv[i], "--repeat") == 0 && (v = num(1)) > 0)
      repeat = static_cast<int>(v);
    else if (std::strcmp(argv[i], "--group") == 0 && (v = num(1)) > 0)
      group = static_cast<std::size_t>(v);
    else if (std::strcmp(argv[i], "--max-cases") == 0 && (v = num(1000)) > 0)
      max_cases = static_cast<std::size_t>(v);
    else
      return usage(argv[0]);
  }
  const fs::path dir = fs::temp_directory_path() / ("rs_bench_cube_writer_" + std::to_string(::getpid()));
  fs::create_directories(dir);

  std::printf(
      "bench_cube_writer: CubeWriter alone, baseline schema and records, every other case failed, "
      "flush every %zu cases, best of %d (peak memory: highest)\n",
      group, repeat);
  int status = 0;
  struct Mode {
    const char* name;
    bool sampled, journal, checksums;
  };
  std::vector<std::pair<const char*, Result>> largest;  // each mode's largest size, for the ratios below
  for (const Mode mode : {Mode{"grid", false, false, true}, Mode{"grid-nosum", false, false, false},
                          Mode{"sampled", true, false, true}, Mode{"grid+journal", false, true, true}}) {
    const bool sampled = mode.sampled;
    std::vector<std::pair<std::size_t, Result>> rows;
    for (std::size_t cases = 1000; cases <= max_cases; cases *= 10) {
      Result best;
      for (int k = 0; k < repeat; ++k) {
        const Result r = run_child(sampled, cases, group, mode.journal, mode.checksums, dir.string());
        if (!r.ok) {
          best.ok = false;
          break;
        }
        if (k == 0) {
          best = r;
        } else {
          best.write_us = std::min(best.write_us, r.write_us);
          best.flush_ms = std::min(best.flush_ms, r.flush_ms);
          best.total_s = std::min(best.total_s, r.total_s);
          best.hwm_kb = std::max(best.hwm_kb, r.hwm_kb);
        }
      }
      if (!best.ok) {
        std::fprintf(stderr, "bench_cube_writer: %s %zu cases failed\n", mode.name, cases);
        status = 1;
        continue;
      }
      std::printf(
          "  %-12s %6zu cases  write_case %8.1f us  flush %7.2f ms  (%6.2f s)  peak RSS %7.1f MB "
          "(+%6.1f MB over %5.1f MB before the first case, %+6.3f KB/case)  cube %6.2f MB\n",
          mode.name, cases, best.write_us, best.flush_ms, best.total_s, best.hwm_kb / 1024,
          (best.hwm_kb - best.rss0_kb) / 1024, best.rss0_kb / 1024,
          (best.hwm_kb - best.rss0_kb) / static_cast<double>(cases), best.file_bytes / 1e6);
      std::fflush(stdout);
      rows.push_back({cases, best});
    }
    if (rows.size() >= 2) {
      const auto& [n0, a] = rows.front();
      const auto& [n1, b] = rows.back();
      std::printf(
          "  %-12s %zu vs %zu cases (%.0fx): peak RSS %.2fx (target: flat, ~1.00x), us per write_case "
          "%.2fx (target: ~1.00x), %.1f us per case now (target: well under 1000 us)\n",
          mode.name, n1, n0, static_cast<double>(n1) / static_cast<double>(n0), b.hwm_kb / a.hwm_kb,
          b.write_us / a.write_us, b.write_us);
      largest.push_back({mode.name, b});
    }
  }
  // The checksums' cost, measured in this run: grid (Fletcher32 on every numeric chunk) against
  // grid-nosum (none), at the largest size.
  const Result *with = nullptr, *without = nullptr;
  for (const auto& [name, r] : largest) {
    if (std::strcmp(name, "grid") == 0) with = &r;
    if (std::strcmp(name, "grid-nosum") == 0) without = &r;
  }
  if (with && without && without->total_s > 0)
    std::printf(
        "  Fletcher32 checksums: writer time %.2fx without (%.2f s against %.2f s), cube %.3fx the size\n",
        with->total_s / without->total_s, with->total_s, without->total_s,
        with->file_bytes / without->file_bytes);
  fs::remove_all(dir);
  return status;
}
