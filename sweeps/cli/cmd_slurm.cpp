// `rotorsweep slurm SPEC --shards N ...`: the sbatch scripts of a sweep run as a Slurm job array of
// shards (`run --shard K/N`), each task one shard, and a merge job after them (README, Sweeps,
// "Shards"; shared/reference/hpc.md).
//
// The array script runs rotorsweep in the background and forwards the batch shell's signals to it:
// `--signal=B:USR1@S` reaches only the batch shell, and a shell waiting on a foreground child runs
// its trap only when the child ends. On USR1 or TERM rotorsweep stops taking cases, commits those in
// flight and exits 10; the task then requeues itself (`scontrol requeue`), and the requeued task's
// `--resume` continues its own cube. The shard index is SLURM_ARRAY_TASK_ID alone and N is written
// into the script: a resubmitted single index sees SLURM_ARRAY_TASK_COUNT = 1 (hpc.md §1).
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "sweeps/cli/commands.hpp"
#include "sweeps/spec/plan.hpp"
#include "sweeps/spec/shard_partition.hpp"

namespace rs::cli {
namespace {

// A word the shell reads back as itself.
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

struct SlurmArgs {
  std::string spec, cube, time = "04:00:00", merge_time = "00:30:00", partition, account, mem, prefix;
  int shards = 0, cpus = 2, max_running = 0, signal_s = 120;
  bool submit = false;
};

std::string sbatch_common(const SlurmArgs& a) {
  std::string s;
  if (!a.partition.empty()) s += "#SBATCH --partition=" + a.partition + "\n";
  if (!a.account.empty()) s += "#SBATCH --account=" + a.account + "\n";
  return s;
}

// stdout of a command, and its exit status.
std::pair<std::string, int> capture(const std::string& cmd) {
  std::FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return {"", -1};
  std::string out;
  char buf[256];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  const int st = ::pclose(p);
  return {out, WIFEXITED(st) ? WEXITSTATUS(st) : -1};
}

}  // namespace

void register_slurm_command(CLI::App& app) {
  auto a = std::make_shared<SlurmArgs>();
  auto* s = app.add_subcommand("slurm",
                               "write (and with --submit, submit) the sbatch scripts of a sweep run "
                               "as a Slurm job array of shards and a merge job after it");
  s->add_option("spec", a->spec, "sweep spec (TOML)")->required();
  s->add_option("--shards", a->shards, "number of shards N (array tasks 0 .. N-1)")
      ->required()
      ->check(CLI::Range(1, sweep::kMaxShards));
  s->add_option("-o,--output", a->cube, "merged cube (default: the spec's [sweep] output)");
  s->add_option("--time", a->time, "walltime of each array task (sbatch --time)")->capture_default_str();
  s->add_option("--merge-time", a->merge_time, "walltime of the merge job")->capture_default_str();
  s->add_option("--cpus-per-task", a->cpus, "cores of each task; its rotorsweep --threads")
      ->check(CLI::Range(1, 4096))
      ->capture_default_str();
  s->add_option("--max-running", a->max_running, "tasks running at once (--array=0-(N-1)%M; 0: no limit)")
      ->check(CLI::Range(0, sweep::kMaxShards));
  s->add_option("--signal-seconds", a->signal_s,
                "seconds before the walltime at which Slurm sends USR1 (--signal=B:USR1@S): the task "
                "commits what is in flight and requeues")
      ->check(CLI::Range(10, 86400))
      ->capture_default_str();
  s->add_option("--partition", a->partition, "sbatch --partition");
  s->add_option("--account", a->account, "sbatch --account");
  s->add_option("--mem", a->mem, "sbatch --mem of each task (e.g. 4G)");
  s->add_option("--prefix", a->prefix, "the scripts' path prefix (default: the cube's, without .h5)");
  s->add_flag("--submit", a->submit, "submit both (sbatch) and print the job ids");
  s->callback([a] {
    namespace fs = std::filesystem;
    const sweep::Plan plan = load_checked_plan(a->spec);
    const std::string cube = a->cube.empty() ? plan.spec.output : a->cube;
    std::string prefix = a->prefix;
    if (prefix.empty())
      prefix = cube.size() > 3 && cube.ends_with(".h5") ? cube.substr(0, cube.size() - 3) : cube;
    std::error_code ec;
    const std::string exe = fs::canonical("/proc/self/exe", ec).string();
    const std::string cwd = fs::current_path().string();
    const std::string spec = fs::absolute(a->spec).string();
    const int n = a->shards;
    const std::string name = plan.spec.name.empty() ? "rotorsweep" : plan.spec.name;
    const std::string tasks =
        "0-" + std::to_string(n - 1) + (a->max_running > 0 ? "%" + std::to_string(a->max_running) : "");
    // The shard cubes: the cube's name with .shard-K-of-N (run --shard's own default).
    const std::string shard_pattern = shard_cube_name(cube, {0, n});
    const std::string tag = ".shard-0-of-" + std::to_string(n);
    const std::size_t at = shard_pattern.rfind(tag);
    const std::string head = shard_pattern.substr(0, at), tail = shard_pattern.substr(at + tag.size());

    std::string array = "#!/bin/bash\n# Written by `rotorsweep slurm` for " + a->spec + " (" +
                        std::to_string(plan.size()) + " cases, " + std::to_string(n) + " shards).\n";
    array += "#SBATCH --job-name=" + name + "\n";
    array += "#SBATCH --array=" + tasks + "\n";
    array += "#SBATCH --cpus-per-task=" + std::to_string(a->cpus) + "\n";
    array += "#SBATCH --time=" + a->time + "\n";
    if (!a->mem.empty()) array += "#SBATCH --mem=" + a->mem + "\n";
    array += sbatch_common(*a);
    array += "#SBATCH --chdir=" + cwd + "\n";
    array += "#SBATCH --output=" + prefix + "-%A_%a.out\n";
    array += "#SBATCH --signal=B:USR1@" + std::to_string(a->signal_s) + "\n";
    array += "#SBATCH --requeue\n";
    array += "set -u\n";
    array += "k=${SLURM_ARRAY_TASK_ID:?run me with sbatch (or set SLURM_ARRAY_TASK_ID)}\n";
    array += "shard=" + quoted(head) + "\".shard-$k-of-" + std::to_string(n) + "\"" + quoted(tail) + "\n";
    array += "# In the background, so that the batch shell's trap runs when Slurm's USR1 comes.\n";
    array += quoted(exe) + " run " + quoted(spec) + " --shard \"$k/" + std::to_string(n) +
             "\" --threads \"${SLURM_CPUS_PER_TASK:-1}\" --resume -o \"$shard\" --events "
             "\"$shard.events.jsonl\" &\n";
    array += "pid=$!\n";
    array += "trap 'kill -USR1 $pid 2>/dev/null' USR1 TERM\n";
    array += "st=0\n";
    array += "while :; do wait $pid; st=$?; kill -0 $pid 2>/dev/null || break; done\n";
    array += "# 10: stopped by the signal with every finished case committed; the requeued task resumes.\n";
    array +=
        "if [ $st -eq 10 ] && [ -n \"${SLURM_ARRAY_JOB_ID:-}\" ] && command -v scontrol >/dev/null; then\n";
    array += "  scontrol requeue \"${SLURM_ARRAY_JOB_ID}_${k}\"\n";
    array += "fi\n";
    array += "exit $st\n";

    std::string shards;
    for (int k = 0; k < n; ++k) shards += " " + quoted(shard_cube_name(cube, {k, n}));
    std::string merge =
        "#!/bin/bash\n# Written by `rotorsweep slurm`: the merge after the array (afterany: also "
        "when a shard failed, so the report says which cases are missing).\n";
    merge += "#SBATCH --job-name=" + name + "-merge\n";
    merge += "#SBATCH --cpus-per-task=1\n";
    merge += "#SBATCH --time=" + a->merge_time + "\n";
    merge += sbatch_common(*a);
    merge += "#SBATCH --chdir=" + cwd + "\n";
    merge += "#SBATCH --output=" + prefix + "-merge-%j.out\n";
    merge += "set -u\n";
    merge += quoted(exe) + " merge --json " + quoted(cube) + shards + " > " + quoted(prefix + ".merge.json") +
             "\n";
    merge += "st=$?\n";
    merge += "cat " + quoted(prefix + ".merge.json") + "\n";
    merge += "exit $st\n";

    const std::string array_path = prefix + ".sbatch", merge_path = prefix + ".merge.sbatch";
    for (const auto& [path, text] : {std::pair{array_path, array}, std::pair{merge_path, merge}}) {
      std::ofstream f(path);
      f << text;
      f.close();
      if (!f) throw Exit(2, "cannot write '" + path + "'");
      fs::permissions(path, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add, ec);
    }
    std::printf("array job: %s (%d tasks)\nmerge job: %s\n", array_path.c_str(), n, merge_path.c_str());
    if (!a->submit) {
      std::printf("submit: jid=$(sbatch --parsable %s) && sbatch --dependency=afterany:$jid %s\n",
                  array_path.c_str(), merge_path.c_str());
      return;
    }
    const auto [jid_text, st] = capture("sbatch --parsable " + quoted(array_path) + " 2>&1");
    std::string jid = jid_text.substr(0, jid_text.find_first_of(";\n"));
    if (st != 0 || jid.empty())
      throw Exit(2, "sbatch " + array_path + " failed (" + std::to_string(st) + "): " + jid_text);
    const auto [mid_text, st2] =
        capture("sbatch --parsable --dependency=afterany:" + jid + " " + quoted(merge_path) + " 2>&1");
    const std::string mid = mid_text.substr(0, mid_text.find_first_of(";\n"));
    if (st2 != 0 || mid.empty())
      throw Exit(2, "array job " + jid + " submitted, but sbatch " + merge_path + " failed: " + mid_text);
    std::printf("submitted: array job %s, merge job %s\n", jid.c_str(), mid.c_str());
  });
}

}  // namespace rs::cli
