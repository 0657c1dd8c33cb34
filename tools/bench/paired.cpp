#include "paired.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <utility>

namespace aloft::bench {
namespace {

using EpisodeKey = std::pair<std::string, std::string>;  // world, seed

struct Run {
  std::string label;
  std::map<EpisodeKey, double> values;
};

std::optional<Run> read_run(const CsvTable& table, const std::string& name, std::string& error) {
  const int world = table.column("world"), seed = table.column("seed");
  const int config = table.column("config_id"), label = table.column("config");
  const int value = table.column("value");
  if (world < 0 || seed < 0 || config < 0 || label < 0 || value < 0) {
    error = name + ": not an aloft-bench CSV (it needs world, seed, config_id, config, value)";
    return std::nullopt;
  }
  Run run;
  std::string config_id;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const std::vector<std::string>& row = table.rows[r];
    const std::string where = name + ": row " + std::to_string(r + 2);
    if (r == 0) {
      config_id = row[config];
      run.label = row[label];
    } else if (row[config] != config_id) {
      error = name + " holds more than one configuration (config_id " + config_id + " and " +
              row[config] + "); --paired compares one run against one";
      return std::nullopt;
    }
    const std::optional<double> v = parse_number(row[value]);
    if (!v || !std::isfinite(*v)) {
      error = where + ": value '" + row[value] + "' is not a finite number";
      return std::nullopt;
    }
    if (!run.values.emplace(EpisodeKey{row[world], row[seed]}, *v).second) {
      error = where + ": world " + row[world] + " seed " + row[seed] + " appears twice";
      return std::nullopt;
    }
  }
  return run;
}

std::string fixed(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  return buffer;
}

}  // namespace

std::optional<PairedComparison> compare_paired(const CsvTable& a, const std::string& name_a,
                                               const CsvTable& b, const std::string& name_b,
                                               std::string& error) {
  const std::optional<Run> run_a = read_run(a, name_a, error);
  if (!run_a) return std::nullopt;
  const std::optional<Run> run_b = read_run(b, name_b, error);
  if (!run_b) return std::nullopt;
  PairedComparison c;
  c.label_a = run_a->label;
  c.label_b = run_b->label;
  double sum_a = 0.0, sum_b = 0.0, sum_d = 0.0, sum_dd = 0.0;
  for (const auto& [key, value_a] : run_a->values) {
    const auto found = run_b->values.find(key);
    if (found == run_b->values.end()) continue;
    const double d = value_a - found->second;
    ++c.pairs;
    sum_a += value_a;
    sum_b += found->second;
    sum_d += d;
    sum_dd += d * d;
    if (d > 0.0) ++c.a_better;
    if (d < 0.0) ++c.b_better;
  }
  if (c.pairs < 2) {
    error = name_a + " and " + name_b + " share " + std::to_string(c.pairs) +
            " episodes (the same world and seed); --paired needs at least 2";
    return std::nullopt;
  }
  const auto n = static_cast<double>(c.pairs);
  c.mean_a = sum_a / n;
  c.mean_b = sum_b / n;
  c.mean_difference = sum_d / n;
  const double variance =
      std::max(0.0, (sum_dd - n * c.mean_difference * c.mean_difference) / (n - 1.0));
  c.standard_error = std::sqrt(variance / n);
  return c;
}

std::string paired_report(const PairedComparison& c) {
  return "| A | B | pairs | mean A | mean B | A − B | se | A better | B better |\n"
         "|---|---|---:|---:|---:|---:|---:|---:|---:|\n| " +
         c.label_a + " | " + c.label_b + " | " + std::to_string(c.pairs) + " | " +
         fixed(c.mean_a, 2) + " | " + fixed(c.mean_b, 2) + " | " + fixed(c.mean_difference, 2) +
         " | " + fixed(c.standard_error, 2) + " | " + std::to_string(c.a_better) + " | " +
         std::to_string(c.b_better) + " |\n";
}

}  // namespace aloft::bench
