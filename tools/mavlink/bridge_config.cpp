// The bridge's keys in one table (key_table): each names its path, type, constraint and field
// once, and the reader, the overrides and the listing are walks of it.
#include "bridge_config.hpp"

#include "aloft/config/config.hpp"
#include "aloft/core/yaml_reading.hpp"
#include "aloft/world/limits.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <utility>

namespace aloft::mavlink_bridge {
namespace {

using yaml_reading::line_of;
using Reason = std::optional<std::string>;  // set: what is wrong

struct ScalarText {
  std::string_view text;
  bool plain = true;  // false: a quoted YAML scalar, which is a string and never a number
};

struct KeySpec {
  std::string path;
  std::string type;
  std::string constraint;
  std::function<Reason(BridgeConfig&, const ScalarText&)> set;
  std::function<std::string(const BridgeConfig&)> get;
};

std::string quote(std::string_view text) {
  return yaml_reading::quoted(text, yaml_reading::Excerpt::first_40);
}

std::string got(const ScalarText& value) {
  return std::string(value.plain ? "" : "the string ") + quote(value.text);
}

std::string printable(std::string_view text) {
  return yaml_reading::printable(text, yaml_reading::NonAscii::escape);
}

std::string real_text(double value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  char buffer[64];
  const auto [end, status] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, status == std::errc() ? end : buffer);
}

// A closed or half-open range of numbers, for a key's constraint.
struct Range {
  double low = 0.0;
  bool low_inclusive = true;
  double high = 0.0;
  std::string text() const {
    return (low_inclusive ? ">= " : "> ") + real_text(low) + " and <= " + real_text(high);
  }
  bool contains(double x) const { return (low_inclusive ? x >= low : x > low) && x <= high; }
};
Range above_to(double low, double high) { return {low, false, high}; }
Range between(double low, double high) { return {low, true, high}; }

template <typename Access>
KeySpec real_key(std::string path, Access access, Range range) {
  KeySpec key{std::move(path), "number", range.text(), {}, {}};
  key.set = [access, range](BridgeConfig& config, const ScalarText& value) -> Reason {
    if (!value.plain) return "expected a number, got " + got(value);
    const auto number = yaml_reading::parse_real(value.text, yaml_reading::SignRule::plus_or_minus);
    if (!number) return "expected a number, got " + got(value);
    if (number->out_of_range) return "out of the range of a double, got " + quote(value.text);
    if (!std::isfinite(number->value)) return "must be finite, got " + real_text(number->value);
    if (!range.contains(number->value))
      return "must be " + range.text() + ", got " + real_text(number->value);
    access(config) = number->value;
    return std::nullopt;
  };
  key.get = [access](const BridgeConfig& config) { return real_text(access(config)); };
  return key;
}

template <typename Access>
KeySpec integer_key(std::string path, Access access, std::int64_t low, std::int64_t high) {
  const std::string constraint = std::to_string(low) + " to " + std::to_string(high);
  KeySpec key{std::move(path), "integer", constraint, {}, {}};
  key.set = [access, low, high, constraint](BridgeConfig& config,
                                            const ScalarText& value) -> Reason {
    const auto number = value.plain ? yaml_reading::parse_integer<std::int64_t>(
                                          value.text, yaml_reading::SignRule::plus_then_minus)
                                    : std::nullopt;
    if (!number) return "expected an integer, got " + got(value);
    if (*number < low || *number > high)
      return "must be " + constraint + ", got " + std::to_string(*number);
    access(config) = static_cast<int>(*number);
    return std::nullopt;
  };
  key.get = [access](const BridgeConfig& config) { return std::to_string(access(config)); };
  return key;
}

template <typename Access>
KeySpec bool_key(std::string path, Access access) {
  KeySpec key{std::move(path), "boolean", "", {}, {}};
  key.set = [access](BridgeConfig& config, const ScalarText& value) -> Reason {
    const std::string_view t = value.text;
    if (value.plain && (t == "true" || t == "True" || t == "TRUE"))
      access(config) = true;
    else if (value.plain && (t == "false" || t == "False" || t == "FALSE"))
      access(config) = false;
    else
      return "expected true or false, got " + got(value);
    return std::nullopt;
  };
  key.get = [access](const BridgeConfig& config) {
    return std::string(access(config) ? "true" : "false");
  };
  return key;
}

template <typename Enum, typename Access>
KeySpec choice_key(std::string path, Access access,
                   std::vector<std::pair<Enum, std::string>> names) {
  std::string listed;
  for (const auto& [value, name] : names) listed += (listed.empty() ? "" : " | ") + name;
  KeySpec key{std::move(path), listed, "", {}, {}};
  key.set = [access, names, listed](BridgeConfig& config, const ScalarText& value) -> Reason {
    for (const auto& [choice, name] : names) {
      if (value.plain && value.text == name) {
        access(config) = choice;
        return std::nullopt;
      }
    }
    return "expected one of " + listed + ", got " + got(value);
  };
  key.get = [access, names](const BridgeConfig& config) {
    for (const auto& [choice, name] : names)
      if (access(config) == choice) return name;
    return std::string("?");
  };
  return key;
}

// The link spec: printable ASCII without spaces, of a form open_link knows.
KeySpec link_key(std::string path) {
  KeySpec key{
      std::move(path), "string", "udp:HOST:PORT | udpout:HOST:PORT | serial:DEVICE[:BAUD]", {}, {}};
  key.set = [](BridgeConfig& config, const ScalarText& value) -> Reason {
    const std::string spec(value.text);
    if (std::string why = link_spec_problem(spec); !why.empty()) return why;
    config.mavlink.link = spec;
    return std::nullopt;
  };
  key.get = [](const BridgeConfig& config) { return config.mavlink.link; };
  return key;
}

// Limits far beyond any useful value (docs/limits.md's spirit): a typo or a hostile --set must
// not make the bridge spin (a rate of 1e9) or wait for ever.
constexpr double kMaxRate_hz = 100.0;
constexpr double kMaxPeriod_s = 3600.0;
constexpr double kMaxAltitude_m = 1e4;
constexpr double kMaxDistance_m = limits::kMaxWorldSpan_m;
constexpr double kMaxCoordinate_m = limits::kMaxCoordinate_m;

std::vector<KeySpec> build_key_table() {
  std::vector<KeySpec> keys;
#define ALOFT_FIELD(expr) \
  [](auto& c) -> auto& { return c.expr; }
  keys.push_back(link_key("mavlink.link"));
  keys.push_back(integer_key("mavlink.system_id", ALOFT_FIELD(mavlink.system_id), 1, 255));
  keys.push_back(integer_key("mavlink.component_id", ALOFT_FIELD(mavlink.component_id), 1, 255));
  keys.push_back(integer_key("mavlink.target_system", ALOFT_FIELD(mavlink.target_system), 1, 255));
  keys.push_back(
      integer_key("mavlink.target_component", ALOFT_FIELD(mavlink.target_component), 0, 255));
  keys.push_back(real_key("mavlink.heartbeat_rate_hz", ALOFT_FIELD(mavlink.heartbeat_rate_hz),
                          between(0.1, kMaxRate_hz)));
  keys.push_back(
      choice_key<Autopilot>("vehicle.autopilot", ALOFT_FIELD(vehicle.autopilot),
                            {{Autopilot::px4, "px4"}, {Autopilot::ardupilot, "ardupilot"}}));
  keys.push_back(real_key("vehicle.setpoint_rate_hz", ALOFT_FIELD(vehicle.setpoint_rate_hz),
                          between(2.0, kMaxRate_hz)));
  keys.push_back(real_key("vehicle.altitude_m", ALOFT_FIELD(vehicle.altitude_m),
                          above_to(0.0, kMaxAltitude_m)));
  keys.push_back(real_key("vehicle.acceptance_radius_m", ALOFT_FIELD(vehicle.acceptance_radius_m),
                          above_to(0.0, kMaxDistance_m)));
  keys.push_back(bool_key("vehicle.request_offboard", ALOFT_FIELD(vehicle.request_offboard)));
  keys.push_back(bool_key("vehicle.arm", ALOFT_FIELD(vehicle.arm)));
  keys.push_back(real_key("vehicle.stream_before_offboard_s",
                          ALOFT_FIELD(vehicle.stream_before_offboard_s), between(0.0, 60.0)));
  keys.push_back(real_key("vehicle.command_timeout_s", ALOFT_FIELD(vehicle.command_timeout_s),
                          above_to(0.0, kMaxPeriod_s)));
  keys.push_back(real_key("vehicle.handback_after_s", ALOFT_FIELD(vehicle.handback_after_s),
                          above_to(0.0, kMaxPeriod_s)));
  keys.push_back(real_key("vehicle.telemetry_timeout_s", ALOFT_FIELD(vehicle.telemetry_timeout_s),
                          above_to(0.0, kMaxPeriod_s)));
  keys.push_back(bool_key("vehicle.handback_on_exit", ALOFT_FIELD(vehicle.handback_on_exit)));
  keys.push_back(
      choice_key<FrameOrigin>("frame.origin", ALOFT_FIELD(frame.origin),
                              {{FrameOrigin::home, "home"}, {FrameOrigin::local, "local"}}));
  keys.push_back(real_key(
      "frame.local_origin_x_m", [](auto& c) -> auto& { return c.frame.local_origin.x(); },
      between(-kMaxCoordinate_m, kMaxCoordinate_m)));
  keys.push_back(real_key(
      "frame.local_origin_y_m", [](auto& c) -> auto& { return c.frame.local_origin.y(); },
      between(-kMaxCoordinate_m, kMaxCoordinate_m)));
  keys.push_back(real_key("frame.x_axis_bearing_deg", ALOFT_FIELD(frame.x_axis_bearing_deg),
                          between(-360.0, 360.0)));
#undef ALOFT_FIELD
  return keys;
}

const std::vector<KeySpec>& key_table() {
  static const std::vector<KeySpec> table = build_key_table();
  return table;
}

const KeySpec* find_key(std::string_view path) {
  for (const KeySpec& key : key_table())
    if (key.path == path) return &key;
  return nullptr;
}

std::vector<std::string> key_paths() {
  std::vector<std::string> paths;
  for (const KeySpec& key : key_table()) paths.push_back(key.path);
  return paths;
}

// The immediate children of a group ("" is the top level), in table order.
std::vector<std::string> children_of(std::string_view group) {
  std::vector<std::string> names;
  const std::string prefix = group.empty() ? "" : std::string(group) + ".";
  for (const KeySpec& key : key_table()) {
    if (key.path.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = key.path.substr(prefix.size());
    const std::string name = rest.substr(0, rest.find('.'));
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  }
  return names;
}

bool is_group(std::string_view path) {
  const std::string prefix = std::string(path) + ".";
  return std::any_of(key_table().begin(), key_table().end(), [&](const KeySpec& key) {
    return key.path.compare(0, prefix.size(), prefix) == 0;
  });
}

std::string listed(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& name : names) out += (out.empty() ? "" : ", ") + name;
  return out;
}

std::string article(const std::string& type) {
  if (type == "integer") return "an integer";
  if (type == "number" || type == "boolean" || type == "string") return "a " + type;
  return "one of " + type;
}

std::string describe(const YAML::Node& node) {
  return yaml_reading::describe(node, yaml_reading::Excerpt::first_40);
}

// What relates two keys: the bridge holds after command_timeout_s and hands back after
// handback_after_s, so the hand-back cannot come first.
Reason relation_problem(const BridgeConfig& config) {
  if (config.vehicle.handback_after_s < config.vehicle.command_timeout_s)
    return "must be >= vehicle.command_timeout_s (" + real_text(config.vehicle.command_timeout_s) +
           "), got " + real_text(config.vehicle.handback_after_s);
  return std::nullopt;
}

class ConfigReader {
 public:
  ConfigReader(std::string file, const BridgeConfig& base)
      : file_(std::move(file)), config_(base) {}

