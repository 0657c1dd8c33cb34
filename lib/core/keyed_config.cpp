// The machinery of a configuration of named keys (keyed_config.hpp): the value readings, the YAML
// walk over a KeyIndex and the `--set` overrides.
#include "aloft/core/keyed_config.hpp"

#include "aloft/core/yaml_reading.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <map>

namespace aloft::keyed_config {
namespace {

using yaml_reading::line_of;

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

// Every dotted tail of every candidate ("a.b.c" → "a.b.c", "b.c", "c"), for suggestions.
std::vector<std::string> tails(const std::vector<std::string>& candidates) {
  std::vector<std::string> out;
  for (const std::string& candidate : candidates) {
    for (std::size_t start = 0;;) {
      out.push_back(candidate.substr(start));
      const std::size_t dot = candidate.find('.', start);
      if (dot == std::string::npos) break;
      start = dot + 1;
    }
  }
  return out;
}

// Reads one YAML text into a config through `set`, collecting every problem.
class Reader {
 public:
  using SetValue = std::function<Reason(std::size_t, const ScalarText&)>;

  Reader(const KeyIndex& keys, const std::vector<std::string>& types, std::string file,
         std::string_view top_level_groups, const SetValue& set)
      : keys_(keys),
        types_(types),
        file_(std::move(file)),
        top_level_groups_(top_level_groups),
        set_(set) {}

  std::vector<Problem> read(const std::string& text,
                            const std::function<std::vector<KeyReason>()>& relations) {
    try {
      read_text(text);
    } catch (const std::exception& exception) {
      // yaml-cpp throws only while parsing, caught in read_text; this net is for bad_alloc and
      // the unforeseen, so that a bad file never takes a program down.
      error(0, "", std::string("internal error while reading: ") + exception.what());
    }
    if (problems_.empty()) {
      for (const KeyReason& broken : relations()) {
        const auto line = key_lines_.find(broken.key_path);
        error(line != key_lines_.end() ? line->second : 0, broken.key_path, broken.reason);
      }
    }
    std::stable_sort(problems_.begin(), problems_.end(),
                     [](const Problem& a, const Problem& b) { return a.line < b.line; });
    return std::move(problems_);
  }

 private:
  void error(int line, const std::string& path, const std::string& reason) {
    problems_.push_back({file_, line, printable(path), printable(reason)});
  }

  void read_text(const std::string& text) {
    YAML::Node root;
    try {
      // Two documents at most are looked for: yaml-cpp 0.7 can start endless empty documents at
      // a stray ',' (its issue 1040), and either way the second is the one to report.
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
    if (root.IsNull()) return;  // empty, or comments only: every key keeps its value
    if (!root.IsMap()) {
      error(line_of(root), "", "the top level must be a map of groups (" + top_level_groups_ + ")");
      return;
    }
    read_group(root, "", line_of(root));
  }

  // A map of the group at `group` ("" is the top level): each entry a key of the table or a
  // subgroup.
  void read_group(const YAML::Node& map, const std::string& group, int line) {
    if (!map.IsMap()) {
      error(line, group,
            "expected a map of keys (" + listed(keys_.children_of(group)) + "), got " +
                describe(map));
      return;
    }
    std::map<std::string, int> seen;  // name → its line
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
      if (const std::optional<std::size_t> index = keys_.index_of(path)) {
        key_lines_[path] = key_line;
        read_value(*index, path, value, value_line);
      } else if (keys_.is_group(path)) {
        read_group(value, path, value_line);
      } else {
        error(key_line, path, unknown_reason(name, group));
      }
    }
  }

  void read_value(std::size_t index, const std::string& path, const YAML::Node& value, int line) {
    if (value.IsNull()) {
      error(line, path, "has no value; leave the key out to keep its default");
      return;
    }
    if (!value.IsScalar()) {
      error(line, path, "expected " + article(types_[index]) + ", got " + describe(value));
      return;
    }
    const ScalarText text{value.Scalar(), !yaml_reading::is_quoted(value)};
    if (Reason reason = set_(index, text)) error(line, path, *reason);
  }

