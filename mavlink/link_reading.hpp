// One read from a Link into a FrameParser, with the link's rules applied in one place: a
// datagram's unfinished frame is dropped (end_datagram), and the datagram's sender becomes the
// udp: peer only when one of its frames was taken and the caller says it came from the peer it
// wants. aloft-sim's MAVLink face and aloft-mavlink both read through it. Called by the thread
// that owns the link and the parser.
#pragma once

#include "frame.hpp"
#include "link.hpp"

#include <cstdint>
#include <functional>
#include <span>

namespace aloft::mavlink {

enum class ReadOutcome {
  nothing,      // no bytes were waiting
  read,         // one datagram (or what a tty held) was fed to the parser
  link_failed,  // the link ended (Link::error says why)
};

// Reads what `link` has now (without waiting) into `buffer`, feeds it to `parser` stamped
// now_timestamp, and calls `on_frame` for each frame taken; on_frame returns whether the frame
// may make its sender the peer.
ReadOutcome read_once(Link& link, FrameParser& parser, std::span<std::uint8_t> buffer,
                      std::uint64_t now_timestamp,
                      const std::function<bool(const ReceivedFrame&)>& on_frame);

}  // namespace aloft::mavlink
