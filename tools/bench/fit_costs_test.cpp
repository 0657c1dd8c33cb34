#include "fit_costs.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace aloft::bench {
namespace {

// A table of measured episodes whose time is exactly the given unit costs × counts.
CsvTable synthetic(const std::array<double, kCostTerms>& seconds, int episodes) {
  CsvTable table;
  table.header = {"simulated_dynamics.sd", "deliberation_s"};
  for (const char* column : kCostColumns) table.header.emplace_back(column);
  for (int e = 0; e < episodes; ++e) {
    // Counts that vary independently of each other across episodes.
    const double plans = 10 + e % 7;
    const double counts[kCostTerms] = {
        plans, plans * (3000 + 400 * (e % 5)), plans * (3000 + 400 * (e % 5)) * (3 + 12 * (e % 3)),
        plans * (20 + 30 * (e % 4)), plans * (20 + 30 * (e % 4)) * (3 + 27 * ((e / 3) % 3))};
    double time_s = 0.0;
    for (std::size_t t = 0; t < kCostTerms; ++t) time_s += counts[t] * seconds[t];
    std::vector<std::string> row = {"measured", format_number(time_s)};
    for (const double count : counts) row.push_back(format_number(count));
    table.rows.push_back(row);
  }
  return table;
}

TEST(BenchFitCosts, RecoversTheUnitCostsOfExactData) {
  const std::array<double, kCostTerms> truth = {2e-4, 1.1e-7, 3.5e-9, 1.9e-7, 4.6e-8};
  std::string error;
  const auto fit = fit_costs(synthetic(truth, 60), error);
  ASSERT_TRUE(fit) << error;
  for (std::size_t t = 0; t < kCostTerms; ++t) {
    EXPECT_NEAR(fit->seconds[t], truth[t], 1e-6 * truth[t]) << kCostColumns[t];
    EXPECT_FALSE(fit->held_at_zero[t]);
  }
  EXPECT_NEAR(fit->r_squared, 1.0, 1e-9);
  EXPECT_EQ(fit->episodes, 60u);
}

TEST(BenchFitCosts, AZeroCostIsHeldAtZeroRatherThanFittedNegative) {
  // Exact data with no per-plan cost, plus a negative bias that plain least squares would give
  // the per-plan term: subtract 1e-5 s a plan from every time.
  const std::array<double, kCostTerms> truth = {0.0, 1e-7, 3e-9, 2e-7, 5e-8};
  CsvTable table = synthetic(truth, 40);
  for (auto& row : table.rows) {
    const double plans = *parse_number(row[2]);
    row[1] = format_number(*parse_number(row[1]) - 1e-5 * plans);
  }
  std::string error;
  const auto fit = fit_costs(table, error);
  ASSERT_TRUE(fit) << error;
  EXPECT_TRUE(fit->held_at_zero[0]);
  EXPECT_EQ(fit->seconds[0], 0.0);
  for (const double seconds : fit->seconds) EXPECT_GE(seconds, 0.0);
}

TEST(BenchFitCosts, UsesOnlyMeasuredEpisodesAndSaysWhatIsMissing) {
  CsvTable table = synthetic({1e-4, 1e-7, 1e-9, 1e-7, 1e-8}, 12);
  for (std::size_t r = 0; r < 4; ++r) table.rows[r][0] = "counted";
  std::string error;
  EXPECT_FALSE(fit_costs(table, error));  // 8 measured rows < 10
  EXPECT_NE(error.find("only 8 episodes"), std::string::npos) << error;

  CsvTable no_time = synthetic({1e-4, 1e-7, 1e-9, 1e-7, 1e-8}, 12);
  no_time.header[1] = "something_else";
  EXPECT_FALSE(fit_costs(no_time, error));
  EXPECT_NE(error.find("deliberation_s"), std::string::npos) << error;

  CsvTable garbage = synthetic({1e-4, 1e-7, 1e-9, 1e-7, 1e-8}, 12);
  garbage.rows[5][3] = "many";
  EXPECT_FALSE(fit_costs(garbage, error));
  EXPECT_NE(error.find("row 7, column utility_evaluations"), std::string::npos) << error;
}

TEST(BenchFitCosts, TheReportGivesConfigLinesScaledByTheSlowdown) {
  std::string error;
  const auto fit = fit_costs(synthetic({0.0, 1e-7, 2e-9, 3e-7, 4e-8}, 30), error);
  ASSERT_TRUE(fit) << error;
  const std::string report = cost_fit_report(*fit, 1000.0);
  EXPECT_NE(report.find("utility_evaluation_cost_s: 0.0001\n"), std::string::npos) << report;
  EXPECT_NE(report.find("simulation_particle_cost_s: 4e-05\n"), std::string::npos) << report;
}

}  // namespace
}  // namespace aloft::bench
