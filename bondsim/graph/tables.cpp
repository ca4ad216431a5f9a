// table(FILE, X COLUMN, Y COLUMN, x [, METHOD]): an interpolation table read from a CSV
// file, applied to any expression x (time, a state, a sensor).  The file is read once per
// model however many tables use it; a table (file, columns, method) is built once and
// shared by every call, so its nodes are shared too.
#include <charconv>
#include <cmath>
#include <memory>

#include "bondsim/dae/table.h"
#include "bondsim/graph/elaborator.h"
#include "diagnostics/source_error.h"

namespace bondsim::graph::detail {

namespace {

std::string format_number(double v) {  // shortest text that reads back as v
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// The column a table argument names: a header name, or a 1-based column number.
std::size_t column_index(const CsvData& d, const Value& v, const ExprPool& pool, const SourceLoc& loc,
                         const char* what) {
  std::string names;
  for (const auto& h : d.header) names += (names.empty() ? "" : ", ") + h;
  if (v.is_string) {
    for (std::size_t j = 0; j < d.header.size(); ++j)
      if (d.header[j] == v.str) return j;
    throw SourceError(loc, "found no column '" + v.str + "' in " + d.path + ", expected " +
                               (d.header.empty() ? std::string("a column number (the file has no header row)")
                                                 : "one of: " + names));
  }
  const double k = v.is_scalar() && pool.is_const(v.e[0]) ? pool.node(v.e[0]).value : 0.0;
  if (k != std::floor(k) || k < 1 || k > static_cast<double>(d.columns.size()))
    throw SourceError(loc, "found " + (v.is_scalar() ? "column " + format_number(k) : shape_text(v)) +
                               " as the " + what + " of table(), expected a column name or a number from 1 to " +
                               std::to_string(d.columns.size()));
  return static_cast<std::size_t>(k) - 1;
}

}  // namespace

Value Elaborator::table_call(const Expr& e, Instance& scope) {
  auto loc = [&](std::size_t i) { return lang::first_loc(*e.args[i]); };
  const Value file = eval_const(*e.args[0], scope, "the file of table()");
  if (!file.is_string)
    throw SourceError(loc(0), "found " + shape_text(file) + " as the file of table(), expected a quoted path");
  const Value xcol = eval_const(*e.args[1], scope, "the x column of table()");
  const Value ycol = eval_const(*e.args[2], scope, "the y column of table()");
  dae::InterpolationTable::Method method = dae::InterpolationTable::Method::Linear;
  std::string method_name = "linear";
  if (e.args.size() > 4) {
    const Value m = eval_const(*e.args[4], scope, "the method of table()");
    if (!m.is_string || (m.str != "linear" && m.str != "cubic"))
      throw SourceError(loc(4), "found " + (m.is_string ? "\"" + m.str + "\"" : shape_text(m)) +
                                    " as the method of table(), expected \"linear\" or \"cubic\"");
    method_name = m.str;
    if (m.str == "cubic") method = dae::InterpolationTable::Method::Cubic;
  }

  // Relative to the folder of the file that holds the call (a library component's
  // tables sit beside the library file).
  std::filesystem::path path = file.str;
  if (path.is_relative()) path = std::filesystem::path(e.args[0]->loc.file).parent_path() / path;
  path = path.lexically_normal();
  auto& data = csv_files_[path.string()];
  if (!data) data = std::make_shared<const CsvData>(read_csv_data(path, loc(0)));
  const CsvData& d = *data;
  const std::size_t xi = column_index(d, xcol, sys_.pool, loc(1), "x column");
  const std::size_t yi = column_index(d, ycol, sys_.pool, loc(2), "y column");
  const std::string col_name = d.header.empty() ? std::to_string(yi + 1) : d.header[yi];
  const std::string key = path.string() + '\n' + std::to_string(xi) + '\n' + std::to_string(yi) + '\n' + method_name;

  auto [it, fresh] = tables_.try_emplace(key, 0);
  if (fresh) {
    const std::vector<double>& xs = d.columns[xi];
    for (std::size_t r = 1; r < xs.size(); ++r)
      if (!(xs[r] > xs[r - 1]))
        throw SourceError(SourceLoc{d.path, d.row_line[r], d.row_column[r][xi]},
                          "found x = " + format_number(xs[r]) + " after " + format_number(xs[r - 1]) +
                              " in the x column of a table, expected strictly increasing values",
                          {"the model reads it at " + format_location(loc(1))});
    if (xs.size() < 2)
      throw SourceError(SourceLoc{d.path, d.row_line[0], 1}, "found one row, expected two or more for a table",
                        {"the model reads it at " + format_location(loc(0))});
    const std::string name = "table(\"" + file.str + "\", " + col_name + ", " + method_name + ")";
    it->second = sys_.pool.add_table(std::make_shared<const dae::InterpolationTable>(xs, d.columns[yi], method, name));
  }
  const Value x = eval(*e.args[3], scope);
  alg_.require_numeric(x, "the abscissa of table()", loc(3));
  Value r = Value::matrix(x.rows, x.cols, {});
  for (ExprId xe : x.e) r.e.push_back(sys_.pool.table(it->second, 0, xe));
  return r;
}

}  // namespace bondsim::graph::detail
