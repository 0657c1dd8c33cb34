// A MAVLink byte link: a UDP socket or a serial port, named by a spec string
//   udp:BIND_HOST:PORT    listen there; send to the peer whose datagram last held a frame the
//                         parser took (confirm_last_sender), so garbage from elsewhere cannot
//                         redirect the link (an offboard computer's end: PX4 SITL sends to 14540)
//   udpout:HOST:PORT      send to HOST:PORT from an ephemeral port, take what comes back
//                         (a vehicle's end, as PX4 SITL; or a ground station's to a vehicle)
//   serial:DEVICE[:BAUD]  a tty in raw mode, 8N1, no flow control (default 57600 baud); the text
//                         after the last ':' is the baud only when it is all digits, so device
//                         names with ':' (/dev/serial/by-path/pci-0000:00:14.0-usb-0:1:1.0-port0)
//                         are taken whole
// The thin adapter between FrameParser / FrameWriter and the operating system: no MAVLink in
// it. One thread owns a link. Its owner, per receive():
//   const long got = link.receive(buffer, timeout_ms);
//   if (got < 0) -> the link is gone (error() says why)
//   parser.feed(first got bytes of buffer, ...); if (link.datagrams()) parser.end_datagram();
//   if the parser took a frame: link.confirm_last_sender();
//   and log error() when transient_errors() went up.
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
  // could not (a udp: link before any peer was heard, a full or gone device). A serial link
  // that could write only part of `bytes` (the device full past a bounded wait) keeps the rest
  // and writes it first on the next send(), so the tty never carries half a frame followed by
  // another; that send() fails, not starting its own bytes, while the rest still does not go.
  virtual bool send(std::span<const std::uint8_t> bytes) = 0;
  // Waits up to timeout_ms for bytes and returns how many it put into `buffer`: for a datagram
  // link exactly one datagram per call, for a serial link what the tty had. 0: nothing came, or
  // a transient error, after which the link goes on (error() says it, transient_errors() counts
  // it: an ICMP report of an unreachable peer, a receive error the socket outlives; a datagram
  // larger than the buffer is counted too, and returned cut to the buffer). Negative only on an
  // error that ends the link (a serial device unplugged, a socket that no longer works), with
  // error() set.
  virtual long receive(std::span<std::uint8_t> buffer, int timeout_ms) = 0;
  // True for udp: and udpout: links, whose receive() returns whole datagrams: the owner calls
  // FrameParser::end_datagram() after feeding each one. False for serial: links (a byte stream).
  virtual bool datagrams() const = 0;
  // How many errors receive() recovered from since the link was opened (error() says the last).
  virtual long transient_errors() const = 0;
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
