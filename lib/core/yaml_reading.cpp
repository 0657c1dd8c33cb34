// The shared toolkit of the scenario loader and the configuration parser (yaml_reading.hpp).
#include "aloft/core/yaml_reading.hpp"

#include "aloft/core/file_checks.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <limits>
#include <sstream>
#include <system_error>

namespace aloft::yaml_reading {
namespace {

// Records where each YAML document starts, and ignores every other event.
class DocumentCounter : public YAML::EventHandler {
 public:
  std::vector<DocumentStart> starts;
  void OnDocumentStart(const YAML::Mark& mark) override {
    starts.push_back({line_of(mark), mark.pos});
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

template <typename Candidates>
std::optional<std::string> nearest_of(std::string_view name, const Candidates& candidates) {
  std::optional<std::string> best;
  std::size_t best_distance = 3;  // within two edits
  for (std::string_view candidate : candidates) {
    const std::size_t distance = edit_distance(name, candidate);
    if (distance < best_distance) {
      best_distance = distance;
      best = std::string(candidate);
    }
  }
  return best;
}

// `text` without the sign characters `sign` lets std::from_chars not see ('+'), or nothing when
// the signs are ones `sign` forbids ("+-" under plus_or_minus).
std::optional<std::string_view> for_from_chars(std::string_view text, SignRule sign) {
  if (sign == SignRule::minus_only || text.empty() || text.front() != '+') return text;
  text.remove_prefix(1);
  if (sign == SignRule::plus_or_minus && !text.empty() && text.front() == '-') return std::nullopt;
  return text;
}

// Length of the valid UTF-8 sequence starting at text[i] (2 to 4 bytes), or 0 when there is none.
std::size_t utf8_sequence_length(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  const std::size_t length = lead >= 0xf0 && lead <= 0xf4   ? 4
                             : lead >= 0xe0 && lead <= 0xef ? 3
                             : lead >= 0xc2 && lead <= 0xdf ? 2
                                                            : 0;
  if (length == 0 || i + length > text.size()) return 0;
  for (std::size_t k = i + 1; k < i + length; ++k) {
    if ((byte(k) & 0xc0) != 0x80) return 0;
  }
  return length;
}

}  // namespace

// ---- files ----

FileText read_capped_file(const std::string& path, std::string_view what_it_holds) {
  FileText file;
  // Refused before a byte is read: a FIFO would block the reader for ever, /dev/zero never ends.
  files::RegularFile in(path);
  if (!in.ok()) {
    file.problem = in.problem();
    return file;
  }
  // One byte past the cap tells a file that is too large.
  file.text.assign(kMaxFileBytes + 1, '\0');
  const std::optional<std::size_t> got = in.read(file.text);
  file.text.resize(got.value_or(0));
  if (!got) {
    file.problem = "cannot read: I/O error";
  } else if (file.text.size() > kMaxFileBytes) {
    file.problem = "the file is larger than " + std::to_string(kMaxFileBytes >> 20) + " MiB; " +
                   std::string(what_it_holds) + " is a few kilobytes";
  }
  return file;
}

// ---- documents ----

int DocumentScan::restart_line() const {
  for (std::size_t i = 1; i < starts.size(); ++i) {
    if (starts[i].pos == starts[i - 1].pos) return starts[i].line;
  }
  return 0;
}

int DocumentScan::second_line() const { return starts.size() > 1 ? starts[1].line : 0; }

DocumentScan scan_documents(const std::string& text, std::size_t at_most) {
  std::istringstream stream(text);
  YAML::Parser parser(stream);
  DocumentCounter counter;
  // Bounded: under the stray-comma loop HandleNextDocument returns true for ever.
  for (std::size_t documents = 0; documents < at_most && parser.HandleNextDocument(counter);
       ++documents) {
  }
  return DocumentScan{std::move(counter.starts)};
}

// ---- nodes ----

int line_of(const YAML::Mark& mark) { return mark.line >= 0 ? mark.line + 1 : 0; }

int line_of(const YAML::Node& node) { return line_of(node.Mark()); }

bool is_quoted(const YAML::Node& node) { return node.Tag() == "!"; }

std::string quoted(std::string_view text, Excerpt excerpt) {
  constexpr std::size_t kLong = 40;
  std::string shown;
  if (text.size() <= kLong)
    shown = text;
  else if (excerpt == Excerpt::fits_40)
    shown = std::string(text.substr(0, kLong - 3)) + "...";
  else
    shown = std::string(text.substr(0, kLong)) + "...";
  return "'" + shown + "'";
}

std::string describe(const YAML::Node& node, Excerpt excerpt) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined: return "nothing";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Scalar: return quoted(node.Scalar(), excerpt);
  }
  return "an unknown node";
}

// ---- key paths and suggestions ----

std::string child_path(std::string_view parent, std::string_view key) {
  std::string path(parent);
  if (!path.empty()) path += '.';
  return path.append(key);
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  // One row of the table at a time: row[j] is the distance from a[0, i) to b[0, j).
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      diagonal = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitution});
    }
  }
  return row[b.size()];
}

