// aloft-bench --fit-costs: the counted model's unit costs measured on this machine. From episodes
// flown under sd = measured (the CSV of aloft-bench), a least-squares fit of each episode's
// planner CPU time on its counted operations. Plain functions; any thread may call them.
#pragma once

#include "csv_table.hpp"

#include <array>
#include <cstddef>
#include <optional>
#include <string>

namespace aloft::bench {

// The regressors, in this order: plans (a replan's fixed work outside the counted operations —
// path planning, problem generation; the counted model does not charge it), utility_evaluations,
// utility_particle_terms, simulation_steps, simulation_particle_steps.
inline constexpr std::size_t kCostTerms = 5;
extern const std::array<const char*, kCostTerms> kCostColumns;
// The config key each coefficient becomes (none for the per-plan term).
extern const std::array<const char*, kCostTerms> kCostKeys;

struct CostFit {
  std::array<double, kCostTerms> seconds{};         // per unit of each regressor
  std::array<double, kCostTerms> standard_error{};  // 0 for a term held at 0
  std::array<bool, kCostTerms> held_at_zero{};      // non-negativity made the fit drop it
  double r_squared = 0.0;                           // of the weighted fit
  double mean_plan_ms = 0.0;                        // measured, over all plans
  double explained_share = 0.0;  // of all measured time, the part the four counted terms give
  std::size_t episodes = 0;
  long long plans = 0;
};

// Weighted least squares, weight 1 / plans (an episode's time is a sum of its plans' times),
// with every coefficient ≥ 0: of all subsets of the terms, the feasible fit of least residual.
// Uses the rows with simulated_dynamics.sd = measured and plans > 0; nothing, with `error`, when
// a column is missing, a cell does not parse, or fewer than 2 × kCostTerms rows remain.
std::optional<CostFit> fit_costs(const CsvTable& table, std::string& error);

// A Markdown table of the fit, then the config lines (the four unit costs × slowdown).
std::string cost_fit_report(const CostFit& fit, double slowdown);

}  // namespace aloft::bench