  std::string unknown_reason(const std::string& name, const std::string& group) const {
    std::string reason = "unknown key '" + name + "'";
    if (const auto near = yaml_reading::nearest_key(name, keys_.children_of(group)))
      return reason + " (did you mean '" + *near + "'?)";
    // A key written in the wrong group: name where it belongs.
    for (const std::string& path : keys_.paths()) {
      const std::size_t dot = path.find_last_of('.');
      if (path.substr(dot + 1) == name)
        return reason + " in " + (group.empty() ? "the top level" : "'" + group + "'") +
               " (did you mean '" + path + "'?)";
    }
    return reason + "; known here: " + listed(keys_.children_of(group));
  }

  const KeyIndex& keys_;
  const std::vector<std::string>& types_;
  std::string file_;
  std::string top_level_groups_;
  const SetValue& set_;
  std::vector<Problem> problems_;
  std::map<std::string, int> key_lines_;  // key path → its line, for the relations
};

}  // namespace

// ---- text for messages ----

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

// ---- constraints and values ----

std::string Range::text() const {
  std::string out;
  if (low) out = (low->inclusive ? ">= " : "> ") + real_text(low->value);
  if (high)
    out += (out.empty() ? "" : " and ") + std::string(high->inclusive ? "<= " : "< ") +
           real_text(high->value);
  return out;
}

bool Range::contains(double x) const {
  if (low && (low->inclusive ? x < low->value : x <= low->value)) return false;
  if (high && (high->inclusive ? x > high->value : x >= high->value)) return false;
  return true;
}

Range above_to(double low, double high) { return {Bound{low, false}, Bound{high, true}}; }
Range between(double low, double high) { return {Bound{low, true}, Bound{high, true}}; }

Reason check_real(double value, const Range& range) {
  if (!std::isfinite(value)) return "must be finite, got " + real_text(value);
  if (!range.contains(value)) return "must be " + range.text() + ", got " + real_text(value);
  return std::nullopt;
}

Reason check_token(std::string_view text, bool may_be_empty) {
  if (text.empty() && !may_be_empty) return std::string("must not be empty");
  for (const char c : text) {
    if (c <= 0x20 || c >= 0x7f) return "must be printable ASCII without spaces, got " + quote(text);
  }
  return std::nullopt;
}

// A YAML core-schema float or int: [+-] digits [. digits] [e [+-] digits], or .inf / .nan.
// Anything else (hex, "1_000", "inf", "+-1") is not a number here; a number beyond a double is
// reported as such rather than read as infinity.
Reason read_real(const ScalarText& value, const Range& range, double& out) {
  if (!value.plain) return "expected a number, got " + got(value);
  const auto number = yaml_reading::parse_real(value.text, yaml_reading::SignRule::plus_or_minus);
  if (!number) return "expected a number, got " + got(value);
  if (number->out_of_range) return "out of the range of a double, got " + quote(value.text);
  if (Reason bad = check_real(number->value, range)) return bad;
  out = number->value;
  return std::nullopt;
}

// A '+' is skipped first (so "+-3" reads as -3, as it always has).
Reason read_integer(const ScalarText& value, std::int64_t low, std::int64_t high,
                    std::int64_t& out) {
  const auto number = value.plain ? yaml_reading::parse_integer<std::int64_t>(
                                        value.text, yaml_reading::SignRule::plus_then_minus)
                                  : std::nullopt;
  if (!number) return "expected an integer, got " + got(value);
  if (*number < low || *number > high)
    return "must be " + std::to_string(low) + " to " + std::to_string(high) + ", got " +
           std::to_string(*number);
  out = *number;
  return std::nullopt;
}

Reason read_boolean(const ScalarText& value, bool& out) {
  const std::string_view t = value.text;
  if (value.plain && (t == "true" || t == "True" || t == "TRUE"))
    out = true;
  else if (value.plain && (t == "false" || t == "False" || t == "FALSE"))
    out = false;
  else
    return "expected true or false, got " + got(value);
  return std::nullopt;
}

std::string bar_listed(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& name : names) out += (out.empty() ? "" : " | ") + name;
  return out;
}