std::optional<std::string> nearest_key(std::string_view name,
                                       std::span<const std::string_view> candidates) {
  return nearest_of(name, candidates);
}

std::optional<std::string> nearest_key(std::string_view name,
                                       std::span<const std::string> candidates) {
  return nearest_of(name, candidates);
}

// ---- numbers ----

std::optional<ParsedReal> parse_real(std::string_view text, SignRule sign) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // YAML's spellings; from_chars would take "inf" and "nan", which YAML spells differently, so
  // the digits are checked below before it sees them.
  const bool signed_text = !text.empty() && (text.front() == '+' || text.front() == '-');
  const std::string_view unsigned_text = signed_text ? text.substr(1) : text;
  for (std::string_view inf : {".inf", ".Inf", ".INF"})
    if (unsigned_text == inf) return ParsedReal{text.front() == '-' ? -kInf : kInf, false};
  for (std::string_view nan : {".nan", ".NaN", ".NAN"})
    if (text == nan) return ParsedReal{std::numeric_limits<double>::quiet_NaN(), false};

  const auto number = for_from_chars(text, sign);
  if (!number) return std::nullopt;
  // [-] digits [. digits] [e|E [+-] digits], with at least one digit before the exponent.
  const std::string_view n = *number;
  std::size_t i = !n.empty() && n.front() == '-' ? 1 : 0;
  const auto digits = [&] {
    const std::size_t start = i;
    while (i < n.size() && n[i] >= '0' && n[i] <= '9') ++i;
    return i - start;
  };
  std::size_t mantissa = digits();
  if (i < n.size() && n[i] == '.') {
    ++i;
    mantissa += digits();
  }
  bool ok = mantissa > 0;
  if (ok && i < n.size() && (n[i] == 'e' || n[i] == 'E')) {
    ++i;
    if (i < n.size() && (n[i] == '+' || n[i] == '-')) ++i;
    ok = digits() > 0;
  }
  if (!ok || i != n.size()) return std::nullopt;

  double value = 0.0;
  const auto [end, status] = std::from_chars(n.data(), n.data() + n.size(), value);
  if (status == std::errc::result_out_of_range) {
    const bool negative = n.front() == '-';
    const std::size_t exponent = n.find_first_of("eE");
    const bool tiny =
        exponent != std::string_view::npos && exponent + 1 < n.size() && n[exponent + 1] == '-';
    if (tiny) return ParsedReal{negative ? -0.0 : 0.0, true};
    return ParsedReal{negative ? -kInf : kInf, true};
  }
  if (status != std::errc() || end != n.data() + n.size()) return std::nullopt;
  return ParsedReal{value, false};
}

template <typename Integer>
std::optional<Integer> parse_integer(std::string_view text, SignRule sign) {
  const auto number = for_from_chars(text, sign);
  if (!number || number->empty()) return std::nullopt;
  Integer value{};
  const auto [end, status] =
      std::from_chars(number->data(), number->data() + number->size(), value);
  if (status != std::errc() || end != number->data() + number->size()) return std::nullopt;
  return value;
}

template std::optional<int> parse_integer<int>(std::string_view, SignRule);
template std::optional<std::int64_t> parse_integer<std::int64_t>(std::string_view, SignRule);
template std::optional<std::uint64_t> parse_integer<std::uint64_t>(std::string_view, SignRule);

// ---- text for messages ----

std::string printable(std::string_view text, NonAscii non_ascii) {
  static constexpr char kHex[] = "0123456789abcdef";
  const bool keep_utf8 = non_ascii == NonAscii::keep_utf8;
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
      ++i;
    } else if (const std::size_t length =
                   keep_utf8 && c >= 0x80 ? utf8_sequence_length(text, i) : 0) {
      out.append(text.substr(i, length));
      i += length;
    } else {
      out.append("\\x").append(1, kHex[c >> 4]).append(1, kHex[c & 0xf]);
      ++i;
    }
  }
  return out;
}

std::string located_message(std::string_view file, int line, std::string_view key_path,
                            std::string_view reason, EmptyReason empty_reason) {
  std::string text(file);
  if (line > 0) text.append(":").append(std::to_string(line));
  if (!key_path.empty()) {
    if (!text.empty()) text.append(": ");
    text.append(key_path);
  }
  if (!reason.empty() || empty_reason == EmptyReason::separator_kept) {
    if (!text.empty()) text.append(": ");
    text.append(reason);
  }
  return text;
}

}  // namespace aloft::yaml_reading
