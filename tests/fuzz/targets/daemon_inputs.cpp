// aloftd's whole input path (daemon/core/inputs: DaemonInputs::file) over a sequence of messages
// on its four channels and one that is not its own (framing: fuzz_support.hpp, split_frames), a
// tenth of a second apart: nothing it files may crash it, and what it keeps stays consistent
// (progress and every frame parallel to the installed mission's agents).
#include "fuzz_support.hpp"

#include "core/inputs.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace aloft;
  const ChannelNames names;
  const std::vector<std::string> channels = {names.mission, names.vehicle_state, names.detections,
                                             names.classification, names.command};
  daemon::DaemonInputs inputs(names, 8);
  double now_s = 0.0;
  for (const fuzz::Framed& frame : fuzz::split_frames(data, size, channels.size())) {
    now_s += 0.1;
    inputs.file(channels[frame.channel], frame.data, static_cast<int>(frame.size), now_s);
    // file() swallows what it throws (a counted input failure): here that is a defect to see.
    fuzz::require(inputs.counters().input_failures == 0, "filing threw");
    const auto mission = inputs.mission();
    if (!mission) continue;
    const std::size_t agents = mission->mission.agents.size();
    fuzz::require(validate_mission(mission->mission).empty(), "an installed mission validates");
    fuzz::require(inputs.progress().classified.size() == agents, "progress parallel to agents");
    for (const SensorFrame& f : inputs.take_frames())
      fuzz::require(f.detections.size() == agents, "a filed frame parallel to agents");
  }
  return 0;
}
