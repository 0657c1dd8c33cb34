#include "loops/estimator_loop.hpp"

#include "bridge/monitor_messages.hpp"

#include <memory>
#include <vector>

namespace aloft::daemon {

EstimatorLoop::EstimatorLoop(LoopWiring wiring)
    : wiring_(std::move(wiring)), rng_(Rng(wiring_.seed).split(1)) {}

void EstimatorLoop::cycle(double now_s) {
  const std::shared_ptr<const LoadedMission> mission = wiring_.inputs.mission();
  if (!mission) return;
  Latest<BeliefHandoff>& belief = wiring_.handoffs.belief;
  if (!estimator_ || generation_ != mission->generation) {
    estimator_.emplace(mission->mission, rng_, wiring_.config.filter);
    generation_ = mission->generation;
    last_frame_s_ = 0.0;
    belief.publish(
        std::make_shared<const BeliefHandoff>(BeliefHandoff{estimator_->snapshot(), generation_}));
    wiring_.log->info("estimator: {} filters for mission '{}'", mission->mission.agents.size(),
                      mission->mission.name);
  }
  bool ticked = false;
  for (const SensorFrame& frame : wiring_.inputs.take_frames()) {
    double dt = frame.time_s - last_frame_s_;
    if (dt < -kVehicleRestart_s) {
      // The vehicle's clock went back: a restarted sim or vehicle. Carry on from its time.
      wiring_.log->warn("estimator: sensor time went back from {:.2f} s to {:.2f} s; resyncing",
                        last_frame_s_, frame.time_s);
      dt = 0.0;
    } else if (!(dt >= 0.0)) {
      continue;  // a frame out of order: the belief has moved past it
    }
    estimator_->tick(dt, frame.camera, frame.detections, rng_);
    last_frame_s_ = frame.time_s;
    ticked = true;
  }
  if (ticked) {
    belief.publish(
        std::make_shared<const BeliefHandoff>(BeliefHandoff{estimator_->snapshot(), generation_}));
  }
  if (now_s >= next_belief_s_) {
    next_belief_s_ = now_s + kBeliefPeriod_s;
    const belief_t message =
        bridge::to_message(*belief.get()->snapshot, wiring_.inputs.progress(), wiring_.unix_us());
    bus::publish(wiring_.bus, wiring_.config.daemon.channels.belief, message);
  }
}

}  // namespace aloft::daemon
