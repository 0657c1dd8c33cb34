#include "message_codec.hpp"

#include "checksum.hpp"
#include "message_layout.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <iterator>
#include <type_traits>
#include <utility>

namespace aloft::mavlink {
namespace {

// The definitions, one per message: the id and the fields in common.xml's order, `extensions()`
// where common.xml has <extensions/>. The layouts and both directions of the codec are derived
// from these lists, so the order of a message's fields is written down once.
template <typename Message>
struct Definition;

template <>
struct Definition<Heartbeat> {
  static constexpr std::uint32_t id = 0;
  template <typename MessageType, typename Visitor>
  static void fields(MessageType& message, Visitor& visitor) {
    visitor.field("type", message.type);
    visitor.field("autopilot", message.autopilot);
    visitor.field("base_mode", message.base_mode);
    visitor.field("custom_mode", message.custom_mode);
    visitor.field("system_status", message.system_status);
    visitor.field("mavlink_version", message.mavlink_version);
  }
};

template <>
struct Definition<Attitude> {
  static constexpr std::uint32_t id = 30;
  template <typename MessageType, typename Visitor>
  static void fields(MessageType& message, Visitor& visitor) {
    visitor.field("time_boot_ms", message.time_boot_ms);
    visitor.field("roll", message.roll);
    visitor.field("pitch", message.pitch);
    visitor.field("yaw", message.yaw);
    visitor.field("rollspeed", message.rollspeed);
    visitor.field("pitchspeed", message.pitchspeed);
    visitor.field("yawspeed", message.yawspeed);
  }
};

template <>
struct Definition<LocalPositionNed> {
  static constexpr std::uint32_t id = 32;
  template <typename MessageType, typename Visitor>
  static void fields(MessageType& message, Visitor& visitor) {
    visitor.field("time_boot_ms", message.time_boot_ms);
    visitor.field("x", message.x);
    visitor.field("y", message.y);
    visitor.field("z", message.z);
    visitor.field("vx", message.vx);
    visitor.field("vy", message.vy);
    visitor.field("vz", message.vz);
  }
};

template <>
struct Definition<CommandLong> {
  static constexpr std::uint32_t id = 76;
  template <typename MessageType, typename Visitor>
  static void fields(MessageType& message, Visitor& visitor) {
    visitor.field("target_system", message.target_system);
    visitor.field("target_component", message.target_component);
    visitor.field("command", message.command);
    visitor.field("confirmation", message.confirmation);
    visitor.field("param1", message.param1);
    visitor.field("param2", message.param2);
    visitor.field("param3", message.param3);
    visitor.field("param4", message.param4);
    visitor.field("param5", message.param5);
    visitor.field("param6", message.param6);
    visitor.field("param7", message.param7);
  }
};

template <>
struct Definition<CommandAck> {
  static constexpr std::uint32_t id = 77;
  template <typename MessageType, typename Visitor>
  static void fields(MessageType& message, Visitor& visitor) {
    visitor.field("command", message.command);
    visitor.field("result", message.result);
    visitor.extensions();
    visitor.field("progress", message.progress);
    visitor.field("result_param2", message.result_param2);
    visitor.field("target_system", message.target_system);
    visitor.field("target_component", message.target_component);
  }
};

template <>
struct Definition<SetPositionTargetLocalNed> {
  static constexpr std::uint32_t id = 84;
  template <typename MessageType, typename Visitor>
  static void fields(MessageType& message, Visitor& visitor) {
    visitor.field("time_boot_ms", message.time_boot_ms);
    visitor.field("target_system", message.target_system);
    visitor.field("target_component", message.target_component);
    visitor.field("coordinate_frame", message.coordinate_frame);
    visitor.field("type_mask", message.type_mask);
    visitor.field("x", message.x);
    visitor.field("y", message.y);
    visitor.field("z", message.z);
    visitor.field("vx", message.vx);
    visitor.field("vy", message.vy);
    visitor.field("vz", message.vz);
    visitor.field("afx", message.afx);
    visitor.field("afy", message.afy);
    visitor.field("afz", message.afz);
    visitor.field("yaw", message.yaw);
    visitor.field("yaw_rate", message.yaw_rate);
  }
};

template <>
struct Definition<PositionTargetLocalNed> {
  static constexpr std::uint32_t id = 85;
  template <typename MessageType, typename Visitor>
  static void fields(MessageType& message, Visitor& visitor) {
    visitor.field("time_boot_ms", message.time_boot_ms);
    visitor.field("coordinate_frame", message.coordinate_frame);
    visitor.field("type_mask", message.type_mask);
    visitor.field("x", message.x);
    visitor.field("y", message.y);
    visitor.field("z", message.z);
    visitor.field("vx", message.vx);
    visitor.field("vy", message.vy);
    visitor.field("vz", message.vz);
    visitor.field("afx", message.afx);
    visitor.field("afy", message.afy);
    visitor.field("afz", message.afz);
    visitor.field("yaw", message.yaw);
    visitor.field("yaw_rate", message.yaw_rate);
  }
};

template <>
struct Definition<HomePosition> {
  static constexpr std::uint32_t id = 242;
  template <typename MessageType, typename Visitor>
  static void fields(MessageType& message, Visitor& visitor) {
    visitor.field("latitude", message.latitude);
    visitor.field("longitude", message.longitude);
    visitor.field("altitude", message.altitude);
    visitor.field("x", message.x);
    visitor.field("y", message.y);
    visitor.field("z", message.z);
    visitor.array("q", message.q);
    visitor.field("approach_x", message.approach_x);
    visitor.field("approach_y", message.approach_y);
    visitor.field("approach_z", message.approach_z);
    visitor.extensions();
    visitor.field("time_usec", message.time_usec);
  }
};

template <>
struct Definition<ExtendedSysState> {
  static constexpr std::uint32_t id = 245;
  template <typename MessageType, typename Visitor>
  static void fields(MessageType& message, Visitor& visitor) {
    visitor.field("vtol_state", message.vtol_state);
    visitor.field("landed_state", message.landed_state);
  }
};

constexpr std::size_t kStatusTextSize_bytes = 50;

template <>
struct Definition<StatusText> {
  static constexpr std::uint32_t id = 253;
  template <typename MessageType, typename Visitor>
  static void fields(MessageType& message, Visitor& visitor) {
    visitor.field("severity", message.severity);
    visitor.text("text", message.text, kStatusTextSize_bytes);
    visitor.extensions();
    visitor.field("id", message.id);
    visitor.field("chunk_seq", message.chunk_seq);
  }
};

// Every message of common.xml, by id: what framing checks each frame's checksum and skips it
// whole with. Generated from the mavlink-mappings package (the file says how and from which
// version); the unit tests check the ten rows aloft decodes against what the definitions above
// compute.
constexpr MessageInfo kCommonMessages[] = {
#include "common_messages.inc"
};

constexpr bool sorted_by_id() {
  for (std::size_t row = 1; row < std::size(kCommonMessages); ++row) {
    if (kCommonMessages[row - 1].id >= kCommonMessages[row].id) return false;
  }
  return true;
}
static_assert(sorted_by_id(), "common_messages.inc lists each id once, in increasing order");

constexpr const MessageInfo* common_message(std::uint32_t id) {
  const MessageInfo* const end = std::end(kCommonMessages);
  const MessageInfo* const found = std::lower_bound(
      std::begin(kCommonMessages), end, id,
      [](const MessageInfo& info, std::uint32_t wanted) { return info.id < wanted; });
  return found != end && found->id == id ? found : nullptr;
}

// The rows of the ten messages aloft decodes, in the order of Message's alternatives.
template <std::size_t... I>
constexpr std::array<const MessageInfo*, sizeof...(I)> decoded_rows(std::index_sequence<I...>) {
  return {common_message(Definition<std::variant_alternative_t<I, Message>>::id)...};
}
constexpr std::array<const MessageInfo*, std::variant_size_v<Message>> kDecodedMessages =
    decoded_rows(std::make_index_sequence<std::variant_size_v<Message>>{});

constexpr bool every_decoded_message_is_common() {
  for (const MessageInfo* info : kDecodedMessages) {
    if (info == nullptr) return false;
  }
  return true;
}
static_assert(every_decoded_message_is_common(), "each message aloft decodes is in common.xml");

template <typename T>
constexpr const char* type_name() {
  if constexpr (std::is_same_v<T, std::uint8_t>) return "uint8_t";
  if constexpr (std::is_same_v<T, std::int8_t>) return "int8_t";
  if constexpr (std::is_same_v<T, std::uint16_t>) return "uint16_t";
  if constexpr (std::is_same_v<T, std::int16_t>) return "int16_t";
  if constexpr (std::is_same_v<T, std::uint32_t>) return "uint32_t";
  if constexpr (std::is_same_v<T, std::int32_t>) return "int32_t";
  if constexpr (std::is_same_v<T, std::uint64_t>) return "uint64_t";
  if constexpr (std::is_same_v<T, std::int64_t>) return "int64_t";
  if constexpr (std::is_same_v<T, float>) return "float";
  if constexpr (std::is_same_v<T, double>) return "double";
}

// Collects the fields in definition order.
class LayoutCollector {
 public:
  template <typename T>
  void field(const char* name, const T&) {
    add(name, type_name<T>(), sizeof(T), 1, false);
  }
  template <typename T, std::size_t N>
  void array(const char* name, const std::array<T, N>&) {
    add(name, type_name<T>(), sizeof(T), N, true);
  }
  void text(const char* name, const std::string&, std::size_t size_bytes) {
    add(name, "char", 1, size_bytes, true);
  }
  void extensions() { extension_ = true; }

