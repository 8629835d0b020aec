// The sweep's cache of actuator tables: one copy per file, the same parameters as a table loaded on its
// own (reference: AfcSchedule::load and MicroflapTable::load themselves), and a bad file is an error
// every time it is asked for, never a cached half-table.
#include <gtest/gtest.h>

#include <fstream>
#include <thread>
#include <vector>

#include "engine/actuators/table_cache.hpp"
#include "engine/config/config_error.hpp"
#include "tests/support/scratch_path.hpp"

namespace {

TEST(TableCache, OneCopyPerFileWithTheParametersOfAFreshLoad) {
  rs::actuators::TableCache cache;
  const auto a = cache.afc("");
  EXPECT_EQ(a, cache.afc(""));
  const auto fresh = rs::actuators::AfcSchedule::load("");
  for (double m = 0.2; m < 0.8; m += 0.07)
    for (double alpha = -0.05; alpha < 0.2; alpha += 0.031) {
      rs::actuators::AfcParams p, q;
      EXPECT_EQ(a->evaluate(m, alpha, p), fresh.evaluate(m, alpha, q));
      for (int k = 0; k < 6; ++k) {
        EXPECT_EQ(p.K[k], q.K[k]);
        EXPECT_EQ(p.tau[k], q.tau[k]);
      }
    }
  EXPECT_EQ(cache.microflap(""), cache.microflap(""));
}

TEST(TableCache, ThreadsShareOneLoad) {
  rs::actuators::TableCache cache;
  std::vector<std::shared_ptr<const rs::actuators::AfcSchedule>> got(4);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) threads.emplace_back([&, t] { got[t] = cache.afc(""); });
  for (auto& t : threads) t.join();
  for (const auto& g : got) EXPECT_EQ(g, got[0]);
}

TEST(TableCache, ABadFileFailsEachTime) {
  const auto path = rs::test::scratch_path("bad_afc.csv").string();
  std::ofstream(path) << "mach,alpha_deg\n0.3,1\n";
  rs::actuators::TableCache cache;
  EXPECT_THROW(cache.afc(path), rs::ConfigError);
  EXPECT_THROW(cache.afc(path), rs::ConfigError);
}

}  // namespace