  BridgeConfigResult read(const std::string& text) {
    try {
      read_text(text);
    } catch (const std::exception& exception) {
      error(0, "", std::string("internal error while reading: ") + exception.what());
    }
    if (errors_.empty()) {
      if (Reason bad = relation_problem(config_)) {
        const auto line = lines_.find("vehicle.handback_after_s");
        error(line != lines_.end() ? line->second : 0, "vehicle.handback_after_s", *bad);
      }
    }
    std::stable_sort(
        errors_.begin(), errors_.end(),
        [](const BridgeConfigError& a, const BridgeConfigError& b) { return a.line < b.line; });
    BridgeConfigResult result;
    result.errors = std::move(errors_);
    if (result.errors.empty()) result.config = config_;
    return result;
  }

 private:
  void error(int line, const std::string& path, const std::string& reason) {
    errors_.push_back({file_, line, printable(path), printable(reason)});
  }

  void read_text(const std::string& text) {
    YAML::Node root;
    try {
      // yaml-cpp 0.7 can start endless empty documents at a stray ',' (its issue 1040): two at
      // most are looked for.
      if (const int line = yaml_reading::scan_documents(text, 2).second_line()) {
        error(line, "",
              "a config file holds one YAML document, and a second starts here (or a ',' "
              "outside [ ] or { } stops the parser)");
        return;
      }
      root = YAML::Load(text);
    } catch (const YAML::DeepRecursion& exception) {
      error(line_of(exception.mark), "", "invalid YAML: nested too deeply");
      return;
    } catch (const YAML::Exception& exception) {
      error(line_of(exception.mark), "", "invalid YAML: " + exception.msg);
      return;
    }
    if (root.IsNull()) return;
    if (!root.IsMap()) {
      error(line_of(root), "",
            "the top level must be a map of groups (mavlink:, vehicle:, frame:)");
      return;
    }
    read_group(root, "", line_of(root));
  }

