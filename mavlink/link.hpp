// A MAVLink byte link: a UDP socket or a serial port, named by a spec string
//   udp:BIND_HOST:PORT    listen there; send to the peer whose datagram last held a frame the
//                         parser took (confirm_last_sender), so garbage from elsewhere cannot
//                         redirect the link (an offboard computer's end: PX4 SITL sends to 14540)
//   udpout:HOST:PORT      send to HOST:PORT from an ephemeral port, take what comes back
//                         (a vehicle's end, as PX4 SITL; or a ground station's to a vehicle)
//   serial:DEVICE[:BAUD]  a tty in raw mode, 8N1, no flow control (default 57600 baud)
// The thin adapter between FrameParser / FrameWriter and the operating system: no MAVLink in
// it. One thread owns a link.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>

namespace aloft::mavlink {

class Link {
 public:
  virtual ~Link() = default;
  // Sends `bytes` whole (one datagram, or written to the tty); false with error() set when it
  // could not (a udp: link before any peer was heard, a full or gone device).
  virtual bool send(std::span<const std::uint8_t> bytes) = 0;
  // Waits up to timeout_ms for bytes and returns how many it put into `buffer` (0: none came).
  // Negative on an error that ends the link (a serial device unplugged), with error() set.
  virtual long receive(std::span<std::uint8_t> buffer, int timeout_ms) = 0;
  // The spec as opened, and where it is connected ("udp:0.0.0.0:14540, peer 127.0.0.1:14580").
  virtual std::string describe() const = 0;
  virtual const std::string& error() const = 0;
  // The file descriptor to poll(2) for reading beside others (an LCM instance's): readable
  // means receive() has bytes without waiting.
  virtual int poll_fd() const = 0;
  // udp: only: the sender of the last datagram receive() returned held a valid frame, so it
  // becomes the peer send() goes to. A no-op for the other links.
  virtual void confirm_last_sender() {}
};

struct LinkOpening {
  std::unique_ptr<Link> link;
  std::string error;  // when no link: "'SPEC': what is wrong"
};

// Opens the link `spec` names; a malformed spec, an unknown host, a port in use or a device
// that does not open is an error naming the spec.
LinkOpening open_link(const std::string& spec);

}  // namespace aloft::mavlink