std::optional<std::string> resolve_key(std::string_view name,
                                       const std::vector<std::string>& candidates,
                                       std::string& reason) {
  std::vector<std::string> matches;
  for (const std::string& candidate : candidates) {
    if (candidate == name) return candidate;  // a full path is never ambiguous
    if (candidate.size() > name.size() && candidate.ends_with(name) &&
        candidate[candidate.size() - name.size() - 1] == '.')
      matches.push_back(candidate);
  }
  if (matches.size() == 1) return matches.front();
  if (matches.size() > 1) {
    reason = "ambiguous key '" + std::string(name) + "': give one of ";
    for (std::size_t i = 0; i < matches.size(); ++i) reason += (i ? ", " : "") + matches[i];
    return std::nullopt;
  }
  reason = "unknown key '" + std::string(name) + "'";
  if (const auto near = yaml_reading::nearest_key(name, tails(candidates)))
    reason += " (did you mean '" + *near + "'?)";
  return std::nullopt;
}

// ---- the keys ----

std::optional<std::size_t> KeyIndex::index_of(std::string_view path) const {
  for (std::size_t i = 0; i < paths_.size(); ++i)
    if (paths_[i] == path) return i;
  return std::nullopt;
}

std::vector<std::string> KeyIndex::children_of(std::string_view group) const {
  std::vector<std::string> names;
  const std::string prefix = group.empty() ? "" : std::string(group) + ".";
  for (const std::string& path : paths_) {
    if (path.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = path.substr(prefix.size());
    const std::string name = rest.substr(0, rest.find('.'));
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  }
  return names;
}

bool KeyIndex::is_group(std::string_view path) const {
  const std::string prefix = std::string(path) + ".";
  return std::any_of(paths_.begin(), paths_.end(), [&](const std::string& key) {
    return key.compare(0, prefix.size(), prefix) == 0;
  });
}

void KeyIndex::add_path(std::string path, std::string type) {
  paths_.push_back(std::move(path));
  types_.push_back(std::move(type));
}

std::vector<Problem> KeyIndex::read_yaml(const std::string& text, const std::string& file,
                                         const SetValue& set,
                                         const BrokenRelations& relations) const {
  return Reader(*this, types_, file, top_level_groups_, set).read(text, relations);
}

std::vector<Problem> KeyIndex::read_yaml_file(const std::string& path, const SetValue& set,
                                              const BrokenRelations& relations) const {
  yaml_reading::FileText file = yaml_reading::read_capped_file(path, "a config file");
  if (!file.problem.empty()) return {{printable(path), 0, "", std::move(file.problem)}};
  return read_yaml(file.text, path, set, relations);
}

std::vector<Problem> KeyIndex::read_overrides(const std::vector<std::string>& overrides,
                                              const SetValue& set,
                                              const BrokenRelations& relations) const {
  std::vector<Problem> problems;
  for (const std::string& item : overrides) {
    const std::string where = printable("--set " + item);
    const std::size_t equals = item.find('=');
    if (equals == std::string::npos || equals == 0) {
      problems.push_back({where, 0, "", "expected KEY=VALUE"});
      continue;
    }
    const std::string name = item.substr(0, equals);
    std::string reason;
    const auto path = resolve_key(name, paths_, reason);
    if (!path) {
      // A group is not a key; say which keys it has.
      if (is_group(name) || std::any_of(paths_.begin(), paths_.end(), [&](const std::string& p) {
            return p.find("." + name + ".") != std::string::npos;
          }))
        reason = "'" + name + "' is a group of keys, not a key; give one of its keys";
      problems.push_back({where, 0, "", printable(reason)});
      continue;
    }
    const std::size_t index = *index_of(*path);
    if (Reason bad = set(index, ScalarText{std::string_view(item).substr(equals + 1), true}))
      problems.push_back({where, 0, *path, printable(*bad)});
  }
  if (problems.empty()) {
    for (const KeyReason& broken : relations())
      problems.push_back({"--set", 0, broken.key_path, printable(broken.reason)});
  }
  return problems;
}

}  // namespace aloft::keyed_config
