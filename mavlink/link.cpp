#include "link.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cstring>
#include <optional>
#include <utility>
#include <vector>

namespace aloft::mavlink {
namespace {

constexpr int kDefaultBaud = 57600;
// How long one send() waits, in all, for a full serial device to take its bytes.
constexpr int kSerialWriteWait_ms = 200;

std::string errno_text(int error) { return std::strerror(error); }

// Closes the descriptor it owns.
class FileDescriptor {
 public:
  FileDescriptor() = default;
  explicit FileDescriptor(int fd) : fd_(fd) {}
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  FileDescriptor(FileDescriptor&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}
  FileDescriptor& operator=(FileDescriptor&& other) noexcept {
    std::swap(fd_, other.fd_);
    return *this;
  }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  int get() const { return fd_; }

 private:
  int fd_ = -1;
};

enum class Readiness {
  readable,       // receive() has bytes without waiting
  not_yet,        // nothing within the wait, or interrupted by a signal
  error_pending,  // hung up or an error reported on it (POLLHUP, POLLERR)
  failed,         // poll(2) itself failed, or the descriptor is not open
};

// Waits up to timeout_ms for `fd` to become readable; `error` says why when it is not.
Readiness wait_readable(int fd, int timeout_ms, std::string& error) {
  pollfd entry{fd, POLLIN, 0};
  const int ready = ::poll(&entry, 1, std::max(timeout_ms, 0));
  if (ready < 0) {
    if (errno == EINTR) return Readiness::not_yet;
    error = "poll: " + errno_text(errno);
    return Readiness::failed;
  }
  if (ready == 0) return Readiness::not_yet;
  if (entry.revents & POLLIN) return Readiness::readable;
  if (entry.revents & POLLNVAL) {
    error = "the descriptor is not open";
    return Readiness::failed;
  }
  if (entry.revents & (POLLHUP | POLLERR)) {
    error = "the device hung up or failed";
    return Readiness::error_pending;
  }
  return Readiness::not_yet;
}

struct Endpoint {
  sockaddr_storage address{};
  socklen_t size = 0;
};

std::string text_of(const Endpoint& endpoint) {
  char host[NI_MAXHOST] = {0};
  char port[NI_MAXSERV] = {0};
  if (::getnameinfo(reinterpret_cast<const sockaddr*>(&endpoint.address), endpoint.size, host,
                    sizeof host, port, sizeof port, NI_NUMERICHOST | NI_NUMERICSERV) != 0) {
    return "?";
  }
  const bool v6 = endpoint.address.ss_family == AF_INET6;
  return (v6 ? "[" + std::string(host) + "]" : std::string(host)) + ":" + port;
}

std::optional<long> number_of(const std::string& text) {
  long value = 0;
  const char* end = text.data() + text.size();
  const auto [at, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc() || at != end) return std::nullopt;
  return value;
}

struct HostPort {
  std::string host;
  int port = 0;
};

// "HOST:PORT", HOST a name, an IPv4 address or a bracketed IPv6 one ("[::1]:14540").
std::optional<HostPort> host_port_of(const std::string& text, std::string& error) {
  const std::size_t colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0) {
    error = "expected HOST:PORT after the kind";
    return std::nullopt;
  }
  HostPort result;
  result.host = text.substr(0, colon);
  if (result.host.front() == '[') {
    if (result.host.size() < 3 || result.host.back() != ']') {
      error = "a bracketed IPv6 address needs its closing ']'";
      return std::nullopt;
    }
    result.host = result.host.substr(1, result.host.size() - 2);
  } else if (result.host.find(':') != std::string::npos) {
    error = "an IPv6 address goes in brackets: [ADDRESS]:PORT";
    return std::nullopt;
  }
  const std::string port_text = text.substr(colon + 1);
  const std::optional<long> port = number_of(port_text);
  if (!port || *port < 1 || *port > 65535) {
    error = "port '" + port_text + "' is not a number from 1 to 65535";
    return std::nullopt;
  }
  result.port = static_cast<int>(*port);
  return result;
}

std::optional<Endpoint> resolve(const HostPort& where, bool passive, std::string& error) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_DGRAM;
  hints.ai_flags = AI_NUMERICSERV | (passive ? AI_PASSIVE : 0);
  addrinfo* found = nullptr;
  const std::string port = std::to_string(where.port);
  const int status = ::getaddrinfo(where.host.c_str(), port.c_str(), &hints, &found);
  if (status != 0 || found == nullptr) {
    error = "cannot resolve host '" + where.host + "': " + ::gai_strerror(status);
    return std::nullopt;
  }
  Endpoint endpoint;
  std::memcpy(&endpoint.address, found->ai_addr, found->ai_addrlen);
  endpoint.size = found->ai_addrlen;
  ::freeaddrinfo(found);
  return endpoint;
}

