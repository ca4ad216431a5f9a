#pragma once
// The model's `when` blocks at run time: which conditions turned true at an event, and
// their actions (a state reinitialised, a discrete variable set).  The simulator asks
// for the conditions before it switches the modes of the crossed relations and fires
// with the modes switched; every value is taken at the event's point before any target
// changes, so actions that read each other's targets see the values before the event.

#include <cstddef>
#include <vector>

#include "bondsim/dae/compiled.h"

namespace bondsim::solve {

class EventActions {
 public:
  explicit EventActions(const dae::CompiledDae& model);

  bool empty() const { return model_.dae().whens.empty(); }
  // Each when's condition (1 true, 0 false) at a point, with its modes.
  std::vector<double> conditions(const dae::EvalPoint& at);
  // Applies the actions of every when whose condition was false in `before` and is true
  // at `at`: reinit targets in y, discrete variables in inputs.  Returns how many fired.
  std::size_t fire(const std::vector<double>& before, const dae::EvalPoint& at, double* y, double* inputs);

 private:
  const dae::CompiledDae& model_;
  dae::TapeWorkspace conditions_, values_;
};

}  // namespace bondsim::solve
