#include "summary.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

namespace aloft::bench {
namespace {

CsvTable table_of(const std::vector<std::vector<std::string>>& rows) {
  CsvTable table;
  table.header = {kColEpisode, kColConfigId,   kColConfig,   kColValue,
                  kColPlans,   kColMeanPlanMs, kColMeanDepth};
  table.rows = rows;
  return table;
}

TEST(BenchSummary, MeanCiAndPlanWeightedFiguresByHand) {
  // Config 0: values 10, 20, 30 → mean 20, sample sd 10, CI 1.96 · 10 / √3. Plans 1 and 3 with
  // mean plan ms 100 and 200 → (100 + 600) / 4 = 175; depth (1 + 3 · 2) / 4 = 1.75.
  CsvTable table = table_of({{"2", "0", "a", "30", "0", "0", "0"},
                             {"0", "0", "a", "10", "1", "100", "1"},
                             {"1", "0", "a", "20", "3", "200", "2"},
                             {"3", "1", "b", "-5", "2", "50", "1"}});
  std::string error;
  const auto summaries = summarise(table, error);
  ASSERT_TRUE(summaries) << error;
  ASSERT_EQ(summaries->size(), 2u);
  const ConfigSummary& a = (*summaries)[0];
  EXPECT_EQ(a.label, "a");
  EXPECT_EQ(a.episodes, 3);
  EXPECT_DOUBLE_EQ(a.mean_value, 20.0);
  EXPECT_NEAR(a.ci95, 1.96 * 10.0 / std::sqrt(3.0), 1e-12);
  EXPECT_DOUBLE_EQ(a.mean_plan_ms, 175.0);
  EXPECT_DOUBLE_EQ(a.mean_depth, 1.75);
  EXPECT_EQ((*summaries)[1].ci95, 0.0);  // one episode
  EXPECT_EQ(table.rows[0][0], "0");      // sorted by episode index

  std::ostringstream markdown;
  print_markdown(*summaries, markdown);
  EXPECT_NE(markdown.str().find("| a | 3 | 20.00 |"), std::string::npos) << markdown.str();
  const std::string json = json_line(*summaries);
  EXPECT_NE(json.find("\"worlds\": 1"), std::string::npos) << json;
  EXPECT_NE(json.find("\"mean_value\": -5"), std::string::npos) << json;
  EXPECT_NE(json.find("\"config\": \"b\""), std::string::npos) << json;
}

TEST(BenchSummary, DuplicateEpisodesAndBadCellsAreRefused) {
  std::string error;
  CsvTable twice =
      table_of({{"0", "0", "a", "1", "1", "1", "1"}, {"0", "0", "a", "2", "1", "1", "1"}});
  EXPECT_FALSE(summarise(twice, error));
  EXPECT_NE(error.find("0"), std::string::npos) << error;

  CsvTable bad = table_of({{"0", "0", "a", "lots", "1", "1", "1"}});
  EXPECT_FALSE(summarise(bad, error));
  EXPECT_NE(error.find("value"), std::string::npos) << error;

  CsvTable not_finite = table_of({{"0", "0", "a", "nan", "1", "1", "1"}});
  EXPECT_FALSE(summarise(not_finite, error));
  EXPECT_EQ(error, "episode 0: value is not finite ('nan')");

  CsvTable missing;
  missing.header = {kColEpisode};
  EXPECT_FALSE(summarise(missing, error));
}

}  // namespace
}  // namespace aloft::bench