  void read_group(const YAML::Node& map, const std::string& group, int line) {
    if (!map.IsMap()) {
      error(line, group,
            "expected a map of keys (" + listed(children_of(group)) + "), got " + describe(map));
      return;
    }
    std::map<std::string, int> seen;
    for (auto it = map.begin(); it != map.end(); ++it) {
      const YAML::Node key = it->first;
      const YAML::Node value = it->second;
      const int key_line = line_of(key) > 0 ? line_of(key) : line;
      if (!key.IsScalar()) {
        error(key_line, group, "a key must be a plain name, got " + describe(key));
        continue;
      }
      const std::string name = key.Scalar();
      const std::string path = yaml_reading::child_path(group, name);
      if (const auto first = seen.find(name); first != seen.end()) {
        error(key_line, path,
              "duplicate key '" + name + "' (first at line " + std::to_string(first->second) + ")");
        continue;
      }
      seen.emplace(name, key_line);
      const int value_line = value.IsNull() || line_of(value) == 0 ? key_line : line_of(value);
      if (const KeySpec* spec = find_key(path)) {
        lines_[path] = key_line;
        read_value(*spec, value, value_line);
      } else if (is_group(path)) {
        read_group(value, path, value_line);
      } else {
        error(key_line, path, unknown_reason(name, group));
      }
    }
  }

