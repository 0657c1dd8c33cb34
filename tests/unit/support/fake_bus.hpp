// A bus::MessageBus for unit tests of aloftd's loops, with no LCM and no network: it records
// every publish (channel and bytes, in order) and delivers what a test hands it to the matching
// subscribers at once, on the test's thread, as LCM's handle() would. Its signing() and counts()
// are what the test sets. One thread only.
#pragma once

#include "message_bus.hpp"

#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <regex>
#include <string>
#include <utility>
#include <vector>

namespace aloft::test {

class FakeBus : public bus::MessageBus {
 public:
  struct Sent {
    std::string channel;
    std::vector<std::uint8_t> bytes;
  };

  int publish_bytes(const std::string& channel, const std::uint8_t* data,
                    std::size_t size) override {
    sent_.push_back({channel, std::vector<std::uint8_t>(data, data + size)});
    return 0;
  }
  // `channel` is a regex matched against the whole channel name, as LCM's subscribe.
  void subscribe(const std::string& channel, Handler handler) override {
    subscribers_.push_back({std::regex(channel), std::move(handler)});
  }
  bool signing() const override { return signing_; }
  bus::BusCounts counts() const override { return counts_; }

  // Hands `bytes` to every subscriber of `channel`; how many got it.
  int deliver_bytes(const std::string& channel, const std::vector<std::uint8_t>& bytes) {
    int handled = 0;
    for (const Subscriber& subscriber : subscribers_) {
      if (!std::regex_match(channel, subscriber.channel)) continue;
      subscriber.handler(channel, bytes.data(), bytes.size());
      ++handled;
    }
    return handled;
  }
  template <typename Message>
  int deliver(const std::string& channel, const Message& message) {
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(message.getEncodedSize()));
    EXPECT_EQ(message.encode(bytes.data(), 0, static_cast<int>(bytes.size())),
              static_cast<int>(bytes.size()));
    return deliver_bytes(channel, bytes);
  }

  // What was published on `channel` since the last take, decoded (each must decode exactly), and
  // forgotten.
  template <typename Message>
  std::vector<Message> take(const std::string& channel) {
    std::vector<Message> taken;
    std::vector<Sent> kept;
    for (Sent& sent : sent_) {
      if (sent.channel != channel) {
        kept.push_back(std::move(sent));
        continue;
      }
      Message message{};
      const int size = static_cast<int>(sent.bytes.size());
      EXPECT_EQ(message.decode(sent.bytes.data(), 0, size), size) << "on " << channel;
      taken.push_back(std::move(message));
    }
    sent_ = std::move(kept);
    return taken;
  }

  const std::vector<Sent>& sent() const { return sent_; }
  void set_signing(bool signing) { signing_ = signing; }
  void set_counts(bus::BusCounts counts) { counts_ = std::move(counts); }

 private:
  struct Subscriber {
    std::regex channel;
    Handler handler;
  };
  std::vector<Sent> sent_;
  std::vector<Subscriber> subscribers_;
  bool signing_ = false;
  bus::BusCounts counts_;
};

}  // namespace aloft::test
