// The meta level's "continue without replanning": a T_r tick passes exactly when each of the last
// three replans that had the flown plan as a candidate gained less over continuing than a replan
// costs, at most max_skipped_replans in a row, and never for another reason or while no flight is
// under way; and in a lock-step episode a price that no replan can pay lets ticks pass.
#include "aloft/execution/deliberation_policy.hpp"

#include "aloft/execution/episode.hpp"
#include "aloft/world/random_world.hpp"

#include <gtest/gtest.h>

namespace aloft {
namespace {

PlannerParameters compute_aware(int max_skipped = 2) {
  PlannerParameters parameters;
  parameters.compute_aware = true;
  parameters.max_skipped_replans = max_skipped;
  return parameters;
}

ExecutorStatus flying_at_period() {
  ExecutorStatus status;
  status.mode = ExecutorMode::acting;
  status.action = PlanAction{ActionKind::fly, 0, -1};
  status.needs_replan = true;
  status.replan_reason = ReplanReason::period;
  return status;
}

// A replan that valued continuing `gain` points below its answer, at `price` a second.
PlanFigures replan_figures(double gain, double price) {
  PlanFigures figures;
  figures.has_continuation = true;
  figures.expected_value = 40.0 + gain;
  figures.continue_value = 40.0;
  figures.price_per_s = price;
  return figures;
}

TEST(DeliberationPolicy, AnswersEveryRequestBeforeAnyReplanHasBeenSeen) {
  const DeliberationPolicy policy(compute_aware());
  EXPECT_TRUE(policy.answers(flying_at_period()));
}

TEST(DeliberationPolicy, LetsTicksPassWhileReplansCostMoreThanTheyGain) {
  DeliberationPolicy policy(compute_aware(2));
  for (int k = 0; k < 2; ++k) {
    policy.planned(replan_figures(0.1, 1.0), 2.0);  // gained 0.1, cost 2 s × 1 point/s
    EXPECT_TRUE(policy.answers(flying_at_period())) << "fewer than three replans seen";
  }
  policy.planned(replan_figures(0.1, 1.0), 2.0);
  EXPECT_FALSE(policy.answers(flying_at_period()));
  policy.skipped();
  EXPECT_FALSE(policy.answers(flying_at_period()));
  policy.skipped();
  EXPECT_TRUE(policy.answers(flying_at_period()));  // two in a row is the most
  // Other reasons are always answered.
  ExecutorStatus complete = flying_at_period();
  complete.replan_reason = ReplanReason::action_complete;
  EXPECT_TRUE(DeliberationPolicy(compute_aware(2)).answers(complete));
  DeliberationPolicy fresh(compute_aware(2));
  for (int k = 0; k < 3; ++k) fresh.planned(replan_figures(0.1, 1.0), 2.0);
  EXPECT_TRUE(fresh.answers(complete));
  ExecutorStatus hovering = flying_at_period();
  hovering.mode = ExecutorMode::hovering;
  EXPECT_TRUE(fresh.answers(hovering));
  ExecutorStatus classifying = flying_at_period();
  classifying.action = PlanAction{ActionKind::classify, -1, 1};
  EXPECT_TRUE(fresh.answers(classifying));
}

TEST(DeliberationPolicy, AnswersWhileAnyRecentReplanPaid) {
  DeliberationPolicy policy(compute_aware());
  policy.planned(replan_figures(5.0, 1.0), 2.0);  // gained 5 for a cost of 2
  policy.planned(replan_figures(0.0, 1.0), 2.0);
  policy.planned(replan_figures(0.0, 1.0), 2.0);
  ASSERT_TRUE(policy.recent_gain());
  EXPECT_EQ(*policy.recent_gain(), 5.0);
  EXPECT_TRUE(policy.answers(flying_at_period()));
  // A fourth replan pushes the one that paid out of the last three.
  policy.planned(replan_figures(0.0, 1.0), 2.0);
  EXPECT_EQ(*policy.recent_gain(), 0.0);
  EXPECT_FALSE(policy.answers(flying_at_period()));
}

TEST(DeliberationPolicy, ThePapersPlannerAnswersEveryTick) {
  PlannerParameters paper;
  DeliberationPolicy policy(paper);
  policy.planned(replan_figures(0.0, 1e6), 100.0);
  EXPECT_TRUE(policy.answers(flying_at_period()));
}

TEST(DeliberationPolicy, AnEpisodeWhoseReplansCannotPayLetsTicksPass) {
  const Scenario world = make_random_world(8);
  EpisodeOptions options;
  options.parameters = compute_aware(3);
  options.parameters.n_obs = 1;
  options.parameters.n_pfs = 2;
  options.parameters.n_pps = 2;
  options.parameters.hover_price_per_s = 1e3;  // a hovered second outweighs any replan's gain
  const EpisodeResult priced = run_episode(world, options, 1);
  EXPECT_GT(priced.plans_skipped, 0);
  options.parameters.max_skipped_replans = 0;
  const EpisodeResult answering = run_episode(world, options, 1);
  EXPECT_EQ(answering.plans_skipped, 0);
  EXPECT_GT(answering.plans_made, priced.plans_made - priced.plans_skipped);
}

}  // namespace
}  // namespace aloft
