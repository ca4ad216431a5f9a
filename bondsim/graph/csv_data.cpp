#include "bondsim/graph/csv_data.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>

namespace bondsim::graph {

namespace {

struct Field {
  std::string text;
  int column = 1;  // 1-based, where the trimmed text starts
};

std::vector<Field> split(const std::string& line) {
  std::vector<Field> out;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t end = line.find(',', begin);
    const std::size_t stop = end == std::string::npos ? line.size() : end;
    std::size_t a = begin, b = stop;
    while (a < b && (line[a] == ' ' || line[a] == '\t')) ++a;
    while (b > a && (line[b - 1] == ' ' || line[b - 1] == '\t' || line[b - 1] == '\r')) --b;
    std::string text = line.substr(a, b - a);
    if (text.size() >= 2 && text.front() == '"' && text.back() == '"') text = text.substr(1, text.size() - 2);
    out.push_back({text, static_cast<int>(a) + 1});
    if (end == std::string::npos) return out;
    begin = end + 1;
  }
}

bool parse_number(const std::string& s, double& v) {
  if (s.empty()) return false;
  errno = 0;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && errno != ERANGE && std::isfinite(v);
}

}  // namespace

CsvData read_csv_data(const std::filesystem::path& file, const SourceLoc& asked_at) {
  CsvData d;
  d.path = file.string();
  const std::vector<std::string> note = {"the model reads it at " + format_location(asked_at)};
  std::ifstream in(file);
  if (!in)
    throw SourceError(asked_at, "found no readable file " + file.string() +
                                    ", expected a CSV file (a path is relative to the model file's folder)");
  std::string line;
  int number = 0;
  std::size_t fields = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const std::vector<Field> row = split(line);
    if (fields == 0) {
      fields = row.size();
      d.columns.resize(fields);
      bool numeric = true;
      double v = 0.0;
      for (const Field& f : row) numeric = numeric && parse_number(f.text, v);
      if (!numeric) {
        for (const Field& f : row) {
          if (f.text.empty())
            throw SourceError(SourceLoc{d.path, number, f.column}, "found an empty column name in the header",
                              note);
          d.header.push_back(f.text);
        }
        continue;
      }
    }
    if (row.size() != fields)
      throw SourceError(SourceLoc{d.path, number, 1},
                        "found " + std::to_string(row.size()) + " fields, expected " + std::to_string(fields) +
                            (d.header.empty() ? " like the first row" : " like the header"),
                        note);
    std::vector<int> cols;
    for (std::size_t j = 0; j < fields; ++j) {
      double v = 0.0;
      if (!parse_number(row[j].text, v))
        throw SourceError(SourceLoc{d.path, number, row[j].column},
                          "found '" + row[j].text + "' in column " + std::to_string(j + 1) +
                              ", expected a finite number",
                          note);
      d.columns[j].push_back(v);
      cols.push_back(row[j].column);
    }
    d.row_line.push_back(number);
    d.row_column.push_back(std::move(cols));
  }
  if (d.row_line.empty())
    throw SourceError(SourceLoc{d.path, 0, 0}, "found no rows of numbers, expected a table", note);
  return d;
}

}  // namespace bondsim::graph
