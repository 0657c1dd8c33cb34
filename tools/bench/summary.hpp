// Per-configuration summaries of aloft-bench's episode table: computed from the CSV cells
// themselves, so a run and a --merge of its shards print the same figures to the last digit.
// Plain functions of their arguments; any thread may call them.
#pragma once

#include "csv_table.hpp"

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace aloft::bench {

// Columns the summaries read (every episode CSV has them).
inline constexpr const char* kColEpisode = "episode";
inline constexpr const char* kColConfigId = "config_id";
inline constexpr const char* kColConfig = "config";
inline constexpr const char* kColValue = "value";
inline constexpr const char* kColPlans = "plans";
inline constexpr const char* kColMeanPlanMs = "mean_plan_ms";
inline constexpr const char* kColMeanDepth = "mean_depth";

struct ConfigSummary {
  long long config_id = 0;
  std::string label;
  int episodes = 0;
  double mean_value = 0.0;
  double ci95 = 0.0;  // 1.96 · sample sd / √n; 0 for n < 2
  // Plan-weighted over the configuration's episodes: Σ(episode mean × plans) / Σ plans, as
  // charged; 0 when no plan was made.
  double mean_plan_ms = 0.0;
  double mean_depth = 0.0;
};

// Sorts the rows by episode index, then summarises each configuration (ascending config_id;
// configurations without rows are absent). Nothing, with `error`, when a column is missing, a cell
// is not a number, or an episode index appears twice.
std::optional<std::vector<ConfigSummary>> summarise(CsvTable& table, std::string& error);

// The Markdown table (header and one row per configuration).
void print_markdown(const std::vector<ConfigSummary>& summaries, std::ostream& out);
// {"worlds": n, "mean_value": …, "ci95": …, "mean_plan_ms": …, "mean_depth": …, "config": "…"}
// for the last configuration (worlds 0 and nulls when there is none).
std::string json_line(const std::vector<ConfigSummary>& summaries);

}  // namespace aloft::bench
