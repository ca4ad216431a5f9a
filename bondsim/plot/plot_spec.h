#pragma once
// What to draw, independent of the plotting library: one x axis (time) and one or more
// stacked panels of curves.
//
// The panels come from the command line's COLUMN arguments (panel_groups):
//   - an argument with commas is a panel of its own holding exactly those columns, and
//     then every argument is one panel:  tip_x_mm,Point1_x_mm tip_y_mm,Point1_y_mm
//     gives two panels of two curves;
//   - without commas, columns sharing a unit share a panel (in the order the units first
//     appear), or, with --stacked, every column gets a panel of its own.

#include <string>
#include <vector>

#include "bondsim/plot/csv_table.h"

namespace bondsim::plot {

struct Series {
  std::string name;
  const std::vector<double>* y = nullptr;
};

struct Panel {
  std::string y_label;
  std::vector<Series> series;
};

struct PlotSpec {
  std::string title;
  std::string x_label;
  const std::vector<double>* x = nullptr;
  std::vector<Panel> panels;
};

// The panels' column names from COLUMN arguments, by the rules above.  Throws
// std::runtime_error for an empty name in a group ("a,,b") and for --stacked with groups.
std::vector<std::vector<std::string>> panel_groups(const std::vector<std::string>& arguments,
                                                   bool stacked);

// One panel per group, in order.  A panel's y label is its column's label, or for several
// columns the part of their names they share ("tip_x_mm", "Point1_x_mm" -> "x [mm]"; see
// shared_label).  Throws std::runtime_error naming a missing column and the ones there are.
PlotSpec make_plot_spec(const CsvTable& table, const std::vector<std::vector<std::string>>& groups,
                        const std::string& title);

// make_plot_spec(table, panel_groups(arguments, stacked), title).
PlotSpec make_plot_spec(const CsvTable& table, const std::vector<std::string>& arguments,
                        bool stacked, const std::string& title);

// The label of a panel of these columns: the quantity's '_'-separated words they all end
// with, else those they all begin with, then the unit when they share one
// ("tip_x_mm", "Point1_x_mm" -> "x [mm]"; "dev_x_m", "dev_y_m" -> "dev [m]";
// "x_mm", "y_mm" -> "[mm]"; "x_m", "v_mps" -> "value").
std::string shared_label(const std::vector<std::string>& columns);

}  // namespace bondsim::plot
