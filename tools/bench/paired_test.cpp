#include "paired.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace aloft::bench {
namespace {

// A run's CSV with the columns --paired reads: (world, seed, value) per episode.
CsvTable run_of(const std::string& label, const std::vector<std::vector<std::string>>& episodes,
                const std::string& config_id = "0") {
  CsvTable table;
  table.header = {"episode", "config_id", "config", "world", "seed", "value"};
  int index = 0;
  for (const auto& e : episodes) {
    table.rows.push_back({std::to_string(index++), config_id, label, e[0], e[1], e[2]});
  }
  return table;
}

TEST(BenchPaired, DifferencesAndTheirStandardErrorByHand) {
  // Pairs (w1: 10 vs 7), (w2: 20 vs 21), (w3: 30 vs 26): differences 3, −1, 4, mean 2, sample
  // sd √7 (deviations 1, −3, 2), se √7 / √3. w4 is only in A and is left out.
  const CsvTable a =
      run_of("new", {{"w1", "1", "10"}, {"w2", "2", "20"}, {"w3", "3", "30"}, {"w4", "4", "99"}});
  const CsvTable b = run_of("old", {{"w3", "3", "26"}, {"w1", "1", "7"}, {"w2", "2", "21"}});
  std::string error;
  const auto c = compare_paired(a, "a.csv", b, "b.csv", error);
  ASSERT_TRUE(c) << error;
  EXPECT_EQ(c->pairs, 3u);
  EXPECT_DOUBLE_EQ(c->mean_a, 20.0);
  EXPECT_DOUBLE_EQ(c->mean_b, 18.0);
  EXPECT_DOUBLE_EQ(c->mean_difference, 2.0);
  EXPECT_NEAR(c->standard_error, std::sqrt(7.0 / 3.0), 1e-12);
  EXPECT_EQ(c->a_better, 2u);
  EXPECT_EQ(c->b_better, 1u);
  EXPECT_NE(paired_report(*c).find("| new | old | 3 | 20.00 | 18.00 | 2.00 | 1.53 | 2 | 1 |"),
            std::string::npos)
      << paired_report(*c);
}

TEST(BenchPaired, TheSameWorldWithAnotherSeedIsAnotherEpisode) {
  const CsvTable a = run_of("a", {{"w", "1", "1"}, {"w", "2", "2"}});
  const CsvTable b = run_of("b", {{"w", "1", "0"}, {"w", "3", "5"}});
  std::string error;
  EXPECT_FALSE(compare_paired(a, "a.csv", b, "b.csv", error));
  EXPECT_NE(error.find("share 1 episodes"), std::string::npos) << error;
}

TEST(BenchPaired, RefusesWhatItCannotPairHonestly) {
  std::string error;
  const CsvTable good = run_of("a", {{"w1", "1", "1"}, {"w2", "2", "2"}});
  CsvTable two_configs = run_of("a", {{"w1", "1", "1"}, {"w2", "2", "2"}});
  two_configs.rows[1][1] = "1";
  EXPECT_FALSE(compare_paired(two_configs, "sweep.csv", good, "b.csv", error));
  EXPECT_NE(error.find("sweep.csv holds more than one configuration"), std::string::npos) << error;
  const CsvTable twice = run_of("a", {{"w1", "1", "1"}, {"w1", "1", "2"}});
  EXPECT_FALSE(compare_paired(good, "a.csv", twice, "twice.csv", error));
  EXPECT_NE(error.find("twice.csv: row 3: world w1 seed 1 appears twice"), std::string::npos)
      << error;
  const CsvTable not_finite = run_of("a", {{"w1", "1", "nan"}, {"w2", "2", "2"}});
  EXPECT_FALSE(compare_paired(good, "a.csv", not_finite, "nan.csv", error));
  EXPECT_NE(error.find("nan.csv: row 2: value 'nan' is not a finite number"), std::string::npos)
      << error;
  CsvTable other;
  other.header = {"planner", "n_obs"};
  EXPECT_FALSE(compare_paired(good, "a.csv", other, "default.yaml", error));
  EXPECT_NE(error.find("default.yaml: not an aloft-bench CSV"), std::string::npos) << error;
}

}  // namespace
}  // namespace aloft::bench
