#include "message_codec.hpp"

#include "checksum.hpp"
#include "message_layout.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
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
  template <typename M, typename Visitor>
  static void fields(M& m, Visitor& v) {
    v.field("type", m.type);
    v.field("autopilot", m.autopilot);
    v.field("base_mode", m.base_mode);
    v.field("custom_mode", m.custom_mode);
    v.field("system_status", m.system_status);
    v.field("mavlink_version", m.mavlink_version);
  }
};

template <>
struct Definition<Attitude> {
  static constexpr std::uint32_t id = 30;
  template <typename M, typename Visitor>
  static void fields(M& m, Visitor& v) {
    v.field("time_boot_ms", m.time_boot_ms);
    v.field("roll", m.roll);
    v.field("pitch", m.pitch);
    v.field("yaw", m.yaw);
    v.field("rollspeed", m.rollspeed);
    v.field("pitchspeed", m.pitchspeed);
    v.field("yawspeed", m.yawspeed);
  }
};

template <>
struct Definition<LocalPositionNed> {
  static constexpr std::uint32_t id = 32;
  template <typename M, typename Visitor>
  static void fields(M& m, Visitor& v) {
    v.field("time_boot_ms", m.time_boot_ms);
    v.field("x", m.x);
    v.field("y", m.y);
    v.field("z", m.z);
    v.field("vx", m.vx);
    v.field("vy", m.vy);
    v.field("vz", m.vz);
  }
};

template <>
struct Definition<CommandLong> {
  static constexpr std::uint32_t id = 76;
  template <typename M, typename Visitor>
  static void fields(M& m, Visitor& v) {
    v.field("target_system", m.target_system);
    v.field("target_component", m.target_component);
    v.field("command", m.command);
    v.field("confirmation", m.confirmation);
    v.field("param1", m.param1);
    v.field("param2", m.param2);
    v.field("param3", m.param3);
    v.field("param4", m.param4);
    v.field("param5", m.param5);
    v.field("param6", m.param6);
    v.field("param7", m.param7);
  }
};

template <>
struct Definition<CommandAck> {
  static constexpr std::uint32_t id = 77;
  template <typename M, typename Visitor>
  static void fields(M& m, Visitor& v) {
    v.field("command", m.command);
    v.field("result", m.result);
    v.extensions();
    v.field("progress", m.progress);
    v.field("result_param2", m.result_param2);
    v.field("target_system", m.target_system);
    v.field("target_component", m.target_component);
  }
};

template <>
struct Definition<SetPositionTargetLocalNed> {
  static constexpr std::uint32_t id = 84;
  template <typename M, typename Visitor>
  static void fields(M& m, Visitor& v) {
    v.field("time_boot_ms", m.time_boot_ms);
    v.field("target_system", m.target_system);
    v.field("target_component", m.target_component);
    v.field("coordinate_frame", m.coordinate_frame);
    v.field("type_mask", m.type_mask);
    v.field("x", m.x);
    v.field("y", m.y);
    v.field("z", m.z);
    v.field("vx", m.vx);
    v.field("vy", m.vy);
    v.field("vz", m.vz);
    v.field("afx", m.afx);
    v.field("afy", m.afy);
    v.field("afz", m.afz);
    v.field("yaw", m.yaw);
    v.field("yaw_rate", m.yaw_rate);
  }
};

template <>
struct Definition<PositionTargetLocalNed> {
  static constexpr std::uint32_t id = 85;
  template <typename M, typename Visitor>
  static void fields(M& m, Visitor& v) {
    v.field("time_boot_ms", m.time_boot_ms);
    v.field("coordinate_frame", m.coordinate_frame);
    v.field("type_mask", m.type_mask);
    v.field("x", m.x);
    v.field("y", m.y);
    v.field("z", m.z);
    v.field("vx", m.vx);
    v.field("vy", m.vy);
    v.field("vz", m.vz);
    v.field("afx", m.afx);
    v.field("afy", m.afy);
    v.field("afz", m.afz);
    v.field("yaw", m.yaw);
    v.field("yaw_rate", m.yaw_rate);
  }
};

