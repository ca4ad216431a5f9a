// `bondsim plot FILE.csv COLUMN... [--out FILE.png] [--stacked] [--title TEXT]`, where a
// COLUMN argument A,B,... is a panel of those columns (plot_spec.h).
#include <iostream>
#include <memory>

#include "bondsim/cli/commands.h"
#include "bondsim/plot/csv_table.h"
#include "bondsim/plot/plot_spec.h"
#include "bondsim/plot/png_plot.h"

namespace bondsim::cli {

namespace {

struct PlotArgs {
  std::string csv;
  std::vector<std::string> columns;
  std::string out;
  std::string title;
  bool stacked = false;
  int width = 1200, panel_height = 450;
};

int plot_csv(const PlotArgs& a) {
  const plot::CsvTable table = plot::read_csv(a.csv);
  if (table.dropped_incomplete_row)
    std::cerr << "bondsim: warning: " << a.csv << ": last row incomplete (run stopped?), not plotted\n";
  const std::filesystem::path out =
      a.out.empty() ? std::filesystem::path(a.csv).replace_extension(".png") : std::filesystem::path(a.out);
  const std::string title = a.title.empty() ? std::filesystem::path(a.csv).filename().string() : a.title;
  const plot::PlotSpec spec = plot::make_plot_spec(table, a.columns, a.stacked, title);
  plot::write_png(spec, out, {a.width, a.panel_height});
  std::cerr << "bondsim: wrote " << out.string() << "\n";
  return 0;
}

int plot_command(const PlotArgs& a) {
  try {
    return plot_csv(a);
  } catch (const std::runtime_error& e) {
    // The CSV's messages are located already ("r.csv:1:1: error: no column ..."): print
    // them as they are instead of under a second "bondsim: error:".
    const std::string what = e.what();
    std::cerr << (what.find(": error: ") == std::string::npos ? "bondsim: error: " : "") << what << "\n";
    return 1;
  }
}

}  // namespace

void add_plot_command(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<PlotArgs>();
  CLI::App* sub = app.add_subcommand("plot", "plot columns of a results CSV over time (PNG)");
  sub->add_option("CSV", a->csv, "results file written by bondsim run")->required()->check(CLI::ExistingFile);
  sub->add_option("COLUMN", a->columns,
                  "columns to plot; A,B,... makes a panel of exactly those columns, one per argument; "
                  "without commas, columns with one unit share a panel")
      ->required();
  sub->add_option("--out", a->out, "PNG file (default: the CSV's name with .png)");
  sub->add_option("--title", a->title, "plot title (default: the CSV's file name)");
  sub->add_flag("--stacked", a->stacked, "one panel per column");
  sub->add_option("--width", a->width, "image width, pixels")->check(CLI::Range(200, 8000));
  sub->add_option("--panel-height", a->panel_height, "height of each panel, pixels")->check(CLI::Range(100, 4000));
  sub->callback([a, &exit_code] { exit_code = plot_command(*a); });
}

}  // namespace bondsim::cli
