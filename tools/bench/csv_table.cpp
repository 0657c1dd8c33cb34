#include "csv_table.hpp"

#include "aloft/core/file_checks.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <system_error>

namespace aloft::bench {

int CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return static_cast<int>(i);
  }
  return -1;
}

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  if (ec != std::errc{}) return "nan";
  return std::string(buffer, end);
}

std::optional<double> parse_number(const std::string& text) {
  if (text == "nan") return std::nan("");
  if (text == "inf") return HUGE_VAL;
  if (text == "-inf") return -HUGE_VAL;
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc{} || ptr != end || text.empty()) return std::nullopt;
  return value;
}

std::optional<std::int64_t> parse_integer(const std::string& text) {
  std::int64_t value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc{} || ptr != end || text.empty()) return std::nullopt;
  return value;
}

std::string csv_line(const std::vector<std::string>& cells) {
  std::string line;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i > 0) line += ',';
    const std::string& cell = cells[i];
    if (cell.find_first_of(",\"\r\n") == std::string::npos) {
      line += cell;
      continue;
    }
    line += '"';
    for (const char c : cell) {
      if (c == '"') line += '"';
      line += c;
    }
    line += '"';
  }
  return line;
}

bool write_csv(const std::string& path, const CsvTable& table, std::string& error) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) {
    error = path + ": cannot open for writing";
    return false;
  }
  out << csv_line(table.header) << '\n';
  for (const auto& row : table.rows) out << csv_line(row) << '\n';
  out.flush();
  if (!out) {
    error = path + ": write failed";
    return false;
  }
  return true;
}

std::optional<CsvTable> read_csv(const std::string& path, std::string& error) {
  // A FIFO would block the open, /dev/zero would be read for ever (files::not_regular_file).
  if (const std::optional<std::string> problem = files::not_regular_file(path)) {
    error = path + ": " + *problem;
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = path + ": cannot open";
    return std::nullopt;
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  if (text.empty()) {
    error = path + ": the file is empty";
    return std::nullopt;
  }

  std::vector<std::vector<std::string>> records;
  std::vector<std::string> record;
  std::string cell;
  bool quoted = false;
  bool cell_started = false;
  int line = 1;
  int record_line = 1;
  std::vector<int> record_lines;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          cell += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        if (c == '\n') ++line;
        cell += c;
      }
      continue;
    }
    if (c == '"' && !cell_started) {
      quoted = true;
      cell_started = true;
    } else if (c == ',') {
      record.push_back(cell);
      cell.clear();
      cell_started = false;
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      record.push_back(cell);
      cell.clear();
      cell_started = false;
      records.push_back(std::move(record));
      record_lines.push_back(record_line);
      record.clear();
      ++line;
      record_line = line;
    } else {
      if (c == '\0') {
        error = path + ":" + std::to_string(line) + ": not a CSV file (binary data)";
        return std::nullopt;
      }
      cell += c;
      cell_started = true;
    }
  }
  if (quoted) {
    error = path + ":" + std::to_string(record_line) + ": unclosed quote";
    return std::nullopt;
  }
  if (cell_started || !record.empty()) {
    record.push_back(cell);
    records.push_back(std::move(record));
    record_lines.push_back(record_line);
  }

  CsvTable table;
  table.header = records.front();
  for (std::size_t r = 1; r < records.size(); ++r) {
    if (records[r].size() == 1 && records[r][0].empty()) continue;  // a blank line
    if (records[r].size() != table.header.size()) {
      error = path + ":" + std::to_string(record_lines[r]) + ": " +
              std::to_string(records[r].size()) + " cell(s) where the header has " +
              std::to_string(table.header.size());
      return std::nullopt;
    }
    table.rows.push_back(std::move(records[r]));
  }
  return table;
}

}  // namespace aloft::bench
