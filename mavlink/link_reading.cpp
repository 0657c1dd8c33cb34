#include "link_reading.hpp"

namespace aloft::mavlink {

ReadOutcome read_once(Link& link, FrameParser& parser, std::span<std::uint8_t> buffer,
                      std::uint64_t now_timestamp,
                      const std::function<bool(const ReceivedFrame&)>& on_frame) {
  const long size = link.receive(buffer, 0);
  if (size < 0) return ReadOutcome::link_failed;
  if (size == 0) return ReadOutcome::nothing;
  bool confirms_peer = false;
  parser.feed(
      buffer.first(static_cast<std::size_t>(size)), now_timestamp,
      [&](const ReceivedFrame& frame) { confirms_peer = on_frame(frame) || confirms_peer; });
  // A datagram holds whole frames: what is left of one cannot be completed by the next (a
  // stranger's few bytes would otherwise swallow the sender's next frames).
  if (link.datagrams()) parser.end_datagram();
  // Garbage, or frames the caller does not take as its peer's, from elsewhere cannot turn a udp:
  // link.
  if (confirms_peer) link.confirm_last_sender();
  return ReadOutcome::read;
}

}  // namespace aloft::mavlink
