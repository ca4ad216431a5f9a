#pragma once
// The settings of a run: the command line over the model's run defaults over the
// engine's defaults.

#include <optional>

#include "bondsim/dae/system.h"
#include "bondsim/solve/options.h"

namespace bondsim::cli {

struct RunOverrides {
  std::optional<double> t_end, output_interval, rtol, atol;
};

// Engine defaults when neither gives a value: output interval t_end / 1000,
// rtol 1e-6, atol 1e-8.  t_end has no default.  Throws std::runtime_error naming the
// setting for a missing t_end or a value out of range.
solve::SolverOptions resolve_settings(const dae::RunDefaults& model, const RunOverrides& cli);

}  // namespace bondsim::cli
