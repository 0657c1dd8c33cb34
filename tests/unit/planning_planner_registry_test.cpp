// The planner registry: it knows exactly aloft, greedy and oracle, makes each under its own name
// with the traits its drivers honour, and refuses an unknown name listing the known ones.
#include "aloft/planning/planner_registry.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace aloft {
namespace {

TEST(PlannerRegistry, KnowsExactlyAloftGreedyAndOracle) {
  EXPECT_EQ(planner_names(), (std::vector<std::string>{"aloft", "greedy", "oracle"}));
  ASSERT_EQ(planner_registry().size(), 3u);
  for (const PlannerEntry& entry : planner_registry()) {
    EXPECT_TRUE(is_planner_name(entry.name));
    EXPECT_FALSE(entry.summary.empty()) << entry.name;
  }
  EXPECT_FALSE(is_planner_name(""));
  EXPECT_FALSE(is_planner_name("Aloft"));
  EXPECT_FALSE(is_planner_name("paper"));
}

TEST(PlannerRegistry, MakesEachUnderItsOwnName) {
  for (const std::string& name : planner_names()) {
    const auto planner = make_planner(name, PlannerOptions{});
    ASSERT_NE(planner, nullptr) << name;
    EXPECT_EQ(planner->name(), name);
  }
}

TEST(PlannerRegistry, TraitsAreWhatTheDriversHonour) {
  PlannerOptions fixed;  // PlannerParameters{}: the paper's fixed planner
  PlannerOptions aware;
  aware.parameters.compute_aware = true;

  const PlannerTraits aloft = make_planner("aloft", fixed)->traits();
  EXPECT_FALSE(aloft.wants_truth);
  EXPECT_FALSE(aloft.compute_aware);
  EXPECT_TRUE(aloft.anticipates_deliberation);
  EXPECT_TRUE(make_planner("aloft", aware)->traits().compute_aware);

  // The oracle is the aloft planner on the truth, planning for the moment it began.
  const PlannerTraits oracle = make_planner("oracle", aware)->traits();
  EXPECT_TRUE(oracle.wants_truth);
  EXPECT_TRUE(oracle.compute_aware);
  EXPECT_FALSE(oracle.anticipates_deliberation);
  EXPECT_FALSE(make_planner("oracle", fixed)->traits().compute_aware);

  // Greedy has no deliberation to price, whatever the parameters say.
  const PlannerTraits greedy = make_planner("greedy", aware)->traits();
  EXPECT_FALSE(greedy.wants_truth);
  EXPECT_FALSE(greedy.compute_aware);
  EXPECT_FALSE(greedy.anticipates_deliberation);
}

TEST(PlannerRegistry, AnUnknownNameIsRefusedListingTheKnownOnes) {
  EXPECT_EQ(unknown_planner_reason("bogus"),
            "unknown planner 'bogus'; known: aloft, greedy, oracle");
  try {
    make_planner("bogus", PlannerOptions{});
    FAIL() << "make_planner accepted 'bogus'";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(), "unknown planner 'bogus'; known: aloft, greedy, oracle");
  }
}

}  // namespace
}  // namespace aloft
