#include "summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <ostream>

namespace aloft::bench {
namespace {

struct Accumulator {
  std::string label;
  std::vector<double> values;
  double plan_ms_weighted = 0.0;
  double depth_weighted = 0.0;
  double plans = 0.0;
};

std::string fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", static_cast<unsigned>(c));
      out += buffer;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string json_number(double value) {
  return std::isfinite(value) ? format_number(value) : "null";
}

}  // namespace

std::optional<std::vector<ConfigSummary>> summarise(CsvTable& table, std::string& error) {
  const int episode = table.column(kColEpisode);
  const int config_id = table.column(kColConfigId);
  const int config = table.column(kColConfig);
  const int value = table.column(kColValue);
  const int plans = table.column(kColPlans);
  const int plan_ms = table.column(kColMeanPlanMs);
  const int depth = table.column(kColMeanDepth);
  for (const auto& [index, name] : {std::pair{episode, kColEpisode},
                                    {config_id, kColConfigId},
                                    {config, kColConfig},
                                    {value, kColValue},
                                    {plans, kColPlans},
                                    {plan_ms, kColMeanPlanMs},
                                    {depth, kColMeanDepth}}) {
    if (index < 0) {
      error = std::string("no column '") + name + "'";
      return std::nullopt;
    }
  }

  std::vector<std::pair<long long, std::size_t>> order;
  order.reserve(table.rows.size());
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const auto index = parse_integer(table.rows[r][static_cast<std::size_t>(episode)]);
    if (!index) {
      error = "row " + std::to_string(r + 1) + ": episode '" +
              table.rows[r][static_cast<std::size_t>(episode)] + "' is not an integer";
      return std::nullopt;
    }
    order.emplace_back(*index, r);
  }
  std::sort(order.begin(), order.end());
  for (std::size_t k = 1; k < order.size(); ++k) {
    if (order[k].first == order[k - 1].first) {
      error = "episode " + std::to_string(order[k].first) + " appears more than once";
      return std::nullopt;
    }
  }
  std::vector<std::vector<std::string>> sorted;
  sorted.reserve(order.size());
  for (const auto& [index, r] : order) sorted.push_back(std::move(table.rows[r]));
  table.rows = std::move(sorted);

  std::map<long long, Accumulator> groups;
  for (const auto& row : table.rows) {
    const auto get = [&](int column) { return row[static_cast<std::size_t>(column)]; };
    const auto id = parse_integer(get(config_id));
    const auto v = parse_number(get(value));
    const auto n = parse_number(get(plans));
    const auto ms = parse_number(get(plan_ms));
    const auto d = parse_number(get(depth));
    if (!id || !v || !n || !ms || !d) {
      const int bad = !id ? config_id : !v ? value : !n ? plans : !ms ? plan_ms : depth;
      error = "episode " + get(episode) + ": column " +
              table.header[static_cast<std::size_t>(bad)] + " is not a number ('" + get(bad) + "')";
      return std::nullopt;
    }
    if (!std::isfinite(*v)) {  // an episode's value is always finite: this file was edited
      error = "episode " + get(episode) + ": value is not finite ('" + get(value) + "')";
      return std::nullopt;
    }
    Accumulator& group = groups[*id];
    if (group.values.empty()) {
      group.label = get(config);
    } else if (group.label != get(config)) {
      error = "config_id " + get(config_id) + " has two labels: '" + group.label + "' and '" +
              get(config) + "'";
      return std::nullopt;
    }
    group.values.push_back(*v);
    group.plans += *n;
    group.plan_ms_weighted += *ms * *n;
    group.depth_weighted += *d * *n;
  }

  std::vector<ConfigSummary> summaries;
  for (const auto& [id, group] : groups) {
    ConfigSummary s;
    s.config_id = id;
    s.label = group.label;
    s.episodes = static_cast<int>(group.values.size());
    double sum = 0.0;
    for (const double v : group.values) sum += v;
    s.mean_value = sum / static_cast<double>(s.episodes);
    if (s.episodes >= 2) {
      double squares = 0.0;
      for (const double v : group.values) squares += (v - s.mean_value) * (v - s.mean_value);
      const double sd = std::sqrt(squares / static_cast<double>(s.episodes - 1));
      s.ci95 = 1.96 * sd / std::sqrt(static_cast<double>(s.episodes));
    }
    if (group.plans > 0.0) {
      s.mean_plan_ms = group.plan_ms_weighted / group.plans;
      s.mean_depth = group.depth_weighted / group.plans;
    }
    summaries.push_back(s);
  }
  return summaries;
}

void print_markdown(const std::vector<ConfigSummary>& summaries, std::ostream& out) {
  out << "| config | worlds | mean value | 95 % CI | mean plan ms | mean depth |\n"
      << "|---|---:|---:|---:|---:|---:|\n";
  for (const ConfigSummary& s : summaries) {
    out << "| " << s.label << " | " << s.episodes << " | " << fixed(s.mean_value, 2) << " | ±"
        << fixed(s.ci95, 2) << " | " << fixed(s.mean_plan_ms, 3) << " | " << fixed(s.mean_depth, 2)
        << " |\n";
  }
}

std::string json_line(const std::vector<ConfigSummary>& summaries) {
  if (summaries.empty()) {
    return "{\"worlds\": 0, \"mean_value\": null, \"ci95\": null, \"mean_plan_ms\": null, "
           "\"mean_depth\": null, \"config\": null}";
  }
  const ConfigSummary& s = summaries.back();
  return "{\"worlds\": " + std::to_string(s.episodes) +
         ", \"mean_value\": " + json_number(s.mean_value) + ", \"ci95\": " + json_number(s.ci95) +
         ", \"mean_plan_ms\": " + json_number(s.mean_plan_ms) +
         ", \"mean_depth\": " + json_number(s.mean_depth) +
         ", \"config\": " + json_string(s.label) + "}";
}

}  // namespace aloft::bench