  std::vector<FieldLayout> fields;

 private:
  void add(const char* name, const char* type, std::size_t size, std::size_t count, bool array) {
    FieldLayout field;
    field.name = name;
    field.type = type;
    field.element_size_bytes = size;
    field.count = count;
    field.array = array;
    field.extension = extension_;
    field.definition_index = fields.size();
    fields.push_back(std::move(field));
  }
  bool extension_ = false;
};

MessageLayout layout_from(std::vector<FieldLayout> fields) {
  // Extensions stay in definition order after the base fields, which sort by element size.
  const auto first_extension = std::stable_partition(
      fields.begin(), fields.end(), [](const FieldLayout& field) { return !field.extension; });
  std::stable_sort(fields.begin(), first_extension,
                   [](const FieldLayout& first, const FieldLayout& second) {
                     return first.element_size_bytes > second.element_size_bytes;
                   });
  MessageLayout layout;
  std::size_t offset = 0;
  for (FieldLayout& field : fields) {
    if (field.extension && layout.base_size_bytes == 0) layout.base_size_bytes = offset;
    field.offset_bytes = offset;
    offset += field.element_size_bytes * field.count;
  }
  if (layout.base_size_bytes == 0) layout.base_size_bytes = offset;
  layout.size_bytes = offset;
  layout.fields = std::move(fields);
  return layout;
}

template <typename Message>
const MessageLayout& layout_for() {
  static const MessageLayout layout = [] {
    LayoutCollector collector;
    const Message prototype{};
    Definition<Message>::fields(prototype, collector);
    return layout_from(std::move(collector.fields));
  }();
  return layout;
}

// Offsets by definition index, so the encoder and decoder can walk the definition's order.
std::vector<std::size_t> offsets_by_definition(const MessageLayout& layout) {
  std::vector<std::size_t> offsets(layout.fields.size());
  for (const FieldLayout& field : layout.fields)
    offsets[field.definition_index] = field.offset_bytes;
  return offsets;
}

template <typename Message>
const std::vector<std::size_t>& offsets_for() {
  static const std::vector<std::size_t> offsets = offsets_by_definition(layout_for<Message>());
  return offsets;
}

template <typename T>
auto bits_of(T value) {
  if constexpr (std::is_same_v<T, float>) {
    return std::bit_cast<std::uint32_t>(value);
  } else if constexpr (std::is_same_v<T, double>) {
    return std::bit_cast<std::uint64_t>(value);
  } else {
    return static_cast<std::make_unsigned_t<T>>(value);
  }
}

template <typename T>
void put_little_endian(std::uint8_t* at, T value) {
  auto bits = bits_of(value);
  for (std::size_t i = 0; i < sizeof(T); ++i) at[i] = static_cast<std::uint8_t>(bits >> (8 * i));
}

template <typename T>
T get_little_endian(const std::uint8_t* at) {
  using Bits = decltype(bits_of(T{}));
  Bits bits = 0;
  for (std::size_t i = 0; i < sizeof(T); ++i)
    bits = static_cast<Bits>(bits | Bits{at[i]} << (8 * i));
  if constexpr (std::is_floating_point_v<T>) {
    return std::bit_cast<T>(bits);
  } else {
    return static_cast<T>(bits);
  }
}

class Encoder {
 public:
  Encoder(const std::vector<std::size_t>& offsets, std::vector<std::uint8_t>& payload)
      : offsets_(offsets), payload_(payload) {}
  template <typename T>
  void field(const char*, const T& value) {
    put_little_endian(next(), value);
  }
  template <typename T, std::size_t N>
  void array(const char*, const std::array<T, N>& values) {
    std::uint8_t* at = next();
    for (std::size_t i = 0; i < N; ++i) put_little_endian(at + i * sizeof(T), values[i]);
  }
  // MAVLink's char arrays: NUL-terminated unless the text fills the array (then it has no NUL).
  void text(const char*, const std::string& value, std::size_t size_bytes) {
    std::memcpy(next(), value.data(), std::min(value.size(), size_bytes));
  }
  void extensions() {}

