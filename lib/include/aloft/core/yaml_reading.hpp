// The shared toolkit of aloft's two YAML readers: the scenario loader (world/scenario_loader.hpp)
// and the configuration parser (config/config.hpp). Reading a capped file, counting documents,
// lines of nodes, "did you mean" suggestions, strict numbers, terminal-safe text and the
// `FILE:LINE: key.path: reason` format live here once, so the two readers cannot drift apart.
// They sit in core, below world and config, so that the scenario loader need not reach up to
// config for them (docs/architecture.md, the layering the build enforces).
//
// Where the readers have always differed in a detail their messages show, the helper takes a
// parameter naming both behaviours, and each reader passes its own.
//
// Pure functions of their arguments (read_capped_file reads the one file it is given); any thread
// may call them. yaml-cpp types are only declared here, so including this costs no yaml-cpp.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace YAML {
class Node;
struct Mark;
}  // namespace YAML

namespace aloft::yaml_reading {

// ---- files ----

// Both kinds of file are a few kilobytes; the cap keeps a giant file from costing minutes or
// memory.
inline constexpr std::size_t kMaxFileBytes = std::size_t{1} << 20;

struct FileText {
  std::string text;
  std::string problem;  // empty when the file was read whole; then text is its bytes
};

// The bytes of the file at `path`, or the problem: a file that is not a regular one (a FIFO,
// /dev/zero, a directory) is refused before a byte is read, with files::not_regular_file's
// reasons ("cannot open: no such file", "cannot read: is a directory", "cannot read: is a FIFO
// (named pipe), not a regular file", ...); then "cannot read: I/O error", or "the file is larger
// than 1 MiB; <what_it_holds> is a few kilobytes" (e.g. "a scenario"). At most one byte past the
// cap is read.
FileText read_capped_file(const std::string& path, std::string_view what_it_holds);

// ---- documents ----

struct DocumentStart {
  int line = 0;  // 1-based
  int pos = 0;   // byte offset in the text
};

// yaml-cpp 0.7 meets a stray ',' outside [ ] or { } by starting a new, empty document at the same
// place, for ever (its issue 1040): YAML::LoadAll would never return. So the documents are walked
// by the event parser, at most `at_most` of them, and only their starts are kept.
struct DocumentScan {
  std::vector<DocumentStart> starts;  // of the documents seen, at most `at_most`

  // The line of the first document that starts where the one before it did (that loop), or 0.
  int restart_line() const;
  // The line where the second document starts, or 0 when there are fewer than two.
  int second_line() const;
};

// Throws what yaml-cpp's parser throws (YAML::Exception) on text it cannot read.
DocumentScan scan_documents(const std::string& text, std::size_t at_most);

// ---- nodes ----

// 1-based; 0 when yaml-cpp has no position (its null mark, line -1).
int line_of(const YAML::Mark& mark);
int line_of(const YAML::Node& node);

// Whether a scalar was written in quotes (yaml-cpp tags a quoted scalar "!", a plain one "?").
// A quoted scalar is a string, never a number, boolean or name, in both kinds of file.
bool is_quoted(const YAML::Node& node);

// How a long text is cut when it is shown in quotes. Both cut after 40 characters.
enum class Excerpt {
  fits_40,   // the quoted text is at most 40 characters: 37 of it and "..." (scenario files)
  first_40,  // 40 characters of it, then "..." (config files)
};

// `text` in single quotes, cut as told.
std::string quoted(std::string_view text, Excerpt excerpt);

// What a node is, for "expected X, got Y": "nothing", "a list", "a map" or the quoted scalar.
std::string describe(const YAML::Node& node, Excerpt excerpt);

// ---- key paths and suggestions ----

// "a.b" from "a" and "b"; just the key at the top level ("").
std::string child_path(std::string_view parent, std::string_view key);

// Levenshtein distance: insertions, deletions and substitutions of single bytes.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate within two edits of `name`, the first of the closest, for "did you mean"; more
// edits than that suggest noise rather than a typo.
std::optional<std::string> nearest_key(std::string_view name,
                                       std::span<const std::string_view> candidates);
std::optional<std::string> nearest_key(std::string_view name,
                                       std::span<const std::string> candidates);

// ---- numbers ----

// Which signs a number may start with, as the readers have always taken them. YAML itself
// allows one '+' or '-'; std::from_chars takes a '-' but no '+'.
enum class SignRule {
  minus_only,       // from_chars's own '-' (scenario integers: "+5" is not an integer)
  plus_or_minus,    // one '+' or one '-' (config numbers)
  plus_then_minus,  // a leading '+' skipped, then from_chars's own '-', so "+-5" reads as -5
                    // (scenario numbers, config integers)
};

struct ParsedReal {
  double value = 0.0;
  // Beyond a double: value is then ±inf, or ±0 when the exponent is negative (so that a
  // finiteness check reports overflow), for readers that report it themselves.
  bool out_of_range = false;
};

// A YAML core-schema float or int: sign (per `sign`), digits with at most one '.', at least one
// digit, optional exponent e|E [+-] digits; or [+-].inf / .Inf / .INF, .nan / .NaN / .NAN.
// Anything else ("0x10", "1_000", "inf", "") is not a number. The text is the scalar as written:
// whether it was quoted is the caller's to check (is_quoted), and so is finiteness.
std::optional<ParsedReal> parse_real(std::string_view text, SignRule sign);

// Decimal digits with the sign `sign` allows (an unsigned type takes no '-'), the whole text,
// within Integer's range. Defined for int, std::int64_t and std::uint64_t.
template <typename Integer>
std::optional<Integer> parse_integer(std::string_view text, SignRule sign);

// ---- text for messages ----

// What a byte that is not printable ASCII does in a message.
enum class NonAscii {
  keep_utf8,  // valid UTF-8 sequences are kept, other bytes escaped (scenario files)
  escape,     // every byte >= 0x80 is escaped (config files, overrides)
};

// Text from a file or a command line made safe for a terminal: control characters (and bytes
// >= 0x80, per `non_ascii`) become \xNN, so a binary file's error message cannot garble the screen.
std::string printable(std::string_view text, NonAscii non_ascii);

// The readers' one error format: FILE:LINE: key.path: reason, with the file, the line (when 0),
// and the key path left out when empty.
enum class EmptyReason {
  left_out,        // nothing follows the last part (ScenarioError)
  separator_kept,  // "FILE:LINE: key.path: " as if the reason were there (ConfigError)
};
std::string located_message(std::string_view file, int line, std::string_view key_path,
                            std::string_view reason, EmptyReason empty_reason);

}  // namespace aloft::yaml_reading
