// The machinery of a configuration of named keys, shared by aloftd's (config/config.hpp) and
// aloft-mavlink's (tools/mavlink/bridge_config.hpp), so that their files and `--set` overrides
// read alike and their messages cannot drift apart: a table that names each key once with its
// type, its constraint and its field (KeyTable, built with the typed key builders real, integer,
// boolean, choice, named, token); the YAML reader over it (unknown keys with a "did you mean",
// duplicates, values of the wrong kind, every problem as `FILE:LINE: key.path: reason`); and the
// `--set KEY=VALUE` overrides, KEY a full path or an unambiguous dotted tail.
//
// Generic over the config struct, which it never names: core is below both configs
// (lib/layers.txt). A caller's result type is any struct with `std::optional<Config> config` and
// `errors`, a vector of aggregates {file, line, key_path, reason} (ConfigError, BridgeConfigError).
//
// A KeyTable is built once and then only read: any thread may read it and call its const members,
// which are pure functions of their arguments (load_file reads the one file it is given). yaml-cpp
// stays in keyed_config.cpp.
#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace aloft::keyed_config {

using Reason = std::optional<std::string>;  // set: what is wrong

// A value as the user wrote it. `plain` is false for a quoted YAML scalar, which is a string and
// never a number, boolean or name (the scenario files' rule too).
struct ScalarText {
  std::string_view text;
  bool plain = true;
};

// One problem, in the fields (and order) of the callers' error types.
struct Problem {
  std::string file;  // the file name, or `--set KEY=VALUE` for an override
  int line = 0;      // 1-based; 0 when there is none
  std::string key_path;
  std::string reason;
};

// ---- text for messages ----

// A value in quotes, its first 40 characters and "..." when longer.
std::string quote(std::string_view text);
// What was given, for "expected X, got Y": the quoted text, "the string '...'" when it was quoted.
std::string got(const ScalarText& value);
// Error text comes from files and command lines: control bytes and non-ASCII become \xNN so that
// a binary file cannot garble a terminal.
std::string printable(std::string_view text);
// Shortest text that reads back to the same double; .nan, .inf and -.inf as YAML spells them.
std::string real_text(double value);

// ---- constraints and values ----

struct Bound {
  double value;
  bool inclusive;
};
// The numbers a key takes: "> 0 and <= 3600", ">= 1", ...
struct Range {
  std::optional<Bound> low, high;
  std::string text() const;
  bool contains(double x) const;
};
Range above_to(double low, double high);  // (low, high]
Range between(double low, double high);   // [low, high]

// "must be finite, got .nan", "must be > 0 and <= 1, got 2", or nothing.
Reason check_real(double value, const Range& range);
// Channel names and URLs go into LCM and onto terminals: printable ASCII without spaces keeps both
// safe, and lets a YAML writer quote them by escaping only '"' and '\'.
Reason check_token(std::string_view text, bool may_be_empty);

// The readings of the typed keys: `out` is set only when nothing is wrong.
Reason read_real(const ScalarText& value, const Range& range, double& out);
Reason read_integer(const ScalarText& value, std::int64_t low, std::int64_t high,
                    std::int64_t& out);
Reason read_boolean(const ScalarText& value, bool& out);

// "a | b | c" of the names, for a key's type and its "expected one of" message.
std::string bar_listed(const std::vector<std::string>& names);

// Resolves a key as overrides do: `name` matches a candidate equal to it or ending in "." + name.
// Returns the one match; otherwise nothing, with `reason` saying why (unknown, with a suggestion
// within two edits; ambiguous, with the matches).
std::optional<std::string> resolve_key(std::string_view name,
                                       const std::vector<std::string>& candidates,
                                       std::string& reason);

// ---- the keys ----

template <typename Config>
struct KeySpec {
  std::string path;        // "group.key", "group.subgroup.key"
  std::string type;        // "number", "integer", "boolean", "string" or "a | b | c"
  std::string constraint;  // e.g. "> 0 and <= 1"; empty when any value of the type goes
  bool is_string = false;  // a writer of YAML quotes it
  // Reads `value` into the config; on a problem returns it and leaves the config as it was.
  std::function<Reason(Config&, const ScalarText&)> set;
  std::function<std::string(const Config&)> get;
  std::function<Reason(const Config&)> check;  // the constraint on the current value; may be empty
};

// A rule between keys, checked once every key has been read without a problem; its problem is
// reported on `key_path` (at that key's line in a file).
struct KeyReason {
  std::string key_path;
  std::string reason;
};

