#include "common/csv.h"

#include <fmt/format.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>

#include "common/input_error.h"
#include "common/quoted.h"

namespace slipstream {
namespace {

std::string_view Trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> Split(std::string_view line, char delimiter) {
  std::vector<std::string_view> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = line.find(delimiter, start);
    cells.push_back(Trim(line.substr(start, end == std::string_view::npos ? end : end - start)));
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  return cells;
}

bool ParseDouble(std::string_view cell, double& value) {
  if (cell.empty()) return false;
  if (cell.front() == '+') cell.remove_prefix(1);
  const auto [ptr, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  if (ec == std::errc::result_out_of_range) {
    value = std::numeric_limits<double>::infinity();
    return ptr == cell.data() + cell.size();
  }
  return ec == std::errc() && ptr == cell.data() + cell.size();
}

bool LooksLikeHeader(const std::vector<std::string_view>& cells) {
  double ignored = 0.0;
  for (const auto cell : cells) {
    if (cell.empty() || ParseDouble(cell, ignored)) return false;
  }
  return true;
}

}  // namespace

CsvTable ParseNumericCsv(std::string_view text, const std::string& name,
                         const CsvOptions& options) {
  CsvTable table;
  int line_number = 0;
  std::size_t pos = 0;
  bool header_allowed = true;
  while (pos <= text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    std::string_view trimmed = Trim(line);
    if (trimmed.empty()) {
      if (end == text.size()) break;
      continue;
    }
    if (trimmed.front() == options.comment) {
      if (header_allowed && table.header.empty()) {
        const auto cells = Split(Trim(trimmed.substr(1)), options.delimiter);
        if (cells.size() > 1 && LooksLikeHeader(cells)) {
          for (const auto c : cells) table.header.emplace_back(c);
        }
      }
      continue;
    }
    const auto cells = Split(trimmed, options.delimiter);
    if (header_allowed && LooksLikeHeader(cells)) {
      table.header.clear();
      for (const auto c : cells) table.header.emplace_back(c);
      header_allowed = false;
      continue;
    }
    header_allowed = false;
    std::vector<double> row(cells.size());
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (!ParseDouble(cells[i], row[i])) {
        throw InputError(fmt::format("{}:{}: column {} is not a number: {}", name, line_number,
                                     i + 1, QuotedInput(cells[i])));
      }
    }
    if (!table.rows.empty() && row.size() != table.rows.front().size()) {
      throw InputError(fmt::format("{}:{}: {} columns, but the first row (line {}) has {}", name,
                                   line_number, row.size(), table.lines.front(),
                                   table.rows.front().size()));
    }
    table.rows.push_back(std::move(row));
    table.lines.push_back(line_number);
    if (end == text.size()) break;
  }
  return table;
}

}  // namespace slipstream
