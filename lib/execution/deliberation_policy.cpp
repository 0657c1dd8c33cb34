#include "aloft/execution/deliberation_policy.hpp"

#include <algorithm>

namespace aloft {
namespace {

// Weight of the newest replan in the running means: recent replans say more about the part of
// the mission the agent is in, and three or four of them make an estimate.
constexpr double kNewest = 0.3;

void blend(std::optional<double>& mean, double sample) {
  mean = mean ? (1.0 - kNewest) * *mean + kNewest * sample : sample;
}

}  // namespace

DeliberationPolicy::DeliberationPolicy(const PlannerParameters& parameters)
    : compute_aware_(parameters.compute_aware),
      max_skipped_(std::max(0, parameters.max_skipped_replans)) {}

bool DeliberationPolicy::answers(const ExecutorStatus& status) const {
  if (!compute_aware_ || status.replan_reason != ReplanReason::period) return true;
  if (status.mode != ExecutorMode::acting || !status.action ||
      status.action->kind != ActionKind::fly) {
    return true;
  }
  const std::optional<double> recent = recent_gain();
  if (skipped_in_a_row_ >= max_skipped_ || !recent || !charged_s_) return true;
  return *recent >= price_per_s_ * *charged_s_;
}

void DeliberationPolicy::planned(const PlanFigures& figures, double charged_s) {
  skipped_in_a_row_ = 0;
  price_per_s_ = figures.price_per_s;
  blend(charged_s_, charged_s);
  if (figures.has_continuation) {
    const double gain = std::max(0.0, figures.expected_value - figures.continue_value);
    recent_gains_[gains_seen_ % kRecentReplans] = gain;
    ++gains_seen_;
  }
  if (figures.selection_s > 0.0 && figures.n_pg_used > 0) {
    selection_s_per_point_ = figures.selection_s / figures.n_pg_used;
  }
}

std::optional<double> DeliberationPolicy::recent_gain() const {
  if (gains_seen_ < kRecentReplans) return std::nullopt;
  return *std::max_element(recent_gains_.begin(), recent_gains_.end());
}

std::optional<Vec2> continuation_of(const Executor& executor, const ExecutorStatus& status) {
  if (status.mode != ExecutorMode::acting || !status.action ||
      status.action->kind != ActionKind::fly || !executor.plan()) {
    return std::nullopt;
  }
  const auto& edges = executor.plan()->problem.edges;
  const int edge = status.action->edge;
  if (edge < 0 || edge >= static_cast<int>(edges.size()) || edges[edge].path.waypoints.empty()) {
    return std::nullopt;
  }
  return edges[edge].path.waypoints.back();
}

}  // namespace aloft
