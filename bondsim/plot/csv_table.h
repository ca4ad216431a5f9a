#pragma once
// A results CSV read back for plotting: a header of column names, then rows of numbers.
// A last row without its newline (a run killed mid-write) is dropped, not an error.

#include <filesystem>
#include <string>
#include <vector>

namespace bondsim::plot {

struct CsvTable {
  std::filesystem::path file;
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;  // columns[c][row]
  bool dropped_incomplete_row = false;

  std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
  // Index of a column, or names.size() if absent.
  std::size_t find(const std::string& name) const;
};

// Throws std::runtime_error "FILE:LINE:COL: error: <found>, expected <what>".
CsvTable read_csv(const std::filesystem::path& file);

}  // namespace bondsim::plot
