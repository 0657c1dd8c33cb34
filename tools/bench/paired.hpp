// aloft-bench --paired A.csv B.csv: two runs of one configuration each on the same worlds,
// compared episode by episode (the same world and seed in both) — the mean of the per-episode
// differences and its standard error, which are far tighter than the two runs' own confidence
// intervals because both flew the same truth. Plain functions; any thread may call them.
#pragma once

#include "csv_table.hpp"

#include <cstddef>
#include <optional>
#include <string>

namespace aloft::bench {

struct PairedComparison {
  std::string label_a, label_b;  // each run's config label
  std::size_t pairs = 0;         // episodes in both
  double mean_a = 0.0, mean_b = 0.0;
  double mean_difference = 0.0;            // of A − B
  double standard_error = 0.0;             // of mean_difference: sd of the differences / √pairs
  std::size_t a_better = 0, b_better = 0;  // episodes where one scored strictly more
};

// Nothing, with `error` naming which file and why, for a table without the world, seed, config_id
// or value columns, with more than one configuration, with an episode twice, with a value that is
// not a finite number, or for fewer than two episodes in common.
std::optional<PairedComparison> compare_paired(const CsvTable& a, const std::string& name_a,
                                               const CsvTable& b, const std::string& name_b,
                                               std::string& error);

// Two Markdown lines: a header and the comparison's row.
std::string paired_report(const PairedComparison& comparison);

}  // namespace aloft::bench
