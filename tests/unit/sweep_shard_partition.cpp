// How `run --shard K/N` splits a plan (sweeps/spec/shard_partition.hpp). References: the definition
// of a partition (every case in exactly one shard); Graham's bound on longest-processing-time
// assignment, largest load <= (4/3 - 1/(3N)) max(mean load, largest piece) (SIAM J. Appl. Math. 17,
// 1969); and splits worked out by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "sweeps/spec/case_cost.hpp"
#include "sweeps/spec/prerequisites.hpp"
#include "sweeps/spec/shard_partition.hpp"
#include "tests/support/sweep_plan_of.hpp"

namespace rs::sweep {
namespace {

void expect_partition(const Plan& p, const ShardPartition& s) {
  std::vector<int> seen(p.size(), 0);
  for (const auto& shard : s.cases) {
    EXPECT_TRUE(std::is_sorted(shard.begin(), shard.end()));
    for (const std::size_t id : shard) ++seen[id];
  }
  for (std::size_t id = 0; id < p.size(); ++id) EXPECT_EQ(seen[id], 1) << "case " << id;
}

void expect_graham(const ShardPartition& s) {
  double total = 0.0, largest = 0.0;
  for (const double l : s.load) total += l, largest = std::max(largest, l);
  const auto n = static_cast<double>(s.load.size());
  EXPECT_LE(largest, (4.0 / 3.0 - 1.0 / (3.0 * n)) * std::max(total / n, s.largest_piece) * (1 + 1e-12));
}

TEST(ShardPartition, EveryCaseInExactlyOneShardAndBalancedWithinGrahamsBound) {
  // Twelve flight conditions of very different cost (1 + (mu / 0.35)^7: 1.003 at 0.15, 2.5 at 0.40).
  const Plan p = rs::test::plan_of(
      "[axes]\nflight.mu = [0.15, 0.20, 0.25, 0.30, 0.35, 0.40]\nflight.CW = [0.005, 0.006]\n",
      "shards.toml");
  for (int n : {1, 2, 3, 5, 12, 20}) {
    const ShardPartition s = partition_shards(p, n);
    ASSERT_EQ(s.cases.size(), static_cast<std::size_t>(n));
    expect_partition(p, s);
    expect_graham(s);
    EXPECT_EQ(s.split_groups, 0u);  // every case its own prerequisite: nothing to split
  }
  // By hand, N = 2 (case id = 2 i_mu + i_CW; C_W does not change the estimate): the costs come in
  // equal pairs, costliest first 10, 11, 8, 9, ...; the first of each pair finds the shards equally
  // loaded and goes to shard 0, the second to shard 1. So each shard holds one case of every mu.
  const ShardPartition two = partition_shards(p, 2);
  EXPECT_EQ(two.cases[0], (std::vector<std::size_t>{0, 2, 4, 6, 8, 10}));
  EXPECT_EQ(two.cases[1], (std::vector<std::size_t>{1, 3, 5, 7, 9, 11}));
  EXPECT_DOUBLE_EQ(two.load[0], two.load[1]);
  // Deterministic: the same plan and N give the same shards.
  EXPECT_EQ(partition_shards(p, 5).cases, partition_shards(p, 5).cases);
}

TEST(ShardPartition, AGroupLargerThanAShardsShareIsSplit) {
  // One flight condition, 8 torsion frequencies: one prerequisite shared by all 8 cases. Over 4
  // shards it is split into 4 pieces of 2 cases (by hand: equal costs, cut at each quarter), each
  // shard computing the prerequisite again.
  const Plan p = rs::test::plan_of(
      "[axes]\nblade.torsion_frequency = [3.6, 3.7, 3.8, 3.9, 4.0, 4.1, 4.2, 4.3]\n", "split.toml");
  const auto g = group_by_prerequisite(p, rs::test::all_ids(p));
  ASSERT_EQ(g.size(), 1u);
  const ShardPartition s = partition_shards(p, 4);
  expect_partition(p, s);
  EXPECT_EQ(s.split_groups, 1u);
  EXPECT_EQ(s.pieces, 4u);
  for (const auto& shard : s.cases) EXPECT_EQ(shard.size(), 2u);
  EXPECT_EQ(s.cases[0], (std::vector<std::size_t>{0, 1}));
  // More shards than cases: some stay empty, none holds a case twice.
  const ShardPartition many = partition_shards(p, 11);
  expect_partition(p, many);
  std::size_t empty = 0;
  for (const auto& shard : many.cases) empty += shard.empty();
  EXPECT_EQ(empty, 3u);
}

TEST(ShardPartition, ParsesKOfN) {
  const ShardId s = parse_shard("3/8");
  EXPECT_EQ(s.index, 3);
  EXPECT_EQ(s.count, 8);
  for (const char* bad : {"8/8", "-1/4", "1", "1/0", "a/4", "1/4x", "/4", "1/"})
    EXPECT_THROW(parse_shard(bad), std::invalid_argument) << bad;
  try {
    parse_shard("4/4");
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--shard '4/4': expected K/N with 0 <= K < N"), std::string::npos);
  }
}

}  // namespace
}  // namespace rs::sweep
