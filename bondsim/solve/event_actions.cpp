#include "bondsim/solve/event_actions.h"

namespace bondsim::solve {

EventActions::EventActions(const dae::CompiledDae& model)
    : model_(model), conditions_(model.when_conditions()), values_(model.when_actions()) {}

std::vector<double> EventActions::conditions(const dae::EvalPoint& at) {
  std::vector<double> c;
  if (empty()) return c;
  conditions_.run(at);
  for (std::size_t i = 0; i < conditions_.roots(); ++i) c.push_back(conditions_.root(i));
  return c;
}

std::size_t EventActions::fire(const std::vector<double>& before, const dae::EvalPoint& at, double* y,
                               double* inputs) {
  if (empty()) return 0;
  const std::vector<double> now = conditions(at);
  values_.run(at);
  const auto& whens = model_.dae().whens;
  std::size_t fired = 0, value = 0;
  std::vector<std::pair<const dae::WhenAction*, double>> apply;
  for (std::size_t w = 0; w < whens.size(); ++w) {
    const bool rising = before[w] == 0.0 && now[w] != 0.0;
    for (const dae::WhenAction& a : whens[w].actions) {
      if (rising) apply.emplace_back(&a, values_.root(value));
      ++value;
    }
    if (rising) ++fired;
  }
  for (const auto& [a, v] : apply) {
    if (a->reinit)
      y[model_.dae().pool.node(a->target).a] = v;
    else
      inputs[a->input] = v;
  }
  return fired;
}

}  // namespace bondsim::solve
