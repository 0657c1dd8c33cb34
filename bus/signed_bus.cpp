#include "signed_bus.hpp"

#include <chrono>

namespace aloft::bus {

const char* to_string(Filtered::Verdict verdict) {
  switch (verdict) {
    case Filtered::Verdict::accepted: return "accepted";
    case Filtered::Verdict::unsigned_message: return "unsigned";
    case Filtered::Verdict::bad_signature: return "bad signature";
    case Filtered::Verdict::replayed: return "replayed";
  }
  return "?";
}

std::string describe_drops(const BusCounts& before, const BusCounts& after) {
  std::string text;
  for (const auto& [channel, now] : after.by_channel) {
    const auto was = before.by_channel.find(channel);
    const ChannelCounts then = was == before.by_channel.end() ? ChannelCounts{} : was->second;
    std::string kinds;
    const auto add = [&](std::int64_t n, const char* what) {
      if (n <= 0) return;
      if (!kinds.empty()) kinds += ", ";
      kinds += std::to_string(n) + " " + what;
    };
    add(now.unsigned_messages - then.unsigned_messages, "unsigned");
    add(now.bad_signature - then.bad_signature, "bad signature");
    add(now.replayed - then.replayed, "replayed");
    if (kinds.empty()) continue;
    if (!text.empty()) text += "; ";
    text += channel + ": " + kinds;
  }
  return text;
}

std::int64_t system_unix_us() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

std::uint64_t system_signature_timestamp() { return timestamp_of_unix_us(system_unix_us()); }

SignedBus::SignedBus(lcm::LCM& lcm, std::optional<BusKey> key, std::uint8_t link_id,
                     std::function<std::int64_t()> unix_us)
    : lcm_(lcm), key_(std::move(key)), link_id_(link_id), unix_us_(std::move(unix_us)) {}

int SignedBus::publish_bytes(const std::string& channel, const std::uint8_t* data,
                             std::size_t size) {
  const std::lock_guard lock(publish_mutex_);
  if (!key_) return lcm_.publish(channel, data, static_cast<unsigned int>(size));
  outgoing_.assign(data, data + size);
  const SignatureFields fields{link_id_, sender_clock_.next(timestamp_of_unix_us(unix_us_()))};
  append_signature(outgoing_, channel, *key_, fields);
  return lcm_.publish(channel, outgoing_.data(), static_cast<unsigned int>(outgoing_.size()));
}

Filtered SignedBus::filter(const std::string& channel, const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> message(data, size);
  Filtered result;
  std::optional<Verified> verified;
  if (key_) verified = verify(message, channel, *key_);  // outside the lock: it is pure
  const std::lock_guard lock(receive_mutex_);
  if (!verified) {
    result.payload_size_bytes = payload_size_bytes(message);
  } else {
    result.payload_size_bytes = verified->payload_size_bytes;
    switch (verified->check) {
      case Check::unsigned_message: result.verdict = Filtered::Verdict::unsigned_message; break;
      case Check::bad_signature: result.verdict = Filtered::Verdict::bad_signature; break;
      case Check::valid:
        if (!replay_.accept(verified->fields, channel, timestamp_of_unix_us(unix_us_()))) {
          result.verdict = Filtered::Verdict::replayed;
        }
        break;
    }
  }
  const auto count = [&](ChannelCounts& counts) {
    switch (result.verdict) {
      case Filtered::Verdict::accepted: ++counts.accepted; break;
      case Filtered::Verdict::unsigned_message: ++counts.unsigned_messages; break;
      case Filtered::Verdict::bad_signature: ++counts.bad_signature; break;
      case Filtered::Verdict::replayed: ++counts.replayed; break;
    }
  };
  count(counts_.by_channel[channel]);
  count(counts_.total);
  return result;
}

void SignedBus::subscribe(const std::string& channel, Handler handler) {
  Subscriber& subscriber = subscribers_.emplace_back(Subscriber{this, std::move(handler)});
  lcm_.subscribeFunction(channel, &Subscriber::on_message, &subscriber);
}

void SignedBus::Subscriber::on_message(const lcm::ReceiveBuffer* buffer, const std::string& channel,
                                       Subscriber* self) {
  const auto* data = static_cast<const std::uint8_t*>(buffer->data);
  const Filtered filtered = self->bus->filter(channel, data, buffer->data_size);
  if (filtered.verdict == Filtered::Verdict::accepted) {
    self->handler(channel, data, filtered.payload_size_bytes);
  }
}

BusCounts SignedBus::counts() const {
  const std::lock_guard lock(receive_mutex_);
  return counts_;
}

}  // namespace aloft::bus
