// SignedBus: an lcm::LCM with signing (signature.hpp, docs/bus-signing.md), the MessageBus
// (message_bus.hpp) of every aloft program. With a key it signs what it publishes and passes on to
// its subscribers only what is validly signed and not a replay, counting the rest by channel;
// without one it publishes unsigned and passes on everything, a signed message's trailer cut off,
// so it still reads a signed bus (without verifying it).
//
// It borrows the lcm::LCM, which must outlive it. Threads: publish() from any thread (one mutex
// covers signing and sending, so a stream's timestamps leave in order and LCM's publish is never
// entered twice); handlers run on the thread that calls the LCM's handle()/handleTimeout(), as
// LCM's own; filter() and counts() from any thread (they share a second mutex).
#pragma once

#include "bus_key.hpp"
#include "lcm_codec.hpp"
#include "message_bus.hpp"
#include "signature.hpp"

#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <functional>
#include <list>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace aloft::bus {

// Default link ids (--bus-link-id), one per program that publishes, so that their streams never
// collide; two instances of one program on one bus each need their own.
constexpr std::uint8_t kLinkAloftd = 1;
constexpr std::uint8_t kLinkAloftSim = 2;
constexpr std::uint8_t kLinkAloftView = 3;     // publishes nothing
constexpr std::uint8_t kLinkAloftMonitor = 4;  // publishes nothing
constexpr std::uint8_t kLinkAloftMavlink = 5;  // the vehicle bridge (tools/mavlink)
constexpr std::uint8_t kLinkTestProbe = 200;   // tests/integration's BusProbe

// What filter() made of one message.
struct Filtered {
  enum class Verdict { accepted, unsigned_message, bad_signature, replayed };
  Verdict verdict = Verdict::accepted;
  std::size_t payload_size_bytes = 0;  // of the LCM encoding, which starts the message
};

const char* to_string(Filtered::Verdict verdict);

// What was dropped between two counts, by channel, for a log line: "ALOFT_VEHICLE_STATE: 3
// unsigned, 1 bad signature; ALOFT_COMMAND: 2 replayed" (channels without drops left out).
std::string describe_drops(const BusCounts& before, const BusCounts& after);

// The Unix time in µs, as the system clock tells it: the default clock of SignedBus.
std::int64_t system_unix_us();
// The same clock in signature units (signature.hpp, timestamp_of_unix_us): a signer's "now", for
// the MAVLink signing of aloft-sim and the tests too.
std::uint64_t system_signature_timestamp();

class SignedBus : public MessageBus {
 public:
  SignedBus(lcm::LCM& lcm, std::optional<BusKey> key, std::uint8_t link_id,
            std::function<std::int64_t()> unix_us = system_unix_us);

  bool signing() const override { return key_.has_value(); }  // and verifying
  std::uint8_t link_id() const { return link_id_; }

  // Publishes an LCM encoding, signed when there is a key; LCM's status (0 when sent).
  int publish_bytes(const std::string& channel, const std::uint8_t* data,
                    std::size_t size) override;
  template <typename Message>
  int publish(const std::string& channel, const Message& message) {
    return bus::publish(*this, channel, message);
  }

  // The receive rule for one message as it came on `channel`, counted.
  Filtered filter(const std::string& channel, const std::uint8_t* data, std::size_t size);

  // Subscribes `handler` to `channel` (an LCM channel regex, as LCM's subscribe): it gets the
  // payload of every message filter() accepts.
  void subscribe(const std::string& channel, Handler handler) override;
  // The same, decoded as Message by lcm_codec.hpp (the payload exactly one encoding); what does
  // not decode goes to `invalid` if given. The codec never throws, so nothing unwinds through
  // liblcm's C dispatch from the decoding.
  template <typename Message>
  void subscribe_decoded(const std::string& channel,
                         std::function<void(const std::string&, const Message&)> handler,
                         std::function<void(const std::string&)> invalid = nullptr) {
    subscribe(channel, [handler = std::move(handler), invalid = std::move(invalid)](
                           const std::string& name, const std::uint8_t* payload, std::size_t size) {
      const DecodeResult<Message> decoded = decode<Message>(payload, size);
      if (decoded.message)
        handler(name, *decoded.message);
      else if (invalid)
        invalid(name);
    });
  }

  BusCounts counts() const override;

 private:
  struct Subscriber {
    SignedBus* bus;
    Handler handler;
    // A plain function for LCM's subscribeFunction: its member-function subscribe calls through a
    // pointer to member that UndefinedBehaviorSanitizer reports as a misaligned access.
    static void on_message(const lcm::ReceiveBuffer* buffer, const std::string& channel,
                           Subscriber* self);
  };

  lcm::LCM& lcm_;
  const std::optional<BusKey> key_;
  const std::uint8_t link_id_;
  const std::function<std::int64_t()> unix_us_;
  std::mutex publish_mutex_;
  SenderClock sender_clock_;            // publish_mutex_
  std::vector<std::uint8_t> outgoing_;  // publish_mutex_
  mutable std::mutex receive_mutex_;
  ReplayGuard replay_;                 // receive_mutex_
  BusCounts counts_;                   // receive_mutex_
  std::list<Subscriber> subscribers_;  // stable addresses, for LCM's context pointer
};

}  // namespace aloft::bus
