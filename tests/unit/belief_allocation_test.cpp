// An estimator tick allocates nothing (the filters' arrays and resampling buffers are sized once):
// checked by counting every global operator new in this test binary.
#include "aloft/belief/estimator.hpp"
#include "aloft/core/random.hpp"
#include "aloft/world/random_world.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <optional>
#include <vector>

namespace {
std::atomic<long> allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace aloft {
namespace {

TEST(BeliefEstimatorAllocation, TicksAllocateNothingEvenWhenResampling) {
  const Scenario world = make_random_world(5);
  Rng rng(1), sensor(2);
  Estimator estimator(world.mission, rng);
  const ObservationModel& model = estimator.observation_model();
  // Frames prepared up front: only the ticks are counted. An omnidirectional camera on each
  // agent's truth in turn gives detections, hence sharp updates and resampling.
  std::vector<Camera> cameras;
  std::vector<std::vector<std::optional<Vec2>>> frames;
  for (int k = 0; k < 100; ++k) {
    const Vec2 centre = world.truth[k % world.truth.size()].position;
    cameras.push_back(Camera::omnidirectional(centre, 60.0));
    std::vector<std::optional<Vec2>> detections;
    for (const AgentTruth& truth : world.truth) {
      detections.push_back(
          model.draw(cameras.back(), estimator.sight_blockers(), truth.position, sensor));
    }
    frames.push_back(std::move(detections));
  }
  const long before = allocations.load();
  for (int k = 0; k < 100; ++k) estimator.tick(0.1, cameras[k], frames[k], rng);
  const long during = allocations.load() - before;
  EXPECT_GT(estimator.counters().resamples, 0u) << "the test must exercise resampling";
  EXPECT_EQ(during, 0) << "allocations in 100 ticks";
  // The counter does see allocations: a snapshot makes copies.
  const long before_snapshot = allocations.load();
  const auto snapshot = estimator.snapshot();
  EXPECT_GT(allocations.load() - before_snapshot, 0);
}

}  // namespace
}  // namespace aloft