  void read_value(const KeySpec& spec, const YAML::Node& value, int line) {
    if (value.IsNull()) {
      error(line, spec.path, "has no value; leave the key out to keep its default");
      return;
    }
    if (!value.IsScalar()) {
      error(line, spec.path, "expected " + article(spec.type) + ", got " + describe(value));
      return;
    }
    const ScalarText text{value.Scalar(), !yaml_reading::is_quoted(value)};
    if (Reason reason = spec.set(config_, text)) error(line, spec.path, *reason);
  }

  static std::string unknown_reason(const std::string& name, const std::string& group) {
    std::string reason = "unknown key '" + name + "'";
    if (const auto near = yaml_reading::nearest_key(name, children_of(group)))
      return reason + " (did you mean '" + *near + "'?)";
    for (const KeySpec& key : key_table()) {
      const std::size_t dot = key.path.find_last_of('.');
      if (key.path.substr(dot + 1) == name)
        return reason + " in " + (group.empty() ? "the top level" : "'" + group + "'") +
               " (did you mean '" + key.path + "'?)";
    }
    return reason + "; known here: " + listed(children_of(group));
  }

  std::string file_;
  BridgeConfig config_;
  std::vector<BridgeConfigError> errors_;
  std::map<std::string, int> lines_;  // key path -> its line, for relations
};

}  // namespace

std::string BridgeConfigError::to_string() const {
  return yaml_reading::located_message(file, line, key_path, reason,
                                       yaml_reading::EmptyReason::separator_kept);
}

BridgeConfigResult parse_bridge_config(const std::string& yaml_text, const std::string& file_name,
                                       const BridgeConfig& base) {
  return ConfigReader(file_name, base).read(yaml_text);
}

BridgeConfigResult load_bridge_config_file(const std::string& path, const BridgeConfig& base) {
  yaml_reading::FileText file = yaml_reading::read_capped_file(path, "a config file");
  if (!file.problem.empty()) {
    BridgeConfigResult result;
    result.errors.push_back({printable(path), 0, "", std::move(file.problem)});
    return result;
  }
  return parse_bridge_config(file.text, path, base);
}

