// aloft-bench's run: the grid of configurations × worlds × repeats, each cell one lock-step
// episode (run_episode), spread over worker threads that pull episode indices from one atomic
// counter and store each result at its index, so the table is the same for any --jobs under
// sd off/counted. Global episode index i = (config_id · W + world) · R + repeat (W worlds,
// R repeats); a shard K/M runs the indices with i % M == K.
#pragma once

#include "csv_table.hpp"
#include "summary.hpp"

#include "aloft/config/config.hpp"
#include "aloft/execution/episode.hpp"
#include "aloft/world/scenario.hpp"

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace aloft::bench {

struct Configuration {
  std::string label;   // the swept assignments, "key=value key=value"; "base" without a sweep
  AloftConfig config;  // its planner.kind is the planner flown (the CSV's planner column)
};

struct BenchWorld {
  std::string name;  // "random:SEED" or the scenario file as given
  Scenario scenario;
  std::uint64_t first_seed = 0;  // episode seed of repeat r: first_seed + r
};

struct RunPlan {
  std::vector<Configuration> configurations;
  // Scenario files, or (when empty) random_worlds random worlds: world k is drawn in the worker
  // that flies it, make_random_world(random_seed0 + k), episode seed random_seed0 + k.
  std::vector<BenchWorld> worlds;
  long long random_worlds = 0;
  std::uint64_t random_seed0 = 0;
  double duration_s = 0.0;  // > 0: replaces every world's mission duration
  int repeats = 1;
  int shard = 0;
  int shards = 1;
  int jobs = 1;
  double planning_budget_s = 0.0;  // measured only; <= 0: none (Deadline::never)
  bool progress = true;
};

// The CSV's config columns: every config key but planner.kind, in list_config's order; the
// planner column, before them, holds planner.kind's value (so the columns are what they were
// before planner.kind was a key, and old CSVs merge and pair with new ones).
std::vector<ConfigEntry> config_columns(const AloftConfig& config);

// Runs the plan; the table has one row per episode of the shard, in index order. Nothing, with
// `error`, when an episode throws (the first such error by index).
std::optional<CsvTable> run_bench(const RunPlan& plan, std::ostream& progress, std::string& error);

}  // namespace aloft::bench
