// aloft-bench's CSV: one table of text cells, written and read back exactly (RFC 4180 quoting),
// and the number formatting that makes a double survive the round trip bit for bit. Plain
// functions of their arguments; any thread may call them.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace aloft::bench {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // each as long as header

  // The column named `name`, or -1.
  int column(const std::string& name) const;
};

// Shortest text that reads back to exactly `value` (std::to_chars); "nan"/"inf" as such.
std::string format_number(double value);
std::optional<double> parse_number(const std::string& text);
std::optional<std::int64_t> parse_integer(const std::string& text);

// One line (no trailing newline); a cell is quoted when it holds a comma, a quote or a line break.
std::string csv_line(const std::vector<std::string>& cells);
// Writes header and rows; returns false (with `error`) when the file cannot be written.
bool write_csv(const std::string& path, const CsvTable& table, std::string& error);
// Reads a file written by write_csv (or any RFC 4180 file whose rows match its header's width).
// Returns nothing, with `error` saying where, for an unreadable file, an empty file, an unclosed
// quote or a row of the wrong width.
std::optional<CsvTable> read_csv(const std::string& path, std::string& error);

}  // namespace aloft::bench
