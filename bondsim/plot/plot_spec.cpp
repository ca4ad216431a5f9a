#include "bondsim/plot/plot_spec.h"

#include <algorithm>
#include <stdexcept>

#include "bondsim/plot/axis_label.h"

namespace bondsim::plot {

namespace {

std::vector<std::string> words(const std::string& quantity) {
  std::vector<std::string> out;
  std::size_t from = 0;
  while (true) {
    const std::size_t us = quantity.find('_', from);
    out.push_back(quantity.substr(from, us == std::string::npos ? std::string::npos : us - from));
    if (us == std::string::npos) return out;
    from = us + 1;
  }
}

std::string joined(std::vector<std::string>::const_iterator b, std::vector<std::string>::const_iterator e) {
  std::string s;
  for (auto it = b; it != e; ++it) s += (s.empty() ? "" : "_") + *it;
  return s;
}

// The number of words every list ends with (from_end) or begins with.
std::size_t common_words(const std::vector<std::vector<std::string>>& lists, bool from_end) {
  std::size_t n = 0;
  while (true) {
    for (const auto& l : lists)
      if (l.size() <= n) return n;
    const auto& first = lists.front();
    const std::string& w = from_end ? first[first.size() - 1 - n] : first[n];
    for (const auto& l : lists)
      if ((from_end ? l[l.size() - 1 - n] : l[n]) != w) return n;
    ++n;
  }
}

}  // namespace

std::vector<std::vector<std::string>> panel_groups(const std::vector<std::string>& arguments,
                                                   bool stacked) {
  std::vector<std::vector<std::string>> groups;
  const bool grouped = std::any_of(arguments.begin(), arguments.end(),
                                   [](const std::string& a) { return a.find(',') != std::string::npos; });
  if (grouped) {
    if (stacked)
      throw std::runtime_error("found --stacked with column groups (COLUMN,COLUMN), expected one or the other");
    for (const std::string& a : arguments) {
      std::vector<std::string> group;
      std::size_t from = 0;
      while (true) {
        const std::size_t comma = a.find(',', from);
        const std::string name = a.substr(from, comma == std::string::npos ? std::string::npos : comma - from);
        if (name.empty())
          throw std::runtime_error("found an empty column name in '" + a + "', expected COLUMN[,COLUMN...]");
        group.push_back(name);
        if (comma == std::string::npos) break;
        from = comma + 1;
      }
      groups.push_back(group);
    }
    return groups;
  }
  std::vector<std::string> group_unit;
  for (const std::string& name : arguments) {
    const std::string unit = label_of(name).unit;
    std::size_t g = groups.size();
    if (!stacked)
      for (std::size_t i = 0; i < group_unit.size(); ++i)
        if (group_unit[i] == unit) g = i;
    if (g == groups.size()) {
      groups.emplace_back();
      group_unit.push_back(unit);
    }
    groups[g].push_back(name);
  }
  return groups;
}

std::string shared_label(const std::vector<std::string>& columns) {
  if (columns.size() == 1) return label_of(columns.front()).text();
  const std::string unit = label_of(columns.front()).unit;
  bool same_unit = !unit.empty();
  std::vector<std::vector<std::string>> lists;
  for (const std::string& c : columns) {
    const ColumnLabel l = label_of(c);
    same_unit = same_unit && l.unit == unit;
    lists.push_back(words(l.quantity));
  }
  const auto& first = lists.front();
  std::string quantity;
  if (const std::size_t n = common_words(lists, true); n > 0)
    quantity = joined(first.end() - static_cast<std::ptrdiff_t>(n), first.end());
  else if (const std::size_t m = common_words(lists, false); m > 0)
    quantity = joined(first.begin(), first.begin() + static_cast<std::ptrdiff_t>(m));
  if (!same_unit) return quantity.empty() ? "value" : quantity;
  return quantity.empty() ? "[" + unit + "]" : quantity + " [" + unit + "]";
}

PlotSpec make_plot_spec(const CsvTable& table, const std::vector<std::vector<std::string>>& groups,
                        const std::string& title) {
  PlotSpec spec;
  spec.title = title;
  const std::size_t tcol = table.find("t_s");
  if (tcol == table.names.size())
    throw std::runtime_error(table.file.string() + ":1:1: error: no column t_s, expected the "
                             "time column t_s first");
  spec.x = &table.columns[tcol];
  spec.x_label = label_of("t_s").text();
  for (const auto& group : groups) {
    Panel panel;
    for (const std::string& name : group) {
      const std::size_t c = table.find(name);
      if (c == table.names.size()) {
        std::string have;
        for (const auto& n : table.names) have += (have.empty() ? "" : ", ") + n;
        throw std::runtime_error(table.file.string() + ":1:1: error: no column '" + name +
                                 "', expected one of: " + have);
      }
      panel.series.push_back({name, &table.columns[c]});
    }
    panel.y_label = shared_label(group);
    spec.panels.push_back(std::move(panel));
  }
  return spec;
}

PlotSpec make_plot_spec(const CsvTable& table, const std::vector<std::string>& arguments,
                        bool stacked, const std::string& title) {
  return make_plot_spec(table, panel_groups(arguments, stacked), title);
}

}  // namespace bondsim::plot
