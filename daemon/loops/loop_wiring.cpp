#include "loops/loop_wiring.hpp"

#include <string>

namespace aloft::daemon {

void subscribe_inputs(bus::MessageBus& bus, const ChannelNames& channels, DaemonInputs& inputs,
                      const Clock& clock, LoopHandoffs& handoffs) {
  for (const std::string& channel :
       {channels.mission, channels.vehicle_state, channels.detections, channels.classification}) {
    // What the bus let through: the payload, a signature trailer cut off.
    bus.subscribe(channel,
                  [&inputs, &clock, &handoffs](const std::string& name, const std::uint8_t* data,
                                               std::size_t size) {
                    inputs.file(name, data, static_cast<int>(size), clock.now_s());
                    handoffs.messages.fetch_add(1);
                  });
  }
}

}  // namespace aloft::daemon
