#pragma once
// What to draw, independent of the plotting library: one x axis (time) and one or more
// stacked panels of curves.  Columns sharing a unit share a panel unless every column
// is asked for its own (--stacked).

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

// Throws std::runtime_error naming a missing column and the ones there are.
PlotSpec make_plot_spec(const CsvTable& table, const std::vector<std::string>& columns,
                        bool stacked, const std::string& title);

}  // namespace bondsim::plot