// The paths and types of a table and the walks that need nothing else: the YAML reader and the
// overrides, which reach a config only through the callbacks KeyTable gives them.
class KeyIndex {
 public:
  const std::vector<std::string>& paths() const { return paths_; }
  std::optional<std::size_t> index_of(std::string_view path) const;
  // The immediate children (keys or groups) of a group path ("" is the top level), in table order.
  std::vector<std::string> children_of(std::string_view group) const;
  bool is_group(std::string_view path) const;

 protected:
  // `top_level_groups` is what a top level that is not a map is told to be a map of, e.g.
  // "planner:, filter:, ...".
  explicit KeyIndex(std::string top_level_groups)
      : top_level_groups_(std::move(top_level_groups)) {}
  void add_path(std::string path, std::string type);

  using SetValue = std::function<Reason(std::size_t key, const ScalarText& value)>;
  using BrokenRelations = std::function<std::vector<KeyReason>()>;

  // Each returns every problem, in file order; `set` reads a value into the caller's config.
  std::vector<Problem> read_yaml(const std::string& text, const std::string& file,
                                 const SetValue& set, const BrokenRelations& relations) const;
  std::vector<Problem> read_yaml_file(const std::string& path, const SetValue& set,
                                      const BrokenRelations& relations) const;
  std::vector<Problem> read_overrides(const std::vector<std::string>& overrides,
                                      const SetValue& set, const BrokenRelations& relations) const;

 private:
  std::vector<std::string> paths_, types_;
  std::string top_level_groups_;
};

template <typename Enum>
using Names = std::vector<std::pair<Enum, std::string>>;

// The keys of a Config, in the order its listings and files show them. The builders take an
// `access`: a generic lambda giving the field of a (const or not) config.
template <typename Config>
class KeyTable : public KeyIndex {
 public:
  using Key = KeySpec<Config>;

  explicit KeyTable(std::string top_level_groups) : KeyIndex(std::move(top_level_groups)) {}

  const std::vector<Key>& keys() const { return keys_; }
  const Key* find(std::string_view path) const {
    const std::optional<std::size_t> index = index_of(path);
    return index ? &keys_[*index] : nullptr;
  }

  void add(Key key) {
    add_path(key.path, key.type);
    keys_.push_back(std::move(key));
  }
  void relate(std::string key_path, std::function<Reason(const Config&)> problem) {
    relations_.push_back({std::move(key_path), std::move(problem)});
  }

  template <typename Access>
  void real(std::string path, Access access, Range range) {
    Key key{std::move(path), "number", range.text(), false, {}, {}, {}};
    key.set = [access, range](Config& config, const ScalarText& value) -> Reason {
      double number = 0.0;
      if (Reason bad = read_real(value, range, number)) return bad;
      access(config) = number;
      return std::nullopt;
    };
    key.get = [access](const Config& config) { return real_text(access(config)); };
    key.check = [access, range](const Config& config) { return check_real(access(config), range); };
    add(std::move(key));
  }

  template <typename Access>
  void integer(std::string path, Access access, std::int64_t low, std::int64_t high) {
    const std::string constraint = std::to_string(low) + " to " + std::to_string(high);
    Key key{std::move(path), "integer", constraint, false, {}, {}, {}};
    key.set = [access, low, high](Config& config, const ScalarText& value) -> Reason {
      std::int64_t number = 0;
      if (Reason bad = read_integer(value, low, high, number)) return bad;
      using Field = std::remove_reference_t<decltype(access(config))>;
      access(config) = static_cast<Field>(number);
      return std::nullopt;
    };
    key.get = [access](const Config& config) { return std::to_string(access(config)); };
    key.check = [access, low, high](const Config& config) -> Reason {
      const auto value = access(config);
      // Compared without conversion, so a size_t beyond int64 is not wrapped into range.
      if (std::cmp_less(value, low) || std::cmp_greater(value, high))
        return "must be " + std::to_string(low) + " to " + std::to_string(high) + ", got " +
               std::to_string(value);
      return std::nullopt;
    };
    add(std::move(key));
  }

  template <typename Access>
  void boolean(std::string path, Access access) {
    Key key{std::move(path), "boolean", "", false, {}, {}, {}};
    key.set = [access](Config& config, const ScalarText& value) -> Reason {
      bool flag = false;
      if (Reason bad = read_boolean(value, flag)) return bad;
      access(config) = flag;
      return std::nullopt;
    };
    key.get = [access](const Config& config) {
      return std::string(access(config) ? "true" : "false");
    };
    key.check = [](const Config&) -> Reason { return std::nullopt; };
    add(std::move(key));
  }