// Both UDP kinds: `udp:` listens and answers the confirmed peer, `udpout:` sends to a fixed
// address from an ephemeral port.
class UdpLink final : public Link {
 public:
  UdpLink(std::string spec, FileDescriptor socket, std::optional<Endpoint> fixed_peer)
      : spec_(std::move(spec)),
        socket_(std::move(socket)),
        sends_to_fixed_peer_(fixed_peer.has_value()),
        peer_(std::move(fixed_peer)) {}

  bool send(std::span<const std::uint8_t> bytes) override {
    if (!peer_) {
      error_ = "'" + spec_ + "': no peer yet (send() needs a frame heard from it first)";
      return false;
    }
    const ssize_t sent = ::sendto(socket_.get(), bytes.data(), bytes.size(), MSG_NOSIGNAL,
                                  reinterpret_cast<const sockaddr*>(&peer_->address), peer_->size);
    if (sent < 0 || static_cast<std::size_t>(sent) != bytes.size()) {
      error_ = "'" + spec_ + "': send to " + text_of(*peer_) + ": " +
               (sent < 0 ? errno_text(errno) : "datagram cut short");
      return false;
    }
    return true;
  }

  long receive(std::span<std::uint8_t> buffer, int timeout_ms) override {
    std::string why;
    const Readiness readiness = wait_readable(socket_.get(), timeout_ms, why);
    if (readiness == Readiness::failed) return ended(why);
    if (readiness == Readiness::error_pending) {
      // A socket error (an ICMP report) is read, which clears it; a UDP socket outlives it.
      int pending = 0;
      socklen_t size = sizeof pending;
      ::getsockopt(socket_.get(), SOL_SOCKET, SO_ERROR, &pending, &size);
      return transient(pending != 0 ? errno_text(pending) : why);
    }
    if (readiness == Readiness::not_yet) return 0;
    Endpoint from;
    from.size = sizeof from.address;
    // One datagram; MSG_TRUNC makes recvfrom give its whole size even when the buffer is smaller.
    const ssize_t got = ::recvfrom(socket_.get(), buffer.data(), buffer.size(), MSG_TRUNC,
                                   reinterpret_cast<sockaddr*>(&from.address), &from.size);
    if (got < 0) {
      const int error = errno;
      if (error == EAGAIN || error == EWOULDBLOCK || error == EINTR) return 0;
      if (error == EBADF || error == ENOTSOCK || error == EFAULT || error == EINVAL) {
        return ended("receive: " + errno_text(error));
      }
      return transient("receive: " + errno_text(error));
    }
    last_sender_ = from;
    if (static_cast<std::size_t>(got) > buffer.size()) {
      transient("a datagram of " + std::to_string(got) + " bytes from " + text_of(from) +
                " was cut to the buffer's " + std::to_string(buffer.size()));
      return static_cast<long>(buffer.size());
    }
    return static_cast<long>(got);
  }

  bool datagrams() const override { return true; }
  long transient_errors() const override { return transient_errors_; }

  void confirm_last_sender() override {
    if (!sends_to_fixed_peer_ && last_sender_) peer_ = last_sender_;
  }

  std::string describe() const override {
    if (sends_to_fixed_peer_) return spec_ + ", from " + text_of(local_endpoint());
    return spec_ + (peer_ ? ", peer " + text_of(*peer_) : ", no peer yet");
  }
  const std::string& error() const override { return error_; }
  int poll_fd() const override { return socket_.get(); }

 private:
  // An error the link goes on after: said, counted, nothing received.
  long transient(const std::string& why) {
    error_ = "'" + spec_ + "': " + why;
    ++transient_errors_;
    return 0;
  }
  long ended(const std::string& why) {
    error_ = "'" + spec_ + "': " + why;
    return -1;
  }

  Endpoint local_endpoint() const {
    Endpoint local;
    local.size = sizeof local.address;
    ::getsockname(socket_.get(), reinterpret_cast<sockaddr*>(&local.address), &local.size);
    return local;
  }

  std::string spec_;
  FileDescriptor socket_;
  bool sends_to_fixed_peer_;
  std::optional<Endpoint> peer_;
  std::optional<Endpoint> last_sender_;
  std::string error_;
  long transient_errors_ = 0;
};

class SerialLink final : public Link {
 public:
  SerialLink(std::string spec, FileDescriptor device)
      : spec_(std::move(spec)), device_(std::move(device)) {}

