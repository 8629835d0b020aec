// `rotorsweep merge OUT SHARD...`: shard cubes of one plan joined into one (sweeps/runner/shard_merge.hpp).
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "results_schema/cube.hpp"
#include "sweeps/cli/commands.hpp"
#include "sweeps/runner/shard_merge.hpp"

namespace rs::cli {

void register_merge_command(CLI::App& app, int argc, char** argv) {
  struct Args {
    std::string out;
    std::vector<std::string> shards;
    bool allow_missing = false, json = false;
  };
  auto a = std::make_shared<Args>();
  std::string cmdline;
  for (int i = 0; i < argc; ++i) cmdline += (i ? " " : "") + std::string(argv[i]);
  auto* m = app.add_subcommand(
      "merge", "join the cubes of `run --shard K/N` into the cube of the whole plan (exit 3: cases missing)");
  m->add_option("out", a->out, "merged cube (a new file)")->required();
  m->add_option("shards", a->shards, "the shards' cubes")->required();
  m->add_flag("--allow-missing", a->allow_missing,
              "write the cube even with cases no shard committed (they stay pending; exit 3 still)");
  m->add_flag("--json", a->json, "print the report as JSON");
  m->callback([a, cmdline] {
    runner::MergeReport rep;
    try {
      rep = runner::merge_shards(a->out, a->shards, {a->allow_missing, cmdline});
    } catch (const std::invalid_argument& e) {
      throw Exit(2, e.what());
    } catch (const std::runtime_error& e) {
      throw Exit(2, e.what());
    }
    std::printf("%s", a->json ? rep.json().c_str() : rep.text().c_str());
    if (rep.written && !a->json) std::printf("cube: %s\n", a->out.c_str());
    if (rep.exit_status() != 0)
      throw Exit(rep.exit_status(), rep.written
                                        ? "cases missing: written with them pending"
                                        : "cases missing: nothing written (--allow-missing writes them "
                                          "pending; run the missing shards with --resume)");
  });
}

}  // namespace rs::cli
