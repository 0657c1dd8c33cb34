// The package tests' consumer: loads a scenario with libaloft, asks its collision world (fcl) a
// question and sends the mission's name through the generated LCM type, printing one line the
// test checks. Usage: aloft-consumer SCENARIO.yaml
#include <aloft/geometry/collision_world.hpp>
#include <aloft/mission_t.hpp>
#include <aloft/world/scenario.hpp>
#include <aloft/world/scenario_loader.hpp>

#include <cstdio>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: aloft-consumer SCENARIO.yaml\n");
    return 2;
  }
  const aloft::ScenarioLoadResult loaded = aloft::load_scenario_file(argv[1]);
  if (!loaded.scenario) {
    for (const aloft::ScenarioError& error : loaded.errors) {
      std::fprintf(stderr, "%s\n", error.to_string().c_str());
    }
    return 1;
  }
  const aloft::Mission& mission = loaded.scenario->mission;
  const aloft::CollisionWorld world(aloft::no_fly_polygons(mission));

  aloft::mission_t message{};
  message.name = mission.name;
  std::vector<char> buffer(static_cast<std::size_t>(message.getEncodedSize()));
  message.encode(buffer.data(), 0, static_cast<int>(buffer.size()));
  aloft::mission_t decoded{};
  decoded.decode(buffer.data(), 0, static_cast<int>(buffer.size()));

  std::printf(
      "mission %s: %zu agents, obstacle 0 area %.1f m^2, (55, 50) free: %s, (10, 10) free: %s\n",
      decoded.name.c_str(), mission.agents.size(), mission.obstacles.at(0).polygon.area(),
      world.is_free({55.0, 50.0}) ? "yes" : "no", world.is_free({10.0, 10.0}) ? "yes" : "no");
  return 0;
}
