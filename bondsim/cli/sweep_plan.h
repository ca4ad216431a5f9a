#pragma once
// The runs of a parameter sweep: each `--set path=LO:HI:N` (N values from LO to HI,
// evenly spaced), `path=A,B,C` (a list) or `path=V` (one value) is an axis; the runs are
// every combination, the first axis varying slowest.  Each run is an ordinary
// `bondsim run` command line, so a run of the sweep and a single run are the same.

#include <string>
#include <vector>

namespace bondsim::cli {

struct SweepAxis {
  std::string path;
  std::vector<double> values;
};

// Throws std::runtime_error naming the bad --set.
SweepAxis parse_sweep_axis(const std::string& set);

struct SweepRun {
  std::vector<double> values;  // one per axis
  std::string csv;             // file name inside the output folder: run_0001.csv, ...
  std::vector<std::string> argv;
};

// `base` is the command line every run shares (program, "run", MODEL, options); each
// run adds --set per axis and --out DIR/CSV.
std::vector<SweepRun> plan_sweep(const std::vector<SweepAxis>& axes, const std::vector<std::string>& base,
                                 const std::string& out_dir);

// The shortest text that reads back as v (what --set receives).
std::string number_text(double v);
// One argument quoted for a POSIX shell where it needs it.
std::string shell_quote(const std::string& arg);

}  // namespace bondsim::cli
