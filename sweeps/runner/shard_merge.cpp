#include "sweeps/runner/shard_merge.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>

#include "results_schema/cube.hpp"
#include "results_schema/cube_reader.hpp"
#include "sweeps/runner/run_outputs.hpp"
#include "sweeps/runner/run_status.hpp"

namespace rs::runner {
namespace {

struct ShardName {
  std::string plan;
  int index = 0, count = 0;
};

// "<plan>/shard-K-of-N" (sweep_runner.hpp, shard_fingerprint).
std::optional<ShardName> parse_fingerprint(const std::string& f) {
  const std::size_t at = f.rfind("/shard-");
  if (at == std::string::npos) return std::nullopt;
  ShardName s;
  s.plan = f.substr(0, at);
  if (std::sscanf(f.c_str() + at, "/shard-%d-of-%d", &s.index, &s.count) != 2) return std::nullopt;
  if (s.count < 1 || s.index < 0 || s.index >= s.count) return std::nullopt;
  return s;
}

std::string ids(const std::vector<std::size_t>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + std::to_string(v[i]);
  return s;
}

// Attributes CubeWriter::create writes itself, or that name one shard.
const std::set<std::string> kOwnAttributes{"Conventions",
                                           "rotorsweep_cube",
                                           "title",
                                           "source",
                                           "history",
                                           "engine_version",
                                           "git_revision",
                                           "host",
                                           "cmdline",
                                           "started_utc",
                                           "plan_fingerprint",
                                           "hdf5_version",
                                           "run_id",
                                           "finished_utc",
                                           "interrupted_utc",
                                           "shard",
                                           "shard_cases"};

}  // namespace

std::string MergeReport::json() const {
  std::string s = "{\"plan_fingerprint\": \"" + plan_fingerprint +
                  "\", \"shard_count\": " + std::to_string(shard_count) + ", \"shards_missing\": [";
  for (std::size_t i = 0; i < shards_missing.size(); ++i)
    s += (i ? ", " : "") + std::to_string(shards_missing[i]);
  s += "], \"cases\": " + std::to_string(cases) + ", \"ok\": " + std::to_string(ok) +
       ", \"failed\": " + std::to_string(failed) + ", \"missing\": [" + ids(missing) +
       "], \"duplicated\": [" + ids(duplicated) + "], \"failed_cases\": [" + ids(failed_cases) +
       "], \"written\": " + (written ? "true" : "false") + "}\n";
  return s;
}

std::string MergeReport::text() const {
  std::string s = "shards: " + std::to_string(shard_count - static_cast<int>(shards_missing.size())) +
                  " of " + std::to_string(shard_count) + "\n";
  if (!shards_missing.empty()) {
    s += "shards not given:";
    for (int k : shards_missing) s.append(" ").append(std::to_string(k));
    s += "\n";
  }
  s += "cases: " + std::to_string(cases) + " (ok " + std::to_string(ok) + ", failed " +
       std::to_string(failed) + ", missing " + std::to_string(missing.size()) + ", duplicated " +
       std::to_string(duplicated.size()) + ")\n";
  if (!missing.empty()) s += "missing cases: " + ids(missing) + "\n";
  if (!duplicated.empty()) s += "duplicated cases (the lowest shard's copy taken): " + ids(duplicated) + "\n";
  return s;
}

MergeReport merge_shards(const std::string& out, const std::vector<std::string>& paths,
                         const MergeOptions& opt) {
  if (paths.empty()) throw std::invalid_argument("merge: no shard cubes given");
  std::error_code ec;
  if (std::filesystem::exists(out, ec) || std::filesystem::is_symlink(out, ec))
    throw std::invalid_argument("merge: '" + out + "' exists: the merged cube is a new file");
  std::vector<cube::CubeReader> shards;
  std::vector<ShardName> names;
  MergeReport rep;
  for (const std::string& p : paths) {
    // A shard still running holds its lock; with HDF5's file locking off (as on many cluster file
    // systems) its cube would open half-written.
    if (describe_run_in_progress(p))
      throw std::invalid_argument("merge: '" + p + "' is being written by a run (rotorsweep inspect '" + p +
                                  "' says which): merge once it has ended");
    cube::CubeReader r(p);
    const std::string f = r.attribute("plan_fingerprint");
    const auto n = parse_fingerprint(f);
    if (!n)
      throw std::invalid_argument("merge: '" + p + "' is not a shard's cube (its plan fingerprint '" + f +
                                  "' names no shard: it was not written by `run --shard K/N`)");
    if (!shards.empty()) {
      const ShardName& first = names.front();
      if (n->plan != first.plan)
        throw std::invalid_argument("merge: '" + p + "' is of another plan (fingerprint " + n->plan + ", '" +
                                    paths.front() + "' has " + first.plan + ")");
      if (n->count != first.count)
        throw std::invalid_argument("merge: '" + p + "' is shard " + std::to_string(n->index) + " of " +
                                    std::to_string(n->count) + ", '" + paths.front() + "' one of " +
                                    std::to_string(first.count));
      if (r.schema_text() != shards.front().schema_text())
        throw std::invalid_argument("merge: '" + p + "' has another cube layout than '" + paths.front() +
                                    "'");
    }
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i].index == n->index)
        throw std::invalid_argument("merge: shard " + std::to_string(n->index) + " is given twice ('" +
                                    paths[i] + "' and '" + p + "')");
    names.push_back(*n);
    shards.push_back(std::move(r));
  }
  rep.plan_fingerprint = names.front().plan;
  rep.shard_count = names.front().count;
  rep.shards.assign(rep.shard_count, "");
  for (std::size_t i = 0; i < names.size(); ++i) rep.shards[names[i].index] = paths[i];
  for (int k = 0; k < rep.shard_count; ++k)
    if (rep.shards[k].empty()) rep.shards_missing.push_back(k);

  // Which shard each case comes from: the lowest that committed it (ok or failed).
  std::vector<std::size_t> order(shards.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return names[a].index < names[b].index; });
  std::vector<std::vector<std::int8_t>> status;
  for (const auto& s : shards) status.push_back(s.case_status());
  const std::size_t cases = status.front().size();
  rep.cases = cases;
  std::vector<int> from(cases, -1);
  for (std::size_t c = 0; c < cases; ++c) {
    int holders = 0;
    for (const std::size_t i : order) {
      const std::int8_t st = status[i][c];
      if (st != cube::kStatusOk && st != cube::kStatusFailed) continue;
      if (holders++ == 0) from[c] = static_cast<int>(i);
    }
    if (holders > 1) rep.duplicated.push_back(c);
    if (from[c] < 0) {
      rep.missing.push_back(c);
    } else if (status[from[c]][c] == cube::kStatusOk) {
      ++rep.ok;
    } else {
      ++rep.failed;
      rep.failed_cases.push_back(c);
    }
  }
  if (!rep.missing.empty() && !opt.allow_missing) return rep;

  // Provenance: the plan's (shard 0's, or the lowest given), this merge's command, and the shards.
  const cube::CubeReader& first = shards[order.front()];
  const cube::Schema& schema = first.schema();
  cube::Provenance prov;
  prov.config_toml = first.provenance("config_toml");
  prov.cmdline = opt.cmdline;
  prov.host = host_name();
  prov.started_utc = utc_now();
  prov.engine_version = first.attribute("engine_version");
  prov.git_revision = first.attribute("git_revision");
  std::string libs = first.provenance("libraries");
  if (const std::size_t h = libs.rfind("; hdf5 "); h != std::string::npos) libs.resize(h);
  prov.libraries = libs;
  prov.plan_fingerprint = rep.plan_fingerprint;
  prov.run_id = new_run_id();
  std::set<std::string> from_schema;
  for (const auto& [k, v] : schema.attributes) from_schema.insert(k);
  for (const auto& [k, v] : first.attributes())
    if (!kOwnAttributes.count(k) && !from_schema.count(k)) prov.attributes.push_back({k, v});
  std::string list;
  for (const std::size_t i : order)
    list += (list.empty() ? "" : "; ") + std::to_string(names[i].index) + ": " + shards[i].path() +
            " (host " + shards[i].attribute("host") + ", run " + shards[i].attribute("run_id") +
            ", started " + shards[i].attribute("started_utc") + ")";
  prov.attributes.push_back({"merged_shards", list});
  prov.attributes.push_back({"merged_shard_count", std::to_string(rep.shard_count)});

  // The per-case variables, whole, from every shard that holds a case of the output.
  std::vector<std::size_t> case_shape;
  for (const auto& name : schema.case_dims)
    for (const auto& d : schema.dimensions)
      if (d.name == name) case_shape.push_back(d.length());
  struct Column {
    const cube::Variable* v;
    std::size_t per_case;
    std::vector<std::vector<double>> numeric;       // per shard
    std::vector<std::vector<std::string>> strings;  // per shard
  };
  std::vector<Column> columns;
  std::vector<bool> used(shards.size(), false);
  for (std::size_t c = 0; c < cases; ++c)
    if (from[c] >= 0) used[from[c]] = true;
  for (const auto& v : schema.variables) {
    if (v.name == "case_status") continue;
    if (v.dims.size() < schema.case_dims.size() ||
        !std::equal(schema.case_dims.begin(), schema.case_dims.end(), v.dims.begin()))
      continue;  // a coordinate: written from the schema's dimensions
    Column col{&v, 1, {}, {}};
    for (std::size_t t = schema.case_dims.size(); t < v.dims.size(); ++t)
      for (const auto& d : schema.dimensions)
        if (d.name == v.dims[t]) col.per_case *= d.length();
    col.numeric.resize(shards.size());
    col.strings.resize(shards.size());
    for (std::size_t i = 0; i < shards.size(); ++i) {
      if (!used[i]) continue;
      if (v.type == cube::Variable::Type::str)
        col.strings[i] = shards[i].strings(v);
      else
        col.numeric[i] = shards[i].numeric(v);
    }
    columns.push_back(std::move(col));
  }

  const std::string aside = out + ".merging";
  std::filesystem::remove(aside, ec);
  {
    cube::CubeWriter w = cube::CubeWriter::create(aside, schema, prov);
    std::vector<std::size_t> index(case_shape.size());
    auto index_of = [&](std::size_t c) {  // row-major case c along the case dims
      for (std::size_t d = case_shape.size(); d-- > 0;) {
        index[d] = c % case_shape[d];
        c /= case_shape[d];
      }
    };
    std::vector<std::pair<std::string, std::vector<double>>> numeric;
    std::vector<std::pair<std::string, std::string>> strings;
    for (std::size_t c = 0; c < cases; ++c) {
      if (from[c] < 0) continue;
      index_of(c);
      numeric.clear();
      strings.clear();
      for (const Column& col : columns) {
        const auto i = static_cast<std::size_t>(from[c]);
        if (col.v->type == cube::Variable::Type::str) {
          strings.push_back({col.v->name, col.strings[i][c]});
        } else {
          const auto* x = col.numeric[i].data() + c * col.per_case;
          numeric.push_back({col.v->name, std::vector<double>(x, x + col.per_case)});
        }
      }
      w.write_case(index, numeric, strings);
    }
    w.sync();
    for (std::size_t c = 0; c < cases; ++c) {
      if (from[c] < 0) continue;
      index_of(c);
      w.write_status(index, status[from[c]][c]);
    }
    w.set_attribute("finished_utc", utc_now());
    w.close();
  }
  std::filesystem::rename(aside, out);
  rep.written = true;
  return rep;
}

}  // namespace rs::runner
