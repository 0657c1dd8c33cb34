// aloft-view's decoding of the bus (tools/view/view_state: ALOFT_MISSION, _VEHICLE_STATE,
// _DETECTIONS, _CLASSIFICATION, _COMMAND, _BELIEF, _PLAN, _STATUS, _SCORE) over a sequence of
// messages (framing: fuzz_support.hpp, split_frames): whatever arrives, nothing crashes or
// throws, and what the page reads serialises as the Hub serves it (view::serialised) — /events
// after each message, /state at the end (once: building it is most of a run's time).
#include "fuzz_support.hpp"

#include "view_state.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace aloft;
  view::ViewState state{ChannelNames{}};
  const std::vector<std::string> channels = state.channel_names();
  std::int64_t utime = 0;
  for (const fuzz::Framed& frame : fuzz::split_frames(data, size, channels.size())) {
    utime += 100000;
    const std::uint64_t before = state.sequence();
    const bool accepted = state.apply(channels[frame.channel], frame.data, frame.size, utime);
    fuzz::require(state.sequence() == before + (accepted ? 1 : 0), "each accepted message counts");
    (void)view::serialised(state.update(utime));
  }
  (void)view::serialised(state.state(utime));
  return 0;
}
