#pragma once
// A numeric CSV file read for a model's tables: an optional header row of column names,
// then rows of numbers, one per line (blank lines and lines starting with '#' skipped).
// Every problem is a SourceError at the file's own line and column, with a note naming
// the place in the model that asked for the file.

#include <filesystem>
#include <string>
#include <vector>

#include "diagnostics/source_error.h"

namespace bondsim::graph {

struct CsvData {
  std::string path;                          // as reported in messages
  std::vector<std::string> header;           // empty when the first row is numbers
  std::vector<std::vector<double>> columns;  // columns[j][row]
  std::vector<int> row_line;                 // the file's line of each row
  std::vector<std::vector<int>> row_column;  // row_column[row][j]: the column where field j starts
};

CsvData read_csv_data(const std::filesystem::path& file, const SourceLoc& asked_at);

}  // namespace bondsim::graph
