#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "aloft/sim/simulator.hpp"
#include "aloft/world/scenario_loader.hpp"

namespace aloft {
namespace {

constexpr double kPi = std::numbers::pi;
// A max_speed for an agent that stays where it is: zero is refused (world's validate_scenario,
// the Simulator's rule too), and 1 nm/s moves an agent by less than a micrometre in any test here.
constexpr double kStill_mps = 1e-9;

Polygon square(double x0, double y0, double x1, double y1) {
  return Polygon({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
}

// An empty 200 m world, the vehicle at (10, 10), docs/model.md's defaults otherwise.
Scenario open_world() {
  Scenario scenario;
  scenario.mission.name = "test";
  scenario.mission.vehicle.start = {10.0, 10.0};
  return scenario;
}

void add_agent(Scenario& scenario, AgentSpec spec, Vec2 position, Vec2 velocity = {0.0, 0.0}) {
  spec.id = spec.kind == AgentKind::danger ? "d" : "t";
  spec.id += std::to_string(scenario.mission.agents.size());
  scenario.mission.agents.push_back(spec);
  scenario.truth.push_back({position, velocity});
}

AgentSpec danger(double max_speed_mps, MotionKind motion = MotionKind::free) {
  AgentSpec spec;
  spec.kind = AgentKind::danger;
  spec.motion = motion;
  spec.max_speed_mps = max_speed_mps;
  return spec;
}

AgentSpec target(double max_speed_mps, MotionKind motion = MotionKind::free) {
  AgentSpec spec;
  spec.kind = AgentKind::target;
  spec.motion = motion;
  spec.max_speed_mps = max_speed_mps;
  return spec;
}

Command fly(std::uint64_t sequence, std::vector<Vec2> waypoints, double heading_rad = 0.0) {
  Command command;
  command.sequence = sequence;
  command.action = Action::fly;
  command.waypoints = std::move(waypoints);
  command.camera_heading_rad = heading_rad;
  return command;
}

Command action(std::uint64_t sequence, Action what, double heading_rad = 0.0, int target = -1) {
  Command command;
  command.sequence = sequence;
  command.action = what;
  command.camera_heading_rad = heading_rad;
  command.target = target;
  return command;
}

// A busy world: a building, a sight-only wall, roads, a road danger, a free danger, a free OT.
Scenario busy_world(std::uint64_t seed) {
  Scenario scenario = open_world();
  scenario.seed = seed;
  Mission& mission = scenario.mission;
  mission.obstacles.push_back({square(60, 60, 90, 100), true, true});
  mission.obstacles.push_back({square(120, 20, 125, 60), false, true});
  mission.finish_areas.push_back({Box{{170, 170}, {190, 190}}, 30.0});
  mission.roads = RoadNetwork({"a", "b", "c", "d"}, {{0, 120}, {100, 120}, {200, 120}, {100, 200}},
                              {{0, 1}, {1, 2}, {1, 3}});
  add_agent(scenario, danger(3.0, MotionKind::road), {95, 118}, {1, 0});
  add_agent(scenario, danger(3.0), {40, 40}, {0.5, -0.2});
  add_agent(scenario, target(2.0), {140, 40});
  return scenario;
}

// The commands of a little tour: new waypoints and headings every 100 steps, classify at times.
Command tour_command(int step) {
  const std::uint64_t sequence = static_cast<std::uint64_t>(step / 100);
  const double heading = 0.3 * static_cast<double>(sequence);
  switch (sequence % 4) {
    case 0: return fly(sequence, {{30, 30}, {140, 10}, {150, 150}}, heading);
    case 1: return action(sequence, Action::classify, heading, 2);
    case 2: return fly(sequence, {{20, 190}, {10, 10}}, heading);
    default: return action(sequence, Action::hover, heading);
  }
}

void expect_same_frames(const StepResult& a, const StepResult& b, int step) {
  ASSERT_EQ(a.frames.size(), b.frames.size()) << "step " << step;
  for (std::size_t f = 0; f < a.frames.size(); ++f) {
    EXPECT_EQ(a.frames[f].time_s, b.frames[f].time_s);
    EXPECT_TRUE(a.frames[f].camera == b.frames[f].camera);
    ASSERT_EQ(a.frames[f].detections.size(), b.frames[f].detections.size());
    for (std::size_t i = 0; i < a.frames[f].detections.size(); ++i) {
      ASSERT_EQ(a.frames[f].detections[i].has_value(), b.frames[f].detections[i].has_value());
      if (a.frames[f].detections[i]) {
        EXPECT_EQ(*a.frames[f].detections[i], *b.frames[f].detections[i]) << "step " << step;
      }
    }
  }
  ASSERT_EQ(a.classifications.size(), b.classifications.size());
  EXPECT_EQ(a.reward.time_cost, b.reward.time_cost);
  EXPECT_EQ(a.reward.danger_cost, b.reward.danger_cost);
  EXPECT_EQ(a.reward.classification_reward, b.reward.classification_reward);
  EXPECT_EQ(a.reward.finish_reward, b.reward.finish_reward);
}

TEST(Simulator, SameSeedGivesTheSameEpisodeBitForBit) {
  Simulator first(busy_world(42)), second(busy_world(42)), other(busy_world(43));
  int differing_frames = 0, frames = 0;
  for (int step = 0; step < 3000; ++step) {
    const Command command = tour_command(step);
    const StepResult a = first.step(0.05, command);
    const StepResult b = second.step(0.05, command);
    const StepResult c = other.step(0.05, command);
    expect_same_frames(a, b, step);
    if (HasFatalFailure()) return;
    for (std::size_t i = 0; i < first.agent_count(); ++i) {
      ASSERT_EQ(first.agent_position(i), second.agent_position(i)) << "step " << step;
    }
    ASSERT_EQ(a.frames.size(), c.frames.size());
    for (std::size_t f = 0; f < a.frames.size(); ++f) {
      ++frames;
      differing_frames += a.frames[f].detections != c.frames[f].detections;
    }
  }
  EXPECT_EQ(frames, 1500);  // 150 s at 10 Hz
  EXPECT_EQ(first.score().value(), second.score().value());
  EXPECT_GT(differing_frames, 100) << "another seed must give another episode";
  EXPECT_NE(first.agent_position(1), other.agent_position(1));
}

TEST(Simulator, AgentsTruthDoesNotDependOnTheVehiclesCommands) {
  Simulator touring(busy_world(42)), hovering(busy_world(42));
  for (int step = 0; step < 1000; ++step) {
    touring.step(0.05, tour_command(step));
    hovering.step(0.05, action(0, Action::hover));
  }
  for (std::size_t i = 0; i < touring.agent_count(); ++i) {
    EXPECT_EQ(touring.agent_position(i), hovering.agent_position(i)) << "agent " << i;
  }
  EXPECT_NE(touring.vehicle_position(), hovering.vehicle_position());
}

TEST(Simulator, FliesWaypointsAtConstantSpeedAndHoversAtTheLast) {
  Simulator sim(open_world());
  const Command command = fly(1, {{50, 10}, {50, 50}});
  sim.step(3.0, command);  // 24 m along the first leg
  EXPECT_NEAR((sim.vehicle_position() - Vec2(34, 10)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((sim.vehicle_velocity() - Vec2(8, 0)).norm(), 0.0, 1e-9);
  sim.step(4.0, command);  // 56 m: past the corner, 16 m up the second leg
  EXPECT_NEAR((sim.vehicle_position() - Vec2(50, 26)).norm(), 0.0, 1e-9);
  EXPECT_EQ(sim.remaining_waypoints().size(), 1u);
  for (int i = 0; i < 60; ++i) sim.step(0.05, command);  // 3 s more: arrives at 10 s exactly
  EXPECT_NEAR(sim.time_s(), 10.0, 1e-9);
  EXPECT_NEAR((sim.vehicle_position() - Vec2(50, 50)).norm(), 0.0, 1e-9);
  EXPECT_TRUE(sim.remaining_waypoints().empty());
  sim.step(5.0, command);
  EXPECT_NEAR((sim.vehicle_position() - Vec2(50, 50)).norm(), 0.0, 1e-9);
  EXPECT_EQ(sim.vehicle_velocity(), Vec2::Zero());
}

TEST(Simulator, ArrivesAtTheExpectedTimeInSmallSteps) {
  Simulator sim(open_world());
  const Command command = fly(1, {{90, 10}});  // 80 m at 8 m/s: 10 s
  double arrival_s = -1.0;
  for (int i = 0; i < 300 && arrival_s < 0.0; ++i) {
    sim.step(0.05, command);
    if ((sim.vehicle_position() - Vec2(90, 10)).norm() < 1e-9) arrival_s = sim.time_s();
  }
  EXPECT_NEAR(arrival_s, 10.0, 1e-9);
}

TEST(Simulator, RefusesCommandsIntoObstaclesOrOutOfTheWorldAndKeepsThePrevious) {
  Scenario scenario = open_world();
  const Polygon building = square(40, 0, 60, 30);
  scenario.mission.obstacles.push_back({building, true, true});
  Simulator sim(scenario);
  sim.step(0.05, fly(1, {{20, 40}}));  // accepted
  EXPECT_EQ(sim.refused_commands(), 0);
  const StepResult refused = sim.step(0.05, fly(2, {{20, 40}, {80, 10}}));  // through the building
  EXPECT_TRUE(refused.command_refused);
  EXPECT_EQ(sim.refused_commands(), 1);
  EXPECT_NE(sim.last_refusal().find("no_fly"), std::string::npos) << sim.last_refusal();
  sim.step(0.05, fly(2, {{20, 40}, {80, 10}}));  // the same id again: not counted twice
  EXPECT_EQ(sim.refused_commands(), 1);
  sim.step(0.05, fly(3, {{250, 10}}));                     // out of the world
  sim.step(0.05, fly(4, {{std::nan(""), 10}}));            // not finite
  sim.step(0.05, action(5, Action::hover, std::nan("")));  // heading not finite
  sim.step(0.05, action(6, Action::classify, 0.0, 0));     // no such target
  EXPECT_EQ(sim.refused_commands(), 5);
  // The first command goes on: the vehicle reaches (20, 40) and never enters the building.
  for (int i = 0; i < 400; ++i) {
    sim.step(0.05, fly(6, {}));
    ASSERT_FALSE(building.contains_strictly(sim.vehicle_position()));
  }
  EXPECT_NEAR((sim.vehicle_position() - Vec2(20, 40)).norm(), 0.0, 1e-9);
  // Flying along the building's top edge only grazes it: allowed.
  sim.step(0.05, fly(7, {{40, 30}, {60, 30}, {80, 30}}));
  EXPECT_EQ(sim.refused_commands(), 5);
}

TEST(Simulator, DangerCostMatchesTheFormulaForANearlyStaticDanger) {
  Scenario scenario = open_world();
  // d = 20 m, C_max 5, C_R 40: rate 5 · (1 − 20/40) = 2.5 /s; over 10 s: 25.
  add_agent(scenario, danger(1e-3), {30, 10});
  Simulator sim(scenario);
  for (int i = 0; i < 200; ++i) sim.step(0.05, action(1, Action::hover));
  // The danger moves at most 1e-3 m/s · 10 s = 0.01 m, changing the rate by at most
  // (C_max / C_R) · 0.01 = 1.25e-3 /s, so the cost by at most 0.0125.
  EXPECT_NEAR(sim.score().danger_cost, 25.0, 0.0125 + 1e-9);
  EXPECT_NEAR(sim.score().time_cost, 0.2 * 10.0, 1e-9);
}

TEST(Simulator, DangersCostNothingWithoutLineOfSightOrBeyondTheirRadius) {
  Scenario scenario = open_world();
  scenario.mission.obstacles.push_back({square(18, 0, 22, 20), false, true});  // a sight-only wall
  add_agent(scenario, danger(kStill_mps), {30, 10});  // 20 m away, behind the wall
  add_agent(scenario, danger(kStill_mps), {10, 55});  // 45 m away, beyond C_R = 40 m
  Simulator sim(scenario);
  for (int i = 0; i < 200; ++i) sim.step(0.05, action(1, Action::hover));
  EXPECT_EQ(sim.score().danger_cost, 0.0);
}

TEST(Simulator, ClassificationProbabilityIsOneMinusExpOfMinusLambdaT) {
  // d = 25 m, λ_max 0.5, Cl_R 50: λ_d = 0.25 /s; classifying for T = 2 s gives 1 − e^−0.5.
  Scenario scenario = open_world();
  add_agent(scenario, target(kStill_mps), {35, 10});
  const int episodes = 2000;
  int classified = 0;
  for (int seed = 0; seed < episodes; ++seed) {
    scenario.seed = static_cast<std::uint64_t>(seed);
    Simulator sim(scenario);
    for (int i = 0; i < 40; ++i) sim.step(0.05, action(1, Action::classify, 0.0, 0));
    classified += sim.classified(0);
    if (sim.classified(0)) {
      EXPECT_EQ(sim.score().classification_reward, 50.0);
    }
  }
  const double p = 1.0 - std::exp(-0.25 * 2.0);
  // Binomial sd sqrt(p (1 − p) / 2000) = 0.011; 5 sd.
  EXPECT_NEAR(static_cast<double>(classified) / episodes, p, 5 * std::sqrt(p * (1 - p) / episodes));
}

TEST(Simulator, ClassifiesOnlyInTheCameraViewAndRewardsOnce) {
  Scenario scenario = open_world();
  add_agent(scenario, target(kStill_mps), {35, 10});
  Simulator away(scenario);
  for (int i = 0; i < 400; ++i)
    away.step(0.05, action(1, Action::classify, kPi, 0));  // looking back
  EXPECT_FALSE(away.classified(0));
  Simulator facing(scenario);
  int events = 0;
  for (int i = 0; i < 2000; ++i)
    events += facing.step(0.05, action(1, Action::classify, 0.0, 0)).classifications.size();
  // P(not classified in 100 s) = e^−25: impossible in practice.
  EXPECT_TRUE(facing.classified(0));
  EXPECT_EQ(events, 1);
  EXPECT_EQ(facing.score().classification_reward, 50.0);
  EXPECT_EQ(facing.classified_count(), 1);
}

TEST(Simulator, FinishesOnlyInsideAFinishAreaAndOnlyOnce) {
  Scenario scenario = open_world();
  scenario.mission.finish_areas.push_back({Box{{100, 0}, {120, 20}}, 25.0});
  Simulator sim(scenario);
  for (int i = 0; i < 20; ++i) sim.step(0.05, action(1, Action::finish));  // outside: nothing
  EXPECT_FALSE(sim.ended());
  EXPECT_EQ(sim.score().finish_reward, 0.0);
  // From (10, 10) to x = 100 is 90 m: inside at 1 s + 11.25 s.
  Command go = fly(2, {{110, 10}});
  go.action = Action::finish;
  double finish_reward = 0.0;
  for (int i = 0; i < 400 && !sim.ended(); ++i)
    finish_reward += sim.step(0.05, go).reward.finish_reward;
  EXPECT_TRUE(sim.ended());
  EXPECT_EQ(sim.episode_end(), EpisodeEnd::finished);
  // Finish is tried at the end of each 0.05 s substep: at 12.25 s, or one substep later if
  // rounding leaves the vehicle a hair short of x = 100.
  const double finished_at_s = sim.time_s();
  EXPECT_GE(finished_at_s, 12.25 - 1e-9);
  EXPECT_LE(finished_at_s, 12.30 + 1e-9);
  EXPECT_EQ(finish_reward, 25.0);
  const StepResult after = sim.step(1.0, action(3, Action::finish));
  EXPECT_TRUE(after.episode_ended);
  EXPECT_EQ(after.reward.finish_reward, 0.0);
  EXPECT_EQ(sim.time_s(), finished_at_s);
  EXPECT_EQ(sim.score().finish_reward, 25.0);
  EXPECT_NEAR(sim.score().value(), 25.0 - 0.2 * finished_at_s, 1e-9);
}

TEST(Simulator, EndsAtTheDurationWithTimeCostCtTimesT) {
  Scenario scenario = open_world();
  scenario.mission.duration_s = 5.0;
  scenario.mission.finish_areas.push_back({Box{{0, 0}, {20, 20}}, 25.0});
  Simulator sim(scenario);
  int frames = 0;
  for (int i = 0; i < 27; ++i) frames += sim.step(0.13, action(1, Action::hover)).frames.size();
  EXPECT_NEAR(sim.score().time_cost, 0.2 * 27 * 0.13, 1e-9);  // 3.51 s
  EXPECT_EQ(frames, 35);                                      // ticks at 0.1 … 3.5 s
  for (int i = 0; i < 20 && !sim.ended(); ++i)
    frames += sim.step(0.13, action(1, Action::hover)).frames.size();
  EXPECT_TRUE(sim.ended());
  EXPECT_EQ(sim.episode_end(), EpisodeEnd::duration);
  EXPECT_DOUBLE_EQ(sim.time_s(), 5.0);
  EXPECT_EQ(frames, 50);
  EXPECT_NEAR(sim.score().time_cost, 0.2 * 5.0, 1e-9);
  EXPECT_EQ(sim.score().finish_reward, 0.0);  // inside an area but never asked to finish
  EXPECT_NEAR(sim.score().value(), -1.0, 1e-9);
}

TEST(Simulator, SensorTicksAtTenHertzWhateverTheStep) {
  Simulator sim(busy_world(1));
  std::vector<double> times;
  for (int i = 0; i < 27; ++i) {
    for (const SensorFrame& frame : sim.step(0.37, action(1, Action::hover)).frames) {
      times.push_back(frame.time_s);
      EXPECT_EQ(frame.detections.size(), 3u);
    }
  }
  ASSERT_EQ(times.size(), 99u);  // 9.99 s: ticks 0.1 … 9.9
  for (std::size_t k = 0; k < times.size(); ++k) EXPECT_NEAR(times[k], (k + 1) / 10.0, 1e-9);
}

TEST(Simulator, RoadAgentsStartAtTheirProjectionOntoTheRoads) {
  Simulator sim(busy_world(1));
  EXPECT_NEAR((sim.agent_position(0) - Vec2(95, 120)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((sim.agent_velocity(0) - Vec2(1, 0)).norm(), 0.0, 1e-12);
  EXPECT_EQ(sim.agent_position(1), Vec2(40, 40));
}

TEST(Simulator, RejectsScenariosItCannotSimulateWithAClearError) {
  Scenario missing_truth = busy_world(1);
  missing_truth.truth.pop_back();
  try {
    Simulator sim(missing_truth);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("agents: the truth has 2 entries for 3 agents"),
              std::string::npos)
        << error.what();
  }
  Scenario inside = busy_world(1);
  inside.truth[1].position = {70, 70};  // in the building
  try {
    Simulator sim(inside);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what())
                  .find("agents[1].truth.position: the point [70, 70] is inside the no-fly "
                        "obstacle obstacles[0]"),
              std::string::npos)
        << error.what();
  }
  Scenario no_roads = open_world();
  add_agent(no_roads, danger(3.0, MotionKind::road), {10, 10});
  EXPECT_THROW(Simulator{no_roads}, std::invalid_argument);
  Simulator sim(open_world());
  EXPECT_THROW(sim.step(-0.1, Command{}), std::invalid_argument);
  EXPECT_THROW(sim.step(std::nan(""), Command{}), std::invalid_argument);
}

// One rule set: the Simulator refuses exactly what world's validate_scenario refuses, with its
// reasons. A zero max_speed was once accepted here and refused by the validator.
TEST(Simulator, RefusesWhatTheScenarioValidatorRefusesWithTheSameReason) {
  Scenario still = open_world();
  add_agent(still, danger(0.0), {40, 40});
  const std::vector<ScenarioError> errors = validate_scenario(still);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].to_string(), "agents[0].max_speed: must be > 0, got 0");
  try {
    Simulator sim(still);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()),
              "scenario 'test': agents[0].max_speed: must be > 0, got 0");
  }

  // Every problem is in the one message, in the validator's order.
  Scenario two = still;
  two.mission.agents[0].accel_sigma = -1.0;
  const std::vector<ScenarioError> both = validate_scenario(two);
  ASSERT_EQ(both.size(), 2u);
  try {
    Simulator sim(two);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()),
              "scenario 'test': " + both[0].to_string() + "; " + both[1].to_string());
  }

  // What passes the validator is simulated.
  Scenario moving = open_world();
  add_agent(moving, danger(0.5), {40, 40});
  ASSERT_TRUE(validate_scenario(moving).empty());
  EXPECT_NO_THROW(Simulator{moving});
}

}  // namespace
}  // namespace aloft
