// mavlink/link: real sockets and a real pseudo-terminal. Two UDP links on loopback trade frames
// both ways, a datagram per receive; a udp: link answers only a peer whose datagram held a frame;
// a datagram cut to the buffer is a transient error; a serial link moves bytes through a pty
// pair, takes device names with ':', finishes a frame it could write only part of before the
// next, rides out signals, and reports the other end hanging up; bad specs are refused with a
// message naming them. Fixed ports 17041-17061: below Linux's ephemeral range (32768-60999), so
// no socket the kernel binds for another program (udpout:'s own, a test's) can hold one, and
// clear of MAVLink's usual ports (14540-14580 PX4 SITL and offboard, 14550 ground stations), so a
// simulator or ground station running on the machine does not answer; odd numbers, one per test.
#include "link.hpp"

#include "frame.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <sys/time.h>
#include <termios.h>
#include <unistd.h>

#include <array>
#include <csignal>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace aloft::mavlink {
namespace {

using Bytes = std::vector<std::uint8_t>;

constexpr int kWait_ms = 2000;  // generous: loopback delivers at once, a loaded machine may not

std::unique_ptr<Link> opened(const std::string& spec) {
  LinkOpening opening = open_link(spec);
  EXPECT_TRUE(opening.link) << spec << ": " << opening.error;
  EXPECT_TRUE(opening.error.empty()) << opening.error;
  return std::move(opening.link);
}

std::string refusal(const std::string& spec) {
  LinkOpening opening = open_link(spec);
  EXPECT_FALSE(opening.link) << spec << " should be refused";
  return opening.error;
}

// Receives one datagram (or what the tty has) and parses it: the frames it held.
std::vector<ReceivedFrame> receive_frames(Link& link, FrameParser& parser) {
  std::array<std::uint8_t, 2048> buffer{};
  std::vector<ReceivedFrame> frames;
  const long got = link.receive(buffer, kWait_ms);
  EXPECT_GE(got, 0) << link.error();
  if (got <= 0) return frames;
  parser.feed(std::span(buffer).first(static_cast<std::size_t>(got)), 0,
              [&](const ReceivedFrame& frame) { frames.push_back(frame); });
  if (link.datagrams()) parser.end_datagram();
  return frames;
}

void append(Bytes& to, const Bytes& bytes) { to.insert(to.end(), bytes.begin(), bytes.end()); }

Heartbeat heartbeat_of(std::uint8_t type) {
  Heartbeat heartbeat;
  heartbeat.type = type;
  heartbeat.custom_mode = 0x01020304;
  return heartbeat;
}

TEST(MavlinkLink, TwoUdpLinksTradeFramesBothWays) {
  std::unique_ptr<Link> listener = opened("udp:127.0.0.1:17041");
  std::unique_ptr<Link> sender = opened("udpout:127.0.0.1:17041");
  ASSERT_TRUE(listener && sender);
  EXPECT_EQ(listener->describe(), "udp:127.0.0.1:17041, no peer yet");
  EXPECT_EQ(sender->describe().rfind("udpout:127.0.0.1:17041, from 0.0.0.0:", 0), 0u)
      << sender->describe();

  FrameWriter vehicle(1, 1);
  FrameWriter companion(1, 191);
  FrameParser at_listener;
  FrameParser at_sender;

  ASSERT_TRUE(sender->send(vehicle.write(heartbeat_of(kTypeQuadrotor)))) << sender->error();
  std::vector<ReceivedFrame> frames = receive_frames(*listener, at_listener);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(std::get<Heartbeat>(frames[0].message).type, kTypeQuadrotor);
  listener->confirm_last_sender();
  EXPECT_EQ(listener->describe().rfind("udp:127.0.0.1:17041, peer 127.0.0.1:", 0), 0u)
      << listener->describe();

  for (int round = 0; round < 3; ++round) {
    ASSERT_TRUE(listener->send(companion.write(heartbeat_of(kTypeOnboardController))))
        << listener->error();
    frames = receive_frames(*sender, at_sender);
    ASSERT_EQ(frames.size(), 1u) << round;
    EXPECT_EQ(frames[0].header.component_id, 191);
    EXPECT_EQ(frames[0].header.sequence, round);

    ASSERT_TRUE(sender->send(vehicle.write(heartbeat_of(kTypeQuadrotor))));
    frames = receive_frames(*listener, at_listener);
    ASSERT_EQ(frames.size(), 1u) << round;
    EXPECT_EQ(frames[0].header.component_id, 1);
  }
}

TEST(MavlinkLink, AUdpListenerCannotSendBeforeItHasAPeer) {
  std::unique_ptr<Link> listener = opened("udp:127.0.0.1:17043");
  ASSERT_TRUE(listener);
  EXPECT_FALSE(listener->send(Bytes{1, 2, 3}));
  EXPECT_NE(listener->error().find("'udp:127.0.0.1:17043': no peer yet"), std::string::npos)
      << listener->error();
  // Hearing a datagram is not enough: only a confirmed sender becomes the peer.
  std::unique_ptr<Link> stranger = opened("udpout:127.0.0.1:17043");
  ASSERT_TRUE(stranger->send(Bytes{0x55, 0x66}));
  std::array<std::uint8_t, 64> buffer{};
  EXPECT_EQ(listener->receive(buffer, kWait_ms), 2);
  EXPECT_FALSE(listener->send(Bytes{1}));
}

TEST(MavlinkLink, GarbageFromAnotherSenderDoesNotHijackThePeer) {
  std::unique_ptr<Link> listener = opened("udp:127.0.0.1:17045");
  std::unique_ptr<Link> vehicle_end = opened("udpout:127.0.0.1:17045");
  std::unique_ptr<Link> intruder = opened("udpout:127.0.0.1:17045");
  ASSERT_TRUE(listener && vehicle_end && intruder);
  FrameWriter vehicle(1, 1);
  FrameWriter companion(1, 191);
  FrameParser parser;

  ASSERT_TRUE(vehicle_end->send(vehicle.write(heartbeat_of(kTypeQuadrotor))));
  ASSERT_EQ(receive_frames(*listener, parser).size(), 1u);
  listener->confirm_last_sender();
  const std::string peer = listener->describe();

  // The intruder's datagram holds no valid frame (a corrupted one): the bridge's rule is to
  // confirm only after a frame was taken, so it does not, and the peer stays.
  Bytes corrupted = vehicle.write(heartbeat_of(kTypeGcs));
  corrupted[11] ^= 0xFF;
  ASSERT_TRUE(intruder->send(corrupted));
  EXPECT_TRUE(receive_frames(*listener, parser).empty());
  EXPECT_EQ(parser.counts().bad_checksum, 1);
  EXPECT_EQ(listener->describe(), peer);

  ASSERT_TRUE(listener->send(companion.write(heartbeat_of(kTypeOnboardController))));
  FrameParser at_vehicle;
  EXPECT_EQ(receive_frames(*vehicle_end, at_vehicle).size(), 1u);
  std::array<std::uint8_t, 64> buffer{};
  EXPECT_EQ(intruder->receive(buffer, 200), 0);
}

TEST(MavlinkLink, AUdpReceiveReturnsOneDatagramAtATime) {
  std::unique_ptr<Link> listener = opened("udp:127.0.0.1:17055");
  std::unique_ptr<Link> sender = opened("udpout:127.0.0.1:17055");
  ASSERT_TRUE(listener && sender);
  EXPECT_TRUE(listener->datagrams());
  EXPECT_TRUE(sender->datagrams());
  const std::vector<Bytes> datagrams = {Bytes(5, 0x11), Bytes(7, 0x22), Bytes(9, 0x33)};
  for (const Bytes& datagram : datagrams) ASSERT_TRUE(sender->send(datagram));
  std::array<std::uint8_t, 2048> buffer{};
  for (const Bytes& datagram : datagrams) {
    const long got = listener->receive(buffer, kWait_ms);
    ASSERT_EQ(got, static_cast<long>(datagram.size()));
    EXPECT_EQ(Bytes(buffer.begin(), buffer.begin() + got), datagram);
  }
  EXPECT_EQ(listener->transient_errors(), 0);
}

TEST(MavlinkLink, ADatagramLargerThanTheBufferIsCutCountedAndItsFrameDropped) {
  std::unique_ptr<Link> listener = opened("udp:127.0.0.1:17053");
  std::unique_ptr<Link> sender = opened("udpout:127.0.0.1:17053");
  ASSERT_TRUE(listener && sender);
  FrameWriter vehicle(1, 1);
  const Bytes frame = vehicle.write(LocalPositionNed{7, 1, 2, 3, 4, 5, 6});
  ASSERT_TRUE(sender->send(frame));
  std::array<std::uint8_t, 10> small{};
  EXPECT_EQ(listener->receive(small, kWait_ms), 10);
  EXPECT_NE(listener->error().find("a datagram of " + std::to_string(frame.size()) +
                                   " bytes from 127.0.0.1:"),
            std::string::npos)
      << listener->error();
  EXPECT_NE(listener->error().find("was cut to the buffer's 10"), std::string::npos);
  EXPECT_EQ(listener->transient_errors(), 1);
  // Its owner drops the cut frame at the datagram's end...
  FrameParser parser;
  parser.feed(small, 0, [](const ReceivedFrame&) { ADD_FAILURE() << "a cut frame was taken"; });
  parser.end_datagram();
  EXPECT_EQ(parser.counts().truncated_bytes, 10);
  // ... and the link goes on: the next datagram comes whole.
  ASSERT_TRUE(sender->send(frame));
  EXPECT_EQ(receive_frames(*listener, parser).size(), 1u);
  EXPECT_EQ(listener->transient_errors(), 1);
}

struct PseudoTerminal {
  int master = -1;
  std::string slave_path;
  PseudoTerminal() {
    master = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (master < 0 || ::grantpt(master) != 0 || ::unlockpt(master) != 0) return;
    const char* name = ::ptsname(master);
    if (name != nullptr) slave_path = name;
  }
  ~PseudoTerminal() { close_master(); }
  void close_master() {
    if (master >= 0) ::close(master);
    master = -1;
  }
  Bytes read_master(std::size_t wanted) const {
    Bytes got;
    std::array<std::uint8_t, 512> buffer{};
    while (got.size() < wanted) {
      pollfd entry{master, POLLIN, 0};
      if (::poll(&entry, 1, kWait_ms) <= 0) break;
      const ssize_t read_bytes = ::read(master, buffer.data(), buffer.size());
      if (read_bytes <= 0) break;
      got.insert(got.end(), buffer.begin(), buffer.begin() + read_bytes);
    }
    return got;
  }
};

TEST(MavlinkLink, ASerialLinkMovesFramesThroughAPseudoTerminal) {
  PseudoTerminal pty;
  ASSERT_FALSE(pty.slave_path.empty()) << "no pseudo-terminal";
  const std::string spec = "serial:" + pty.slave_path + ":115200";
  std::unique_ptr<Link> link = opened(spec);
  ASSERT_TRUE(link);
  EXPECT_EQ(link->describe(), spec);
  EXPECT_GE(link->poll_fd(), 0);

  // Towards aloft: bytes written at the master arrive at the link untouched (raw mode: no
  // newline translation, no echo, no control characters eaten; 0x0D, 0x11, 0x13 included).
  FrameWriter vehicle(1, 1);
  Heartbeat heartbeat = heartbeat_of(kTypeQuadrotor);
  heartbeat.custom_mode = 0x13110D0A;  // CR, LF, XON, XOFF in the payload
  const Bytes frame = vehicle.write(heartbeat);
  ASSERT_EQ(::write(pty.master, frame.data(), frame.size()), static_cast<ssize_t>(frame.size()));
  FrameParser parser;
  std::vector<ReceivedFrame> frames = receive_frames(*link, parser);
  ASSERT_EQ(frames.size(), 1u) << "garbage " << parser.counts().garbage_bytes;
  EXPECT_EQ(std::get<Heartbeat>(frames[0].message).custom_mode, 0x13110D0Au);

  // From aloft: what the link sends comes out at the master byte for byte.
  FrameWriter companion(1, 191);
  const Bytes reply = companion.write(heartbeat);
  ASSERT_TRUE(link->send(reply)) << link->error();
  EXPECT_EQ(pty.read_master(reply.size()), reply);

  // Nothing waiting: receive times out with 0.
  std::array<std::uint8_t, 64> buffer{};
  EXPECT_EQ(link->receive(buffer, 50), 0);

  // The other end goes (a USB radio unplugged): an error that ends the link.
  pty.close_master();
  EXPECT_LT(link->receive(buffer, kWait_ms), 0);
  EXPECT_NE(link->error().find(spec), std::string::npos) << link->error();
}

// The settings a link left on its tty, read through a second descriptor of the same terminal.
termios settings_of(const std::string& path) {
  termios settings{};
  const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
  EXPECT_GE(fd, 0) << path;
  if (fd < 0) return settings;
  EXPECT_EQ(::tcgetattr(fd, &settings), 0);
  ::close(fd);
  return settings;
}

TEST(MavlinkLink, ASerialLinkIsRaw8N1WithoutFlowControlAtItsBaud) {
  for (const auto& [suffix, speed] : {std::pair<std::string, speed_t>{"", B57600},
                                      std::pair<std::string, speed_t>{":921600", B921600}}) {
    PseudoTerminal pty;
    ASSERT_FALSE(pty.slave_path.empty());
    std::unique_ptr<Link> link = opened("serial:" + pty.slave_path + suffix);
    ASSERT_TRUE(link);
    const termios settings = settings_of(pty.slave_path);
    EXPECT_EQ(::cfgetospeed(&settings), speed) << suffix;
    EXPECT_EQ(::cfgetispeed(&settings), speed) << suffix;
    EXPECT_EQ(settings.c_cflag & CSIZE, static_cast<tcflag_t>(CS8));
    EXPECT_EQ(settings.c_cflag & (PARENB | CSTOPB | CRTSCTS), 0u);
    EXPECT_EQ(settings.c_lflag & (ICANON | ECHO | ISIG | IEXTEN), 0u);
    EXPECT_EQ(settings.c_iflag & (IXON | IXOFF | ICRNL | INLCR | ISTRIP), 0u);
    EXPECT_EQ(settings.c_oflag & OPOST, 0u);
  }
}

TEST(MavlinkLink, ASerialDeviceNameMayHoldColons) {
  // udev names adapters by their bus path: a symbolic link of such a name to the pty.
  PseudoTerminal pty;
  ASSERT_FALSE(pty.slave_path.empty());
  std::string directory = "/tmp/aloft-serial-XXXXXX";
  ASSERT_NE(::mkdtemp(directory.data()), nullptr);
  const std::string path = directory + "/pci-0000:00:14.0-usb-0:1:1.0-port0";
  ASSERT_EQ(::symlink(pty.slave_path.c_str(), path.c_str()), 0);
  for (const auto& [suffix, speed] : {std::pair<std::string, speed_t>{"", B57600},
                                      std::pair<std::string, speed_t>{":115200", B115200}}) {
    std::unique_ptr<Link> link = opened("serial:" + path + suffix);
    ASSERT_TRUE(link) << suffix;
    EXPECT_FALSE(link->datagrams());
    const termios settings = settings_of(path);
    EXPECT_EQ(::cfgetospeed(&settings), speed) << suffix;
    const Bytes bytes = {1, 2, 3};
    ASSERT_TRUE(link->send(bytes)) << link->error();
    EXPECT_EQ(pty.read_master(bytes.size()), bytes) << suffix;
  }
  ::unlink(path.c_str());
  ::rmdir(directory.c_str());
}

// Bytes waiting at the master, read until none comes for a moment.
Bytes drain(int master) {
  Bytes got;
  std::array<std::uint8_t, 4096> buffer{};
  for (;;) {
    pollfd entry{master, POLLIN, 0};
    if (::poll(&entry, 1, 100) <= 0) break;
    const ssize_t read_bytes = ::read(master, buffer.data(), buffer.size());
    if (read_bytes <= 0) break;
    got.insert(got.end(), buffer.begin(), buffer.begin() + read_bytes);
  }
  return got;
}

TEST(MavlinkLink, ASerialFrameWrittenInPartIsFinishedBeforeTheNext) {
  // Nobody reads the pty: its queue fills, and a frame goes in only in part. The rest must go
  // out before the next frame, or the receiver sees half a frame and drops it with the next.
  PseudoTerminal pty;
  ASSERT_FALSE(pty.slave_path.empty());
  std::unique_ptr<Link> link = opened("serial:" + pty.slave_path);
  ASSERT_TRUE(link);
  FrameWriter writer(1, 191);
  StatusText text;
  text.text = "a frame must not be cut in two by a full device";
  const std::size_t frame_size = writer.write(text).size();
  Bytes on_the_wire;
  long frames_whole = 0;
  bool started_in_part = false;
  for (int filling = 0; filling < 10 && !started_in_part; ++filling) {
    while (link->send(writer.write(text))) ++frames_whole;
    // Full: what is there is whole frames, and maybe the start of one.
    append(on_the_wire, drain(pty.master));
    started_in_part = on_the_wire.size() % frame_size != 0;
  }
  ASSERT_TRUE(started_in_part) << "the device always filled at a frame's end";
  EXPECT_NE(link->error().find("the rest goes first on the next send"), std::string::npos)
      << link->error();
  ASSERT_TRUE(link->send(writer.write(text))) << link->error();
  append(on_the_wire, drain(pty.master));

  FrameParser parser;
  long taken = 0;
  parser.feed(on_the_wire, 0, [&](const ReceivedFrame&) { ++taken; });
  EXPECT_EQ(taken, frames_whole + 2);  // the one started in part, and the last
  EXPECT_EQ(parser.counts().garbage_bytes, 0);
  EXPECT_EQ(parser.counts().refused(), 0);
  EXPECT_EQ(parser.buffered_bytes(), 0u);
}

// What the SIGALRM handler of the test below reads from the pty's master, where only plain
// globals and read(2) are safe.
int master_for_signal = -1;
std::array<std::uint8_t, 1 << 17> read_in_signal;
volatile std::sig_atomic_t read_in_signal_size = 0;

extern "C" void read_master_in_signal(int) {
  for (;;) {
    const auto at = static_cast<std::size_t>(read_in_signal_size);
    const ssize_t got =
        ::read(master_for_signal, read_in_signal.data() + at, read_in_signal.size() - at);
    if (got <= 0) break;
    read_in_signal_size = static_cast<std::sig_atomic_t>(at + static_cast<std::size_t>(got));
  }
}

TEST(MavlinkLink, ASerialSendRidesOutASignalWhileItWaitsForTheDevice) {
  PseudoTerminal pty;
  ASSERT_FALSE(pty.slave_path.empty());
  std::unique_ptr<Link> link = opened("serial:" + pty.slave_path);
  ASSERT_TRUE(link);
  ASSERT_EQ(::fcntl(pty.master, F_SETFL, ::fcntl(pty.master, F_GETFL) | O_NONBLOCK), 0);
  // Fill the device through a second descriptor until it stays full.
  const int filler = ::open(pty.slave_path.c_str(), O_WRONLY | O_NOCTTY | O_NONBLOCK);
  ASSERT_GE(filler, 0);
  const Bytes junk(4096, 0x55);
  for (int round = 0; round < 100; ++round) {
    long wrote = 0;
    for (const std::size_t size : {junk.size(), std::size_t{1}}) {
      for (ssize_t got; (got = ::write(filler, junk.data(), size)) > 0;) wrote += got;
    }
    pollfd entry{filler, POLLOUT, 0};
    if (wrote == 0 && ::poll(&entry, 1, 20) == 0) break;
  }
  ::close(filler);

  // While send waits for room, a signal comes (no SA_RESTART: the wait is interrupted), and
  // its handler makes room by reading the master.
  master_for_signal = pty.master;
  read_in_signal_size = 0;
  struct sigaction action {};
  action.sa_handler = read_master_in_signal;
  struct sigaction previous {};
  ASSERT_EQ(::sigaction(SIGALRM, &action, &previous), 0);
  itimerval timer{};
  timer.it_value.tv_usec = 30'000;
  ASSERT_EQ(::setitimer(ITIMER_REAL, &timer, nullptr), 0);
  FrameWriter writer(1, 191);
  const Bytes frame = writer.write(heartbeat_of(kTypeOnboardController));
  const bool sent = link->send(frame);
  const itimerval off{};
  ::setitimer(ITIMER_REAL, &off, nullptr);
  ::sigaction(SIGALRM, &previous, nullptr);
  EXPECT_GT(read_in_signal_size, 0) << "the signal came after send() had returned";
  ASSERT_TRUE(sent) << link->error();

  Bytes on_the_wire(read_in_signal.begin(), read_in_signal.begin() + read_in_signal_size);
  append(on_the_wire, drain(pty.master));
  ASSERT_GE(on_the_wire.size(), frame.size());
  EXPECT_EQ(Bytes(on_the_wire.end() - static_cast<std::ptrdiff_t>(frame.size()), on_the_wire.end()),
            frame);
}

TEST(MavlinkLink, BadSpecsAreRefusedNamingThem) {
  EXPECT_EQ(refusal("tcp:127.0.0.1:5760"),
            "'tcp:127.0.0.1:5760': unknown link kind 'tcp' (expected udp:BIND_HOST:PORT, "
            "udpout:HOST:PORT or serial:DEVICE[:BAUD])");
  EXPECT_EQ(refusal(""),
            "'': unknown link kind '' (expected udp:BIND_HOST:PORT, "
            "udpout:HOST:PORT or serial:DEVICE[:BAUD])");
  EXPECT_EQ(refusal("udp:14540"), "'udp:14540': expected HOST:PORT after the kind");
  EXPECT_EQ(refusal("udp:"), "'udp:': expected HOST:PORT after the kind");
  EXPECT_EQ(refusal("udp:0.0.0.0:"), "'udp:0.0.0.0:': port '' is not a number from 1 to 65535");
  EXPECT_EQ(refusal("udp:0.0.0.0:0"), "'udp:0.0.0.0:0': port '0' is not a number from 1 to 65535");
  EXPECT_EQ(refusal("udpout:127.0.0.1:70000"),
            "'udpout:127.0.0.1:70000': port '70000' is not a number from 1 to 65535");
  EXPECT_EQ(refusal("udp:0.0.0.0:145x0"),
            "'udp:0.0.0.0:145x0': port '145x0' is not a number from 1 to 65535");
  EXPECT_EQ(refusal("udp:::1:14540"),
            "'udp:::1:14540': an IPv6 address goes in brackets: [ADDRESS]:PORT");
  EXPECT_NE(refusal("udpout:no-such-host.invalid:14540")
                .find("'udpout:no-such-host.invalid:14540': cannot resolve host "
                      "'no-such-host.invalid'"),
            std::string::npos);
  EXPECT_NE(refusal("udp:192.0.2.1:17047")
                .find("'udp:192.0.2.1:17047': cannot listen on "
                      "192.0.2.1:17047"),
            std::string::npos);
  EXPECT_EQ(refusal("serial:"), "'serial:': expected serial:DEVICE[:BAUD]");
  // Text after the last ':' that is not all digits is part of the device's name.
  EXPECT_EQ(refusal("serial:/dev/ttyUSB0:fast"),
            "'serial:/dev/ttyUSB0:fast': cannot open /dev/ttyUSB0:fast: No such file or directory");
  EXPECT_EQ(refusal("serial:/dev/ttyUSB0:"),
            "'serial:/dev/ttyUSB0:': expected a baud rate after the last ':'");
  EXPECT_EQ(refusal("serial:/dev/ttyUSB0:99999999999999999999"),
            "'serial:/dev/ttyUSB0:99999999999999999999': baud rate 99999999999999999999 is not a "
            "standard rate");
  EXPECT_EQ(refusal("serial:/dev/ttyUSB0:12345")
                .rfind("'serial:/dev/ttyUSB0:12345': baud rate 12345 is not a standard rate", 0),
            0u);
  EXPECT_EQ(refusal("serial:/dev/aloft-no-such-device"),
            "'serial:/dev/aloft-no-such-device': cannot open /dev/aloft-no-such-device: No such "
            "file or directory");
  EXPECT_EQ(refusal("serial:/dev/null:57600"),
            "'serial:/dev/null:57600': /dev/null is not a terminal device");
}

TEST(MavlinkLink, APortInUseIsRefused) {
  std::unique_ptr<Link> first = opened("udp:127.0.0.1:17049");
  ASSERT_TRUE(first);
  EXPECT_EQ(refusal("udp:127.0.0.1:17049"),
            "'udp:127.0.0.1:17049': cannot listen on 127.0.0.1:17049: Address already in use");
}

TEST(MavlinkLink, BracketedIpv6AddressesAreTaken) {
  // Where the machine has no IPv6 loopback the bind fails, with the spec named; either way the
  // spec is understood.
  LinkOpening opening = open_link("udp:[::1]:17051");
  if (opening.link) {
    EXPECT_EQ(opening.link->describe(), "udp:[::1]:17051, no peer yet");
  } else {
    EXPECT_EQ(opening.error.rfind("'udp:[::1]:17051': cannot", 0), 0u) << opening.error;
  }
}

}  // namespace
}  // namespace aloft::mavlink
