#include "bondsim/plot/plot_spec.h"

#include <stdexcept>

#include "bondsim/plot/axis_label.h"

namespace bondsim::plot {

PlotSpec make_plot_spec(const CsvTable& table, const std::vector<std::string>& columns,
                        bool stacked, const std::string& title) {
  PlotSpec spec;
  spec.title = title;
  const std::size_t tcol = table.find("t_s");
  if (tcol == table.names.size())
    throw std::runtime_error(table.file.string() + ":1:1: error: no column t_s, expected the "
                             "time column t_s first");
  spec.x = &table.columns[tcol];
  spec.x_label = label_of("t_s").text();
  std::vector<std::string> panel_unit;
  for (const std::string& name : columns) {
    const std::size_t c = table.find(name);
    if (c == table.names.size()) {
      std::string have;
      for (const auto& n : table.names) have += (have.empty() ? "" : ", ") + n;
      throw std::runtime_error(table.file.string() + ":1:1: error: no column '" + name +
                               "', expected one of: " + have);
    }
    const ColumnLabel l = label_of(name);
    std::size_t p = spec.panels.size();
    if (!stacked)
      for (std::size_t i = 0; i < panel_unit.size(); ++i)
        if (panel_unit[i] == l.unit) p = i;
    if (p == spec.panels.size()) {
      spec.panels.push_back({});
      panel_unit.push_back(l.unit);
    }
    spec.panels[p].series.push_back({name, &table.columns[c]});
  }
  for (std::size_t i = 0; i < spec.panels.size(); ++i) {
    Panel& panel = spec.panels[i];
    if (panel.series.size() == 1)
      panel.y_label = label_of(panel.series[0].name).text();
    else
      panel.y_label = panel_unit[i].empty() ? "value" : "[" + panel_unit[i] + "]";
  }
  return spec;
}

}  // namespace bondsim::plot