  bool send(std::span<const std::uint8_t> bytes) override {
    // The rest of a frame started earlier goes first: a new frame after half of one would make
    // the receiver drop both.
    if (!unsent_.empty()) {
      const Written finished = write_within_wait(unsent_);
      unsent_.erase(unsent_.begin(), unsent_.begin() + static_cast<std::ptrdiff_t>(finished.bytes));
      if (!unsent_.empty()) {
        if (!finished.failed) {
          error_ = "'" + spec_ + "': the device takes no more bytes (" +
                   std::to_string(unsent_.size()) +
                   " bytes of an earlier frame still to write; this one not started)";
        }
        return false;
      }
    }
    const Written written = write_within_wait(bytes);
    if (written.bytes == bytes.size()) return true;
    if (written.bytes > 0) {
      unsent_.assign(bytes.begin() + static_cast<std::ptrdiff_t>(written.bytes), bytes.end());
    }
    if (!written.failed) {
      error_ = "'" + spec_ + "': the device takes no more bytes (" + std::to_string(written.bytes) +
               " of " + std::to_string(bytes.size()) + " written" +
               (written.bytes > 0 ? "; the rest goes first on the next send)" : ")");
    }
    return false;
  }

  long receive(std::span<std::uint8_t> buffer, int timeout_ms) override {
    std::string why;
    const Readiness readiness = wait_readable(device_.get(), timeout_ms, why);
    if (readiness == Readiness::failed || readiness == Readiness::error_pending) {
      error_ = "'" + spec_ + "': " + why;
      return -1;
    }
    if (readiness == Readiness::not_yet) return 0;
    const ssize_t got = ::read(device_.get(), buffer.data(), buffer.size());
    if (got > 0) return static_cast<long>(got);
    if (got < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) return 0;
    error_ = "'" + spec_ + "': " + (got == 0 ? "the device hung up" : "read: " + errno_text(errno));
    return -1;
  }

  bool datagrams() const override { return false; }
  // A tty's errors all end the link.
  long transient_errors() const override { return 0; }
  std::string describe() const override { return spec_; }
  const std::string& error() const override { return error_; }
  int poll_fd() const override { return device_.get(); }

 private:
  struct Written {
    std::size_t bytes = 0;
    bool failed = false;  // a write error other than a full device, said in error_
  };

  // Writes as much of `bytes` as the device takes within kSerialWriteWait_ms, retrying when a
  // signal interrupts the write or the wait.
  Written write_within_wait(std::span<const std::uint8_t> bytes) {
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::milliseconds(kSerialWriteWait_ms);
    Written written;
    while (written.bytes < bytes.size()) {
      const ssize_t wrote =
          ::write(device_.get(), bytes.data() + written.bytes, bytes.size() - written.bytes);
      if (wrote > 0) {
        written.bytes += static_cast<std::size_t>(wrote);
        continue;
      }
      if (wrote < 0 && errno == EINTR) continue;
      if (wrote < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
            deadline - std::chrono::steady_clock::now());
        if (left.count() <= 0) break;  // full for the whole wait
        pollfd entry{device_.get(), POLLOUT, 0};
        if (::poll(&entry, 1, static_cast<int>(left.count())) < 0 && errno != EINTR) {
          error_ = "'" + spec_ + "': poll: " + errno_text(errno);
          written.failed = true;
          break;
        }
        continue;  // writable, hung up (the write says so), interrupted, or the wait is over
      }
      error_ = "'" + spec_ + "': write: " + (wrote < 0 ? errno_text(errno) : "nothing written");
      written.failed = true;
      break;
    }
    return written;
  }

  std::string spec_;
  FileDescriptor device_;
  std::string error_;
  std::vector<std::uint8_t> unsent_;  // the rest of a frame the device took only part of
};

std::optional<speed_t> speed_of(long baud) {
  static constexpr std::array<std::pair<long, speed_t>, 30> kSpeeds = {{
      {50, B50},           {75, B75},           {110, B110},         {134, B134},
      {150, B150},         {200, B200},         {300, B300},         {600, B600},
      {1200, B1200},       {1800, B1800},       {2400, B2400},       {4800, B4800},
      {9600, B9600},       {19200, B19200},     {38400, B38400},     {57600, B57600},
      {115200, B115200},   {230400, B230400},   {460800, B460800},   {500000, B500000},
      {576000, B576000},   {921600, B921600},   {1000000, B1000000}, {1152000, B1152000},
      {1500000, B1500000}, {2000000, B2000000}, {2500000, B2500000}, {3000000, B3000000},
      {3500000, B3500000}, {4000000, B4000000},
  }};
  for (const auto& [rate, speed] : kSpeeds) {
    if (rate == baud) return speed;
  }
  return std::nullopt;
}

LinkOpening failed(const std::string& spec, const std::string& why) {
  return {nullptr, "'" + spec + "': " + why};
}

