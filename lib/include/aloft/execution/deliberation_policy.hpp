// DeliberationPolicy: the compute-aware planner's memory across the replans of one mission
// (planning/compute_aware.hpp) — whether a T_r tick is worth a replan at all, and what the replans
// so far have cost and gained. "Continue without replanning" is the meta level's cheapest action:
// a period tick while the executor flies an action is let pass when each of the last
// kRecentReplans replans that had the flown plan as a candidate gained less over continuing it
// (their own estimate: the best root value less the continuation's) than a replan costs (the
// running mean of the charged seconds × the last price per second), at most max_skipped_replans
// ticks in a row. The largest of the recent gains, not their mean: one replan that switched says
// the next may switch too (the mean let ticks pass that cost 1.6 points, se 0.9, at 0.01 x the
// calibrated costs; docs/results.md). A plain value owned by one driver's planning loop (the
// bench's lock-step loop, aloftd's planner thread); single-threaded, no clock.
#pragma once

#include "aloft/execution/executor.hpp"
#include "aloft/planning/compute_aware.hpp"
#include "aloft/planning/parameters.hpp"
#include "aloft/planning/plan.hpp"

#include <array>
#include <cstddef>
#include <optional>

namespace aloft {

class DeliberationPolicy {
 public:
  explicit DeliberationPolicy(const PlannerParameters& parameters);

  // Whether to answer the executor's replan request now. Always true for the paper's planner,
  // for a request that is not a period tick, or while the executor is not flying an action.
  bool answers(const ExecutorStatus& status) const;

  // Records a replan's figures and what it was charged (s, as the driver charged it).
  void planned(const PlanFigures& figures, double charged_s);
  // Records that a request was let pass.
  void skipped() { ++skipped_in_a_row_; }

  // What the next replan's terms learn from the last ones: seconds per selected point measured
  // under a clock (nothing before a replan that selected a point under one).
  std::optional<double> selection_s_per_point() const { return selection_s_per_point_; }

  static constexpr std::size_t kRecentReplans = 3;

  // The running estimates (for logs and tests): the largest gain over continuing of the last
  // kRecentReplans replans that had a continuation (nothing before that many), points; the mean
  // charged deliberation, s; the last price, points per second.
  std::optional<double> recent_gain() const;
  std::optional<double> charged_s() const { return charged_s_; }
  double price_per_s() const { return price_per_s_; }

 private:
  bool compute_aware_;
  int max_skipped_;
  int skipped_in_a_row_ = 0;
  std::array<double, kRecentReplans> recent_gains_{};  // a ring of gains over continuing
  std::size_t gains_seen_ = 0;
  std::optional<double> charged_s_;
  double price_per_s_ = 0.0;
  std::optional<double> selection_s_per_point_;
};

// The continuation the executor offers a replan: the end of the fly action it is following.
std::optional<Vec2> continuation_of(const Executor& executor, const ExecutorStatus& status);

}  // namespace aloft
