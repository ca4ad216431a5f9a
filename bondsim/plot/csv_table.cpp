#include "bondsim/plot/csv_table.h"

#include <charconv>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace bondsim::plot {

std::size_t CsvTable::find(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return i;
  return names.size();
}

namespace {

[[noreturn]] void fail(const std::filesystem::path& f, std::size_t line, std::size_t col,
                       const std::string& what) {
  throw std::runtime_error(f.string() + ":" + std::to_string(line) + ":" + std::to_string(col) +
                           ": error: " + what);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

}  // namespace

CsvTable read_csv(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": error: cannot open the file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  CsvTable t;
  t.file = file;
  std::size_t pos = 0, line_no = 0;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) {  // no newline: an incomplete last row
      if (line_no > 0) {
        t.dropped_incomplete_row = true;
        break;
      }
    }
    const std::size_t stop = nl == std::string::npos ? text.size() : nl;
    std::string line = text.substr(pos, stop - pos);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    pos = stop + 1;
    ++line_no;
    if (line_no == 1) {
      t.names = split(line);
      if (t.names.empty() || t.names.front().empty())
        fail(file, 1, 1, "empty header, expected column names such as t_s,x_m");
      t.columns.resize(t.names.size());
      continue;
    }
    if (line.empty()) continue;
    const std::vector<std::string> cells = split(line);
    if (cells.size() != t.names.size())
      fail(file, line_no, 1,
           std::to_string(cells.size()) + " values, expected " + std::to_string(t.names.size()));
    std::size_t col = 1;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      double v = 0.0;
      const char* b = cells[c].data();
      const char* e = b + cells[c].size();
      const auto r = std::from_chars(b, e, v);
      if (r.ec != std::errc() || r.ptr != e)
        fail(file, line_no, col, "'" + cells[c] + "' in column " + t.names[c] + ", expected a number");
      t.columns[c].push_back(v);
      col += cells[c].size() + 1;
    }
  }
  if (t.names.empty()) fail(file, 1, 1, "empty file, expected a header line");
  return t;
}

}  // namespace bondsim::plot
