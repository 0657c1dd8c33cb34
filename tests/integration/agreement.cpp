#include "agreement.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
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

}  // namespace aloft::hil