BridgeConfigResult apply_bridge_overrides(const BridgeConfig& base,
                                          const std::vector<std::string>& overrides) {
  BridgeConfigResult result;
  BridgeConfig config = base;
  const std::vector<std::string> paths = key_paths();
  for (const std::string& item : overrides) {
    const std::string where = printable("--set " + item);
    const std::size_t equals = item.find('=');
    if (equals == std::string::npos || equals == 0) {
      result.errors.push_back({where, 0, "", "expected KEY=VALUE"});
      continue;
    }
    const std::string name = item.substr(0, equals);
    std::string reason;
    const auto path = resolve_config_key(name, paths, reason);
    if (!path) {
      if (is_group(name))
        reason = "'" + name + "' is a group of keys, not a key; give one of its keys";
      result.errors.push_back({where, 0, "", printable(reason)});
      continue;
    }
    const KeySpec& spec = *find_key(*path);
    if (Reason bad = spec.set(config, ScalarText{std::string_view(item).substr(equals + 1), true}))
      result.errors.push_back({where, 0, spec.path, printable(*bad)});
  }
  if (result.errors.empty()) {
    if (Reason bad = relation_problem(config))
      result.errors.push_back({"--set", 0, "vehicle.handback_after_s", printable(*bad)});
  }
  if (result.errors.empty()) result.config = std::move(config);
  return result;
}

std::vector<BridgeConfigEntry> list_bridge_config(const BridgeConfig& config) {
  std::vector<BridgeConfigEntry> entries;
  for (const KeySpec& key : key_table()) entries.push_back({key.path, key.type, key.get(config)});
  return entries;
}

std::string link_spec_problem(const std::string& spec) {
  for (const char c : spec) {
    if (c <= 0x20 || c >= 0x7f)
      return "a link spec is printable ASCII without spaces, got " + quote(spec);
  }
  const std::size_t colon = spec.find(':');
  const std::string scheme = spec.substr(0, colon);
  const std::string rest = colon == std::string::npos ? "" : spec.substr(colon + 1);
  const auto number = [](std::string_view text, long low, long high) {
    long value = 0;
    const auto [end, status] = std::from_chars(text.data(), text.data() + text.size(), value);
    return status == std::errc() && end == text.data() + text.size() && value >= low &&
           value <= high;
  };
  if (scheme == "udp" || scheme == "udpout") {
    const std::size_t last = rest.rfind(':');
    if (last == std::string::npos || last == 0)
      return "expected " + scheme + ":HOST:PORT, got " + quote(spec);
    if (!number(std::string_view(rest).substr(last + 1), 1, 65535))
      return "the port of " + quote(spec) + " is not a number from 1 to 65535";
    return "";
  }
  if (scheme == "serial") {
    if (rest.empty() || rest.front() == ':')
      return "expected serial:DEVICE[:BAUD], got " + quote(spec);
    const std::size_t last = rest.rfind(':');
    if (last != std::string::npos &&
        !number(std::string_view(rest).substr(last + 1), 1, 100'000'000))
      return "the baud rate of " + quote(spec) + " is not a positive number";
    return "";
  }
  return "expected udp:HOST:PORT, udpout:HOST:PORT or serial:DEVICE[:BAUD], got " + quote(spec);
}

HandshakeSettings handshake_settings(const BridgeConfig& config) {
  HandshakeSettings settings;
  settings.autopilot = config.vehicle.autopilot;
  settings.target_system = static_cast<std::uint8_t>(config.mavlink.target_system);
  settings.target_component = static_cast<std::uint8_t>(config.mavlink.target_component);
  settings.request_offboard = config.vehicle.request_offboard;
  settings.arm = config.vehicle.arm;
  settings.stream_before_offboard_s = config.vehicle.stream_before_offboard_s;
  settings.command_timeout_s = config.vehicle.command_timeout_s;
  settings.handback_after_s = config.vehicle.handback_after_s;
  settings.telemetry_timeout_s = config.vehicle.telemetry_timeout_s;
  return settings;
}

FollowerSettings follower_settings(const BridgeConfig& config) {
  return FollowerSettings{config.vehicle.acceptance_radius_m, config.vehicle.command_timeout_s};
}

}  // namespace aloft::mavlink_bridge