  // One of the named values of an enum.
  template <typename Enum, typename Access>
  void choice(std::string path, Access access, Names<Enum> names) {
    std::vector<std::string> plain_names;
    for (const auto& [value, name] : names) plain_names.push_back(name);
    const std::string listed = bar_listed(plain_names);
    Key key{std::move(path), listed, "", false, {}, {}, {}};
    key.set = [access, names, listed](Config& config, const ScalarText& value) -> Reason {
      for (const auto& [option, name] : names) {
        if (value.plain && value.text == name) {
          access(config) = option;
          return std::nullopt;
        }
      }
      return "expected one of " + listed + ", got " + got(value);
    };
    key.get = [access, names](const Config& config) {
      for (const auto& [option, name] : names)
        if (access(config) == option) return name;
      return std::to_string(static_cast<int>(access(config)));  // a value cast in from outside
    };
    key.check = [access, names](const Config& config) -> Reason {
      for (const auto& [option, name] : names)
        if (access(config) == option) return std::nullopt;
      return "not one of the named values (" + std::to_string(static_cast<int>(access(config))) +
             ")";
    };
    add(std::move(key));
  }

  // A name from a list given at run time (e.g. a registry's): the value must be one of them.
  template <typename Access>
  void named(std::string path, Access access, std::vector<std::string> names) {
    const std::string listed = bar_listed(names);
    Key key{std::move(path), listed, "", false, {}, {}, {}};
    key.set = [access, names, listed](Config& config, const ScalarText& value) -> Reason {
      if (value.plain && std::find(names.begin(), names.end(), value.text) != names.end()) {
        access(config) = std::string(value.text);
        return std::nullopt;
      }
      return "expected one of " + listed + ", got " + got(value);
    };
    key.get = [access](const Config& config) { return access(config); };
    key.check = [access, names, listed](const Config& config) -> Reason {
      if (std::find(names.begin(), names.end(), access(config)) != names.end()) return std::nullopt;
      return "expected one of " + listed + ", got " + quote(access(config));
    };
    add(std::move(key));
  }

  // A string of printable ASCII without spaces (check_token).
  template <typename Access>
  void token(std::string path, Access access, bool may_be_empty) {
    Key key{std::move(path),
            "string",
            may_be_empty ? "printable ASCII, no spaces" : "non-empty printable ASCII, no spaces",
            true,
            {},
            {},
            {}};
    key.set = [access, may_be_empty](Config& config, const ScalarText& value) -> Reason {
      if (Reason bad = check_token(value.text, may_be_empty)) return bad;
      access(config) = std::string(value.text);
      return std::nullopt;
    };
    key.get = [access](const Config& config) { return access(config); };
    key.check = [access, may_be_empty](const Config& config) {
      return check_token(access(config), may_be_empty);
    };
    add(std::move(key));
  }

  // Parses YAML text; `file` names it in messages. Keys not given keep their values in `base`.
  template <typename Result>
  Result parse(const std::string& text, const std::string& file, const Config& base) const {
    Config config = base;
    return result<Result>(read_yaml(text, file, setter(config), broken(config)), config);
  }

  // Reads the file at `path` (at most yaml_reading::kMaxFileBytes) as parse does.
  template <typename Result>
  Result load_file(const std::string& path, const Config& base) const {
    Config config = base;
    return result<Result>(read_yaml_file(path, setter(config), broken(config)), config);
  }

  // Applies `KEY=VALUE` overrides in order (a later one wins). VALUE is the text after the first
  // '=', read as the key's type (strings verbatim, no quotes).
  template <typename Result>
  Result apply_overrides(const Config& base, const std::vector<std::string>& overrides) const {
    Config config = base;
    return result<Result>(read_overrides(overrides, setter(config), broken(config)), config);
  }

 private:
  struct Relation {
    std::string key_path;
    std::function<Reason(const Config&)> problem;
  };

  SetValue setter(Config& config) const {
    return [this, &config](std::size_t key, const ScalarText& value) {
      return keys_[key].set(config, value);
    };
  }
  BrokenRelations broken(const Config& config) const {
    return [this, &config] {
      std::vector<KeyReason> found;
      for (const Relation& relation : relations_)
        if (Reason bad = relation.problem(config)) found.push_back({relation.key_path, *bad});
      return found;
    };
  }
  template <typename Result>
  static Result result(std::vector<Problem> problems, Config& config) {
    Result out;
    for (Problem& problem : problems)
      out.errors.push_back({std::move(problem.file), problem.line, std::move(problem.key_path),
                            std::move(problem.reason)});
    if (out.errors.empty()) out.config = std::move(config);
    return out;
  }

  std::vector<Key> keys_;
  std::vector<Relation> relations_;
};

}  // namespace aloft::keyed_config