template <>
struct Definition<HomePosition> {
  static constexpr std::uint32_t id = 242;
  template <typename M, typename Visitor>
  static void fields(M& m, Visitor& v) {
    v.field("latitude", m.latitude);
    v.field("longitude", m.longitude);
    v.field("altitude", m.altitude);
    v.field("x", m.x);
    v.field("y", m.y);
    v.field("z", m.z);
    v.array("q", m.q);
    v.field("approach_x", m.approach_x);
    v.field("approach_y", m.approach_y);
    v.field("approach_z", m.approach_z);
    v.extensions();
    v.field("time_usec", m.time_usec);
  }
};

template <>
struct Definition<ExtendedSysState> {
  static constexpr std::uint32_t id = 245;
  template <typename M, typename Visitor>
  static void fields(M& m, Visitor& v) {
    v.field("vtol_state", m.vtol_state);
    v.field("landed_state", m.landed_state);
  }
};

constexpr std::size_t kStatusTextSize_bytes = 50;

template <>
struct Definition<StatusText> {
  static constexpr std::uint32_t id = 253;
  template <typename M, typename Visitor>
  static void fields(M& m, Visitor& v) {
    v.field("severity", m.severity);
    v.text("text", m.text, kStatusTextSize_bytes);
    v.extensions();
    v.field("id", m.id);
    v.field("chunk_seq", m.chunk_seq);
  }
};

// The table framing reads, in the order of Message's alternatives. CRC_EXTRA and the sizes are
// common.xml's (as mavgen and the mavlink-mappings package give them); the unit tests check them
// against what the definitions above compute.
constexpr std::array<MessageInfo, std::variant_size_v<Message>> kMessages = {{
    {0, "HEARTBEAT", 50, 9, 9},
    {30, "ATTITUDE", 39, 28, 28},
    {32, "LOCAL_POSITION_NED", 185, 28, 28},
    {76, "COMMAND_LONG", 152, 33, 33},
    {77, "COMMAND_ACK", 143, 3, 10},
    {84, "SET_POSITION_TARGET_LOCAL_NED", 143, 53, 53},
    {85, "POSITION_TARGET_LOCAL_NED", 140, 51, 51},
    {242, "HOME_POSITION", 104, 52, 60},
    {245, "EXTENDED_SYS_STATE", 130, 2, 2},
    {253, "STATUSTEXT", 83, 51, 54},
}};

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
      fields.begin(), fields.end(), [](const FieldLayout& f) { return !f.extension; });
  std::stable_sort(fields.begin(), first_extension, [](const FieldLayout& a, const FieldLayout& b) {
    return a.element_size_bytes > b.element_size_bytes;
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

// The table's order is the variant's: checked once, at compile time.
template <std::size_t... I>
constexpr bool table_follows_variant(std::index_sequence<I...>) {
  return ((kMessages[I].id == Definition<std::variant_alternative_t<I, Message>>::id) && ...);
}
static_assert(table_follows_variant(std::make_index_sequence<std::variant_size_v<Message>>{}),
              "kMessages lists the messages in the order of Message's alternatives");

}  // namespace

const MessageInfo* find_message(std::uint32_t id) {
  for (const MessageInfo& info : kMessages) {
    if (info.id == id) return &info;
  }
  return nullptr;
}

const MessageInfo& info_of(const Message& message) { return kMessages[message.index()]; }

std::vector<std::uint8_t> encode_payload(const Message& message) {
  return std::visit([](const auto& m) { return encode(m); }, message);
}

std::optional<Message> decode_payload(std::uint32_t id, std::span<const std::uint8_t> payload) {
  const MessageInfo* info = find_message(id);
  if (info == nullptr || payload.size() > info->size_bytes) return std::nullopt;
  std::vector<std::uint8_t> extended(info->size_bytes, 0);
  std::copy(payload.begin(), payload.end(), extended.begin());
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
