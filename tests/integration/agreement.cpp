#include "agreement.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <numeric>
#include <regex>
#include <sstream>

namespace aloft::hil {

std::optional<double> final_value(const std::string& text) {
  std::smatch match;
  if (!std::regex_search(text, match, std::regex("\\{\"value\": (-?[0-9.e+-]+),")))
    return std::nullopt;
  return std::stod(match[1]);
}

std::vector<double> bench_reference_values(const std::string& csv_file) {
  std::ifstream in(csv_file);
  std::string header;
  if (!std::getline(in, header)) return {};
  std::vector<std::string> names;
  std::stringstream head(header);
  for (std::string cell; std::getline(head, cell, ',');) names.push_back(cell);
  const auto found = std::find(names.begin(), names.end(), "value");
  if (found == names.end()) return {};
  const auto column = found - names.begin();
  std::vector<double> values;
  for (std::string line; std::getline(in, line);) {
    std::stringstream row(line);
    std::string cell;
    for (long i = 0; i <= column && std::getline(row, cell, ','); ++i) {
    }
    values.push_back(std::stod(cell));
  }
  return values;
}

double mean_of(const std::vector<double>& values) {
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

double rank_sum_z(const std::vector<double>& a, const std::vector<double>& b) {
  double u = 0.0;  // pairs (x in a, y in b) with x > y, halves for ties
  for (const double x : a) {
    for (const double y : b) u += x > y ? 1.0 : x == y ? 0.5 : 0.0;
  }
  const double n = static_cast<double>(a.size()), m = static_cast<double>(b.size());
  return (u - n * m / 2.0) / std::sqrt(n * m * (n + m + 1.0) / 12.0);
}

Agreement expect_agreement(const std::vector<double>& live, const std::vector<double>& bench,
                           const std::string& label) {
  Agreement agreement;
  agreement.live_mean = mean_of(live);
  agreement.bench_mean = mean_of(bench);
  agreement.rank_sum_z = rank_sum_z(live, bench);
  std::vector<double> sorted = live;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t half = sorted.size() / 2;
  agreement.live_median =
      sorted.size() % 2 == 0 ? 0.5 * (sorted[half - 1] + sorted[half]) : sorted[half];
  const auto [low, high] = std::minmax_element(bench.begin(), bench.end());
  agreement.bench_low = *low;
  agreement.bench_high = *high;
  std::cout << label << "live mean of " << live.size() << " runs " << agreement.live_mean
            << " (median " << agreement.live_median << "), bench mean of " << bench.size() << " "
            << agreement.bench_mean << " (range " << agreement.bench_low << " .. "
            << agreement.bench_high << "), rank-sum z " << agreement.rank_sum_z << '\n';
  ::testing::Test::RecordProperty("live_mean", std::to_string(agreement.live_mean));
  ::testing::Test::RecordProperty("bench_mean", std::to_string(agreement.bench_mean));
  ::testing::Test::RecordProperty("rank_sum_z", std::to_string(agreement.rank_sum_z));
  EXPECT_LE(std::abs(agreement.rank_sum_z), kZ995);
  EXPECT_GE(agreement.live_median, agreement.bench_low);
  EXPECT_LE(agreement.live_median, agreement.bench_high);
  return agreement;
}

}  // namespace aloft::hil