 private:
  std::uint8_t* next() { return payload_.data() + offsets_[index_++]; }
  const std::vector<std::size_t>& offsets_;
  std::vector<std::uint8_t>& payload_;
  std::size_t index_ = 0;
};

class Decoder {
 public:
  Decoder(const std::vector<std::size_t>& offsets, const std::vector<std::uint8_t>& payload)
      : offsets_(offsets), payload_(payload) {}
  template <typename T>
  void field(const char*, T& value) {
    value = get_little_endian<T>(next());
  }
  template <typename T, std::size_t N>
  void array(const char*, std::array<T, N>& values) {
    const std::uint8_t* at = next();
    for (std::size_t i = 0; i < N; ++i) values[i] = get_little_endian<T>(at + i * sizeof(T));
  }
  void text(const char*, std::string& value, std::size_t size_bytes) {
    const auto* at = reinterpret_cast<const char*>(next());
    value.assign(at, std::find(at, at + size_bytes, '\0'));
  }
  void extensions() {}

 private:
  const std::uint8_t* next() { return payload_.data() + offsets_[index_++]; }
  const std::vector<std::size_t>& offsets_;
  const std::vector<std::uint8_t>& payload_;
  std::size_t index_ = 0;
};

template <typename Message>
std::vector<std::uint8_t> encode(const Message& message) {
  std::vector<std::uint8_t> payload(layout_for<Message>().size_bytes, 0);
  Encoder encoder(offsets_for<Message>(), payload);
  Definition<Message>::fields(message, encoder);
  return payload;
}

// `payload` is already zero-extended to the message's size.
template <typename Message>
Message decode(const std::vector<std::uint8_t>& payload) {
  Message message{};
  Decoder decoder(offsets_for<Message>(), payload);
  Definition<Message>::fields(message, decoder);
  return message;
}

// The alternative of Message with id `id` (index I onwards), decoded from `payload`.
template <std::size_t I = 0>
std::optional<Message> decode_alternative(std::uint32_t id,
                                          const std::vector<std::uint8_t>& payload) {
  if constexpr (I == std::variant_size_v<Message>) {
    return std::nullopt;
  } else {
    using Alternative = std::variant_alternative_t<I, Message>;
    if (Definition<Alternative>::id == id) return Message{decode<Alternative>(payload)};
    return decode_alternative<I + 1>(id, payload);
  }
}

template <std::size_t I = 0>
const MessageLayout* layout_of_alternative(std::uint32_t id) {
  if constexpr (I == std::variant_size_v<Message>) {
    return nullptr;
  } else {
    using Alternative = std::variant_alternative_t<I, Message>;
    if (Definition<Alternative>::id == id) return &layout_for<Alternative>();
    return layout_of_alternative<I + 1>(id);
  }
}

}  // namespace

std::span<const MessageInfo> common_messages() { return kCommonMessages; }

const MessageInfo* find_message(std::uint32_t id) { return common_message(id); }

bool decodes(std::uint32_t id) {
  return std::any_of(kDecodedMessages.begin(), kDecodedMessages.end(),
                     [id](const MessageInfo* info) { return info->id == id; });
}

const MessageInfo& info_of(const Message& message) { return *kDecodedMessages[message.index()]; }

std::vector<std::uint8_t> encode_payload(const Message& message) {
  return std::visit([](const auto& alternative) { return encode(alternative); }, message);
}

std::optional<Message> decode_payload(std::uint32_t id, std::span<const std::uint8_t> payload) {
  if (!decodes(id)) return std::nullopt;
  const MessageInfo& info = *find_message(id);
  // Shorter: the missing bytes read as zero. Longer: the bytes past aloft's definition are
  // extension fields newer than it, which MAVLink 2 says a receiver ignores.
  std::vector<std::uint8_t> extended(info.size_bytes, 0);
  std::copy_n(payload.begin(), std::min(payload.size(), extended.size()), extended.begin());
  return decode_alternative(id, extended);
}

const MessageLayout* layout_of(std::uint32_t id) { return layout_of_alternative(id); }

std::uint8_t crc_extra_of(const std::string& message_name, const MessageLayout& layout) {
  const auto add_text = [](std::uint16_t checksum, const std::string& text) {
    return checksum_of(std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()),
                       checksum);
  };
  std::uint16_t checksum = add_text(kChecksumSeed, message_name + " ");
  for (const FieldLayout& field : layout.fields) {
    if (field.extension) continue;
    checksum = add_text(checksum, field.type + " " + field.name + " ");
    if (field.array) checksum = checksum_add(checksum, static_cast<std::uint8_t>(field.count));
  }
  return static_cast<std::uint8_t>((checksum & 0xFF) ^ (checksum >> 8));
}

}  // namespace aloft::mavlink
