#include "bondsim/cli/run_settings.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace bondsim::cli {

namespace {
double positive(const char* name, double v) {
  if (!(v > 0.0) || !std::isfinite(v)) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);  // -1e-12, not std::to_string's -0.000000
    throw std::runtime_error(std::string(name) + ": " + text + ", expected a positive number");
  }
  return v;
}
}  // namespace

solve::SolverOptions resolve_settings(const dae::RunDefaults& model, const RunOverrides& cli) {
  solve::SolverOptions o;
  const auto t_end = cli.t_end ? cli.t_end : model.t_end;
  if (!t_end)
    throw std::runtime_error("no end time: expected --t-end S or run (t_end = S) in the model");
  o.t_end = positive("t_end", *t_end);
  const auto dt = cli.output_interval ? cli.output_interval : model.output_interval;
  o.output_interval = positive("output_interval", dt ? *dt : o.t_end / 1000.0);
  o.rtol = positive("rtol", cli.rtol ? *cli.rtol : model.rtol.value_or(1e-6));
  o.atol = positive("atol", cli.atol ? *cli.atol : model.atol.value_or(1e-8));
  if (model.max_step) o.max_step = positive("max_step", *model.max_step);
  return o;
}

}  // namespace bondsim::cli
