// read_once (mavlink/link_reading.hpp) over a real udp: link on loopback: a datagram's frames go
// to the caller, its unfinished frame is dropped and counted, and its sender becomes the peer only
// when a frame of it was taken and the caller takes it as the peer's. Fixed ports 17071-17072,
// beside mavlink_link_test's 17041-17061 and clear of the ephemeral range and MAVLink's own ports.
#include "link_reading.hpp"

#include <gtest/gtest.h>

#include <poll.h>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace aloft::mavlink {
namespace {

std::unique_ptr<Link> opened(const std::string& spec) {
  LinkOpening opening = open_link(spec);
  EXPECT_TRUE(opening.link) << spec << ": " << opening.error;
  return std::move(opening.link);
}

// Waits (2 s at most: loopback delivers at once, a loaded machine may not) for bytes on `link`.
bool readable(const Link& link) {
  pollfd descriptor{link.poll_fd(), POLLIN, 0};
  return poll(&descriptor, 1, 2000) == 1;
}

TEST(MavlinkLinkReading, OnlyATakenFrameTheCallerAcceptsMakesItsSenderThePeer) {
  std::unique_ptr<Link> listener = opened("udp:127.0.0.1:17071");
  std::unique_ptr<Link> vehicle = opened("udpout:127.0.0.1:17071");
  std::unique_ptr<Link> stranger = opened("udpout:127.0.0.1:17071");
  ASSERT_TRUE(listener && vehicle && stranger);
  FrameParser parser;
  std::array<std::uint8_t, 2048> buffer{};
  std::vector<std::uint8_t> systems;
  const auto from_system_one = [&](const ReceivedFrame& frame) {
    systems.push_back(frame.header.system_id);
    return frame.header.system_id == 1;
  };
  EXPECT_EQ(read_once(*listener, parser, buffer, 0, from_system_one), ReadOutcome::nothing);

  // A valid frame from another system: handed on, but the link keeps no peer.
  FrameWriter other(7, 1);
  ASSERT_TRUE(stranger->send(other.write(Heartbeat{})));
  ASSERT_TRUE(readable(*listener));
  EXPECT_EQ(read_once(*listener, parser, buffer, 0, from_system_one), ReadOutcome::read);
  EXPECT_EQ(systems, std::vector<std::uint8_t>{7});
  EXPECT_NE(listener->describe().find("no peer yet"), std::string::npos) << listener->describe();

  // The vehicle's frame cut short: dropped at the datagram's end, counted, no peer either.
  FrameWriter autopilot(1, 1);
  std::vector<std::uint8_t> cut = autopilot.write(Attitude{});
  cut.pop_back();
  ASSERT_TRUE(vehicle->send(cut));
  ASSERT_TRUE(readable(*listener));
  EXPECT_EQ(read_once(*listener, parser, buffer, 0, from_system_one), ReadOutcome::read);
  EXPECT_EQ(parser.counts().truncated_bytes, static_cast<long>(cut.size()));
  EXPECT_EQ(parser.buffered_bytes(), 0u);
  EXPECT_NE(listener->describe().find("no peer yet"), std::string::npos) << listener->describe();

  // A whole frame of the vehicle's: taken, and its sender is the peer.
  ASSERT_TRUE(vehicle->send(autopilot.write(Heartbeat{})));
  ASSERT_TRUE(readable(*listener));
  EXPECT_EQ(read_once(*listener, parser, buffer, 0, from_system_one), ReadOutcome::read);
  EXPECT_EQ(systems, (std::vector<std::uint8_t>{7, 1}));
  EXPECT_NE(listener->describe().find("peer 127.0.0.1:"), std::string::npos)
      << listener->describe();
  EXPECT_EQ(read_once(*listener, parser, buffer, 0, from_system_one), ReadOutcome::nothing);
}

}  // namespace
}  // namespace aloft::mavlink
