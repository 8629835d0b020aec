#include "sweeps/spec/shard_partition.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <stdexcept>
#include <string>

#include "sweeps/spec/case_cost.hpp"
#include "sweeps/spec/prerequisites.hpp"

namespace rs::sweep {

ShardId parse_shard(std::string_view text) {
  const auto bad = [&] {
    return std::invalid_argument("--shard '" + std::string(text) + "': expected K/N with 0 <= K < N <= " +
                                 std::to_string(kMaxShards) + " (shard K of N, counted from 0)");
  };
  const std::size_t slash = text.find('/');
  if (slash == std::string_view::npos) throw bad();
  ShardId s;
  const auto read = [&](std::string_view part, int& v) {
    const auto r = std::from_chars(part.data(), part.data() + part.size(), v);
    return r.ec == std::errc() && r.ptr == part.data() + part.size() && !part.empty();
  };
  if (!read(text.substr(0, slash), s.index) || !read(text.substr(slash + 1), s.count)) throw bad();
  if (s.count < 1 || s.count > kMaxShards || s.index < 0 || s.index >= s.count) throw bad();
  return s;
}

ShardPartition partition_shards(const Plan& plan, int count) {
  if (count < 1 || count > kMaxShards)
    throw std::invalid_argument("shard count " + std::to_string(count) +
                                ": must be >= 1 and <= " + std::to_string(kMaxShards));
  std::vector<std::size_t> all(plan.size());
  std::iota(all.begin(), all.end(), std::size_t{0});
  const PrerequisiteGroups groups = group_by_prerequisite(plan, all);
  std::vector<double> cost(plan.size());
  double total = 0.0;
  for (std::size_t id = 0; id < plan.size(); ++id)
    total += cost[id] = relative_case_cost(plan, point(plan, id));
  // A shared prerequisite costs prerequisite_cost_share of its cases (case_cost.hpp).
  struct Piece {
    std::size_t first, last;  // into groups.cases
    double cost;
  };
  std::vector<Piece> pieces;
  ShardPartition out;
  const double share = total / count;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const std::size_t a = groups.starts[g], b = groups.starts[g + 1];
    if (a == b) continue;
    double c = 0.0;
    for (std::size_t k = a; k < b; ++k) c += cost[groups.cases[k]];
    const double overhead =
        groups.shared(g) ? prerequisite_cost_share(plan) * c / static_cast<double>(b - a) : 0.0;
    const auto n =
        static_cast<std::size_t>(std::clamp(std::ceil((c + overhead) / share - 1e-9), 1.0,
                                            static_cast<double>(std::min<std::size_t>(b - a, count))));
    if (n > 1) ++out.split_groups;
    // n contiguous runs of the group's cases: a case joins the current piece while its cost's
    // midpoint lies below the piece's share of the running cost, leaving a case for every piece to come.
    std::size_t k = a;
    double run = 0.0;
    for (std::size_t p = 1; p <= n; ++p) {
      const std::size_t start = k;
      const double until = c * static_cast<double>(p) / static_cast<double>(n);
      double piece = 0.0;
      while (k < b) {
        const double x = cost[groups.cases[k]];
        const bool room = b - (k + 1) >= n - p;
        if (k > start && p < n && (!room || run + 0.5 * x > until)) break;
        run += x;
        piece += x;
        ++k;
      }
      pieces.push_back({start, k, piece + overhead});
    }
  }
  std::vector<std::size_t> order(pieces.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return pieces[x].cost > pieces[y].cost; });
  out.cases.assign(count, {});
  out.load.assign(count, 0.0);
  for (const std::size_t i : order) {
    const auto least =
        static_cast<std::size_t>(std::min_element(out.load.begin(), out.load.end()) - out.load.begin());
    out.load[least] += pieces[i].cost;
    for (std::size_t k = pieces[i].first; k < pieces[i].last; ++k)
      out.cases[least].push_back(groups.cases[k]);
    out.largest_piece = std::max(out.largest_piece, pieces[i].cost);
  }
  for (auto& c : out.cases) std::sort(c.begin(), c.end());
  out.pieces = pieces.size();
  return out;
}

std::string describe_shards(const Plan& plan, int count) {
  const ShardPartition p = partition_shards(plan, count);
  double total = 0.0, largest = 0.0;
  for (const double l : p.load) total += l, largest = std::max(largest, l);
  const double mean = total / count;
  // Graham: LPT's largest load is at most (4/3 - 1/(3N)) of the optimum, itself at least the mean
  // load and the largest piece.
  const double bound = (4.0 / 3.0 - 1.0 / (3.0 * count)) * std::max(mean, p.largest_piece);
  std::string s = "shards: " + std::to_string(count) + " (" + std::to_string(p.pieces) +
                  " prerequisite groups or pieces of them; " + std::to_string(p.split_groups) +
                  " groups split, their prerequisite computed in each shard that has their cases)\n";
  char line[160];
  for (int k = 0; k < count; ++k) {
    std::snprintf(line, sizeof line, "  shard %d: %zu cases, estimated load %.3g\n", k, p.cases[k].size(),
                  p.load[k]);
    s += line;
  }
  std::snprintf(line, sizeof line,
                "  balance (largest / mean load): %.3f; longest-processing-time bound: largest <= %.3g\n",
                mean > 0 ? largest / mean : 1.0, bound);
  s += line;
  return s;
}

}  // namespace rs::sweep