LinkOpening open_udp(const std::string& spec, const std::string& rest, bool listen) {
  std::string error;
  const std::optional<HostPort> where = host_port_of(rest, error);
  if (!where) return failed(spec, error);
  const std::optional<Endpoint> endpoint = resolve(*where, listen, error);
  if (!endpoint) return failed(spec, error);
  FileDescriptor socket(
      ::socket(endpoint->address.ss_family, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0));
  if (socket.get() < 0) return failed(spec, "cannot open a UDP socket: " + errno_text(errno));
  if (listen) {
    if (::bind(socket.get(), reinterpret_cast<const sockaddr*>(&endpoint->address),
               endpoint->size) != 0) {
      return failed(spec, "cannot listen on " + text_of(*endpoint) + ": " + errno_text(errno));
    }
    return {std::make_unique<UdpLink>(spec, std::move(socket), std::nullopt), ""};
  }
  // Bound at once to an ephemeral port, so replies can come before the first send.
  Endpoint any;
  any.address.ss_family = endpoint->address.ss_family;
  any.size = endpoint->size;
  if (::bind(socket.get(), reinterpret_cast<const sockaddr*>(&any.address), any.size) != 0) {
    return failed(spec, "cannot bind an ephemeral port: " + errno_text(errno));
  }
  return {std::make_unique<UdpLink>(spec, std::move(socket), endpoint), ""};
}

LinkOpening open_serial(const std::string& spec, const std::string& rest) {
  std::string device = rest;
  long baud = kDefaultBaud;
  // Only an all-digit suffix is a baud: device names may hold ':' themselves (udev's
  // /dev/serial/by-path/pci-0000:00:14.0-usb-0:1:1.0-port0).
  const std::size_t colon = rest.rfind(':');
  if (colon != std::string::npos) {
    const std::string suffix = rest.substr(colon + 1);
    if (suffix.empty()) return failed(spec, "expected a baud rate after the last ':'");
    if (std::all_of(suffix.begin(), suffix.end(),
                    [](char digit) { return digit >= '0' && digit <= '9'; })) {
      const std::optional<long> number = number_of(suffix);
      if (!number) return failed(spec, "baud rate " + suffix + " is not a standard rate");
      baud = *number;
      device = rest.substr(0, colon);
    }
  }
  if (device.empty()) return failed(spec, "expected serial:DEVICE[:BAUD]");
  const std::optional<speed_t> speed = speed_of(baud);
  if (!speed) {
    return failed(spec, "baud rate " + std::to_string(baud) +
                            " is not a standard rate (9600, 19200, 38400, 57600, 115200, "
                            "230400, 460800, 921600, ...)");
  }
  FileDescriptor fd(::open(device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC));
  if (fd.get() < 0) return failed(spec, "cannot open " + device + ": " + errno_text(errno));
  if (!::isatty(fd.get())) return failed(spec, device + " is not a terminal device");
  termios settings{};
  if (::tcgetattr(fd.get(), &settings) != 0) {
    return failed(spec, "cannot read the settings of " + device + ": " + errno_text(errno));
  }
  // Raw bytes, 8 data bits, no parity, one stop bit, no flow control of either kind.
  ::cfmakeraw(&settings);
  settings.c_cflag &= ~static_cast<tcflag_t>(PARENB | CSTOPB | CSIZE | CRTSCTS);
  settings.c_cflag |= CS8 | CLOCAL | CREAD;
  settings.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  settings.c_cc[VMIN] = 0;
  settings.c_cc[VTIME] = 0;
  if (::cfsetispeed(&settings, *speed) != 0 || ::cfsetospeed(&settings, *speed) != 0 ||
      ::tcsetattr(fd.get(), TCSANOW, &settings) != 0) {
    return failed(spec, "cannot set " + device + " to " + std::to_string(baud) +
                            " baud 8N1: " + errno_text(errno));
  }
  ::tcflush(fd.get(), TCIOFLUSH);
  return {std::make_unique<SerialLink>(spec, std::move(fd)), ""};
}

}  // namespace

LinkOpening open_link(const std::string& spec) {
  const std::size_t colon = spec.find(':');
  const std::string kind = spec.substr(0, colon);
  const std::string rest = colon == std::string::npos ? "" : spec.substr(colon + 1);
  if (kind == "udp") return open_udp(spec, rest, true);
  if (kind == "udpout") return open_udp(spec, rest, false);
  if (kind == "serial") return open_serial(spec, rest);
  return failed(spec, "unknown link kind '" + kind +
                          "' (expected udp:BIND_HOST:PORT, udpout:HOST:PORT or "
                          "serial:DEVICE[:BAUD])");
}

}  // namespace aloft::mavlink
