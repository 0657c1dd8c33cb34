#include "runner.hpp"

#include "thread_cpu_clock.hpp"

#include "aloft/config/episode_options.hpp"
#include "aloft/planning/deadline.hpp"
#include "aloft/world/random_world.hpp"

#include <unistd.h>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <limits>
#include <mutex>
#include <ostream>
#include <thread>

namespace aloft::bench {
namespace {

const char* end_name(EpisodeEnd end) {
  switch (end) {
    case EpisodeEnd::running: return "running";
    case EpisodeEnd::finished: return "finished";
    case EpisodeEnd::duration: return "duration";
  }
  return "?";
}

// The key whose value is the planner column.
constexpr const char* kPlannerKey = "planner.kind";

std::vector<std::string> header_for(const AloftConfig& config) {
  std::vector<std::string> header = {kColEpisode, "config_id", "config", "planner"};
  for (const ConfigEntry& entry : config_columns(config)) header.push_back(entry.key);
  for (const char* name : {"world",
                           "world_seed",
                           "seed",
                           "value",
                           "time_cost",
                           "danger_cost",
                           "classification_reward",
                           "finish_reward",
                           "end",
                           "finished",
                           "classified",
                           "sim_time_s",
                           "plans",
                           "plans_applied",
                           "mean_plan_ms",
                           "max_plan_ms",
                           "deliberation_s",
                           "mean_depth",
                           "utility_evaluations",
                           "simulation_steps",
                           "utility_particle_terms",
                           "simulation_particle_steps",
                           "refused_commands",
                           "plans_skipped",
                           "plans_kept",
                           "mean_n_obs",
                           "mean_n_pfs",
                           "mean_n_pg"}) {
    header.emplace_back(name);
  }
  return header;
}

std::vector<std::string> result_cells(const std::string& world, const Scenario& scenario,
                                      std::uint64_t seed, const EpisodeResult& r) {
  return {world,
          std::to_string(scenario.seed),
          std::to_string(seed),
          format_number(r.value),
          format_number(r.score.time_cost),
          format_number(r.score.danger_cost),
          format_number(r.score.classification_reward),
          format_number(r.score.finish_reward),
          end_name(r.end),
          r.finished ? "1" : "0",
          std::to_string(r.classified),
          format_number(r.sim_time_s),
          std::to_string(r.plans_made),
          std::to_string(r.plans_applied),
          format_number(r.mean_deliberation_s * 1000.0),
          format_number(r.max_deliberation_s * 1000.0),
          format_number(r.total_deliberation_s),
          format_number(r.mean_depth_reached),
          std::to_string(r.utility_evaluations),
          std::to_string(r.simulation_steps),
          std::to_string(r.utility_particle_terms),
          std::to_string(r.simulation_particle_steps),
          std::to_string(r.refused_commands),
          std::to_string(r.plans_skipped),
          std::to_string(r.plans_kept),
          format_number(r.mean_n_obs),
          format_number(r.mean_n_pfs),
          format_number(r.mean_n_pg)};
}

std::string progress_line(long long done, long long total, double elapsed_s) {
  char buffer[160];
  const double rate = elapsed_s > 0.0 ? static_cast<double>(done) / elapsed_s : 0.0;
  std::snprintf(buffer, sizeof buffer, "aloft-bench: %lld/%lld episodes, %.1f/s, %.1f s", done,
                total, rate, elapsed_s);
  return buffer;
}

}  // namespace

std::vector<ConfigEntry> config_columns(const AloftConfig& config) {
  std::vector<ConfigEntry> entries = list_config(config);
  std::erase_if(entries, [](const ConfigEntry& entry) { return entry.key == kPlannerKey; });
  return entries;
}

std::optional<CsvTable> run_bench(const RunPlan& plan, std::ostream& progress, std::string& error) {
  const long long worlds =
      plan.worlds.empty() ? plan.random_worlds : static_cast<long long>(plan.worlds.size());
  const long long per_config = worlds * plan.repeats;
  const long long grid = per_config * static_cast<long long>(plan.configurations.size());

  std::vector<long long> indices;  // the shard's global indices, ascending
  for (long long i = plan.shard; i < grid; i += plan.shards) indices.push_back(i);

  // The configuration's columns, once per configuration.
  std::vector<std::vector<std::string>> config_cells;
  for (std::size_t c = 0; c < plan.configurations.size(); ++c) {
    const Configuration& configuration = plan.configurations[c];
    std::vector<std::string> cells = {std::to_string(c), configuration.label,
                                      configuration.config.planner_kind};
    for (const ConfigEntry& entry : config_columns(configuration.config)) {
      cells.push_back(entry.value);
    }
    config_cells.push_back(std::move(cells));
  }

  CsvTable table;
  table.header =
      header_for(plan.configurations.empty() ? AloftConfig{} : plan.configurations.front().config);
  table.rows.resize(indices.size());
  std::vector<std::string> errors(indices.size());

  std::atomic<std::size_t> next{0};
  std::atomic<long long> done{0};
  std::atomic<bool> failed{false};
  std::mutex mutex;
  std::condition_variable finished_cv;
  int workers_left = 0;

  const auto work = [&]() {
    // What `measured` charges; each worker owns one and only it reads it (run_episode's contract).
    const tools::ThreadCpuClock cpu_clock;
    for (;;) {
      const std::size_t k = next.fetch_add(1);
      if (k >= indices.size() || failed.load()) break;
      const long long i = indices[k];
      const auto c = static_cast<std::size_t>(i / per_config);
      const auto w = static_cast<std::size_t>((i % per_config) / plan.repeats);
      const auto r = static_cast<std::uint64_t>(i % plan.repeats);
      const Configuration& configuration = plan.configurations[c];
      BenchWorld random_world;
      if (plan.worlds.empty()) {
        random_world.first_seed = plan.random_seed0 + static_cast<std::uint64_t>(w);
        random_world.name = "random:" + std::to_string(random_world.first_seed);
      }
      const BenchWorld& world = plan.worlds.empty() ? random_world : plan.worlds[w];
      const std::uint64_t seed = world.first_seed + r;
      try {
        Scenario scenario;
        if (plan.worlds.empty())
          scenario = make_random_world(world.first_seed);
        else
          scenario = world.scenario;
        if (plan.duration_s > 0.0) scenario.mission.duration_s = plan.duration_s;
        EpisodeOptions options = episode_options(configuration.config);
        const bool measured = options.dynamics.sd == SimulatedDynamicsMode::measured;
        if (measured && plan.planning_budget_s > 0.0) {
          options.planning_budget_s = plan.planning_budget_s;
        }
        const EpisodeResult result =
            run_episode(scenario, options, seed, measured ? &cpu_clock : nullptr);
        std::vector<std::string> row = {std::to_string(i)};
        row.insert(row.end(), config_cells[c].begin(), config_cells[c].end());
        const std::vector<std::string> cells = result_cells(world.name, scenario, seed, result);
        row.insert(row.end(), cells.begin(), cells.end());
        table.rows[k] = std::move(row);
      } catch (const std::exception& e) {
        errors[k] = "episode " + std::to_string(i) + " (config '" + configuration.label +
                    "', world " + world.name + ", seed " + std::to_string(seed) + "): " + e.what();
        failed.store(true);
      }
      done.fetch_add(1);
      finished_cv.notify_one();
    }
    const std::lock_guard lock(mutex);
    --workers_left;
    finished_cv.notify_one();
  };

  const auto start = std::chrono::steady_clock::now();
  const int jobs = static_cast<int>(std::max<std::size_t>(
      1, std::min<std::size_t>(static_cast<std::size_t>(plan.jobs), indices.size())));
  workers_left = jobs;
  std::vector<std::thread> threads;
  threads.reserve(static_cast<std::size_t>(jobs));
  for (int t = 0; t < jobs; ++t) threads.emplace_back(work);

  const bool tty = isatty(STDERR_FILENO) != 0;
  const long long total = static_cast<long long>(indices.size());
  auto last_report = start;
  {
    std::unique_lock lock(mutex);
    while (workers_left > 0) {
      finished_cv.wait_for(lock, std::chrono::milliseconds(250));
      const auto now = std::chrono::steady_clock::now();
      const double elapsed = std::chrono::duration<double>(now - start).count();
      // A terminal gets a line redrawn 4 times a second; a log a line every 10 s.
      if (plan.progress && now - last_report >= (tty ? std::chrono::milliseconds(250)
                                                     : std::chrono::milliseconds(10000))) {
        last_report = now;
        progress << (tty ? "\r" : "") << progress_line(done.load(), total, elapsed)
                 << (tty ? "" : "\n") << std::flush;
      }
    }
  }
  for (std::thread& thread : threads) thread.join();
  if (plan.progress) {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    progress << (tty ? "\r" : "") << progress_line(done.load(), total, elapsed) << '\n'
             << std::flush;
  }

  for (const std::string& message : errors) {
    if (!message.empty()) {
      error = message;
      return std::nullopt;
    }
  }
  return table;
}

}  // namespace aloft::bench
