#include "bondsim/fmi/fmu_instance.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <mutex>
#include <stdexcept>

#include "bondsim/dae/analysis.h"
#include "bondsim/graph/builtins.h"
#include "bondsim/multibody/builtins.h"
#include "diagnostics/source_error.h"

namespace bondsim::fmi {

namespace fs = std::filesystem;

namespace {

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

fs::path model_file_in(const fs::path& resources) {
  const fs::path pointer = resources / kModelPointer;
  std::ifstream in(pointer);
  std::string relative;
  if (!in || !std::getline(in, relative) || relative.empty())
    throw std::runtime_error("found no model in the FMU's resources, expected its path in " + pointer.string());
  return resources / relative;
}

// The names of the variables, which the parameter values must leave as they are (a
// parameter may size a vector; value references are positions).
bool same_names(const std::vector<FmuVariable>& a, const std::vector<FmuVariable>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].name != b[i].name || a[i].causality != b[i].causality) return false;
  return true;
}

}  // namespace

FmuInstance::FmuInstance(const fs::path& resources, WarningSink warn) : warn_(std::move(warn)) {
  // The mesh builtins (mesh_volume, ...) of the multibody library, once per process.
  static std::once_flag registered;
  std::call_once(registered, [] { multibody::register_multibody_builtins(graph::builtin_registry()); });
  model_file_ = model_file_in(resources);
  load_options_.library_path.push_back(resources / kLibraryFolder);
  defaults_ = std::make_unique<dae::System>(graph::load_model(model_file_, load_options_).system);
  variables_ = fmu_variables(*defaults_);
  guid_ = fmu_guid(defaults_->name, variables_);
  for (const auto& in : defaults_->inputs) inputs_.push_back(in.initial);
}

FmuInstance::~FmuInstance() = default;

const FmuVariable& FmuInstance::variable(std::uint32_t vr) const {
  if (vr >= variables_.size())
    throw std::runtime_error("found value reference " + std::to_string(vr) + ", expected one below " +
                             std::to_string(variables_.size()));
  return variables_[vr];
}

void FmuInstance::setup_experiment(std::optional<double> tolerance, double start, std::optional<double> stop) {
  if (phase_ != Phase::Instantiated)
    throw std::runtime_error("found fmi2SetupExperiment after initialisation began, expected it before");
  if (tolerance && !(*tolerance > 0.0 && std::isfinite(*tolerance)))
    throw std::runtime_error("found tolerance " + fmt(*tolerance) + ", expected a positive number");
  if (!std::isfinite(start)) throw std::runtime_error("found start time " + fmt(start) + ", expected a number");
  if (stop && !(*stop >= start))
    throw std::runtime_error("found stop time " + fmt(*stop) + ", expected one at or after the start " + fmt(start));
  tolerance_ = tolerance;
  start_ = start;
  stop_ = stop;
}

void FmuInstance::enter_initialization() {
  if (phase_ != Phase::Instantiated)
    throw std::runtime_error("found fmi2EnterInitializationMode twice, expected it once after instantiation");
  phase_ = Phase::Initialization;
}

void FmuInstance::exit_initialization() {
  if (phase_ != Phase::Initialization)
    throw std::runtime_error("found fmi2ExitInitializationMode outside initialisation mode");
  if (!sim_) build();
  phase_ = Phase::Stepping;
}

solve::SolverOptions FmuInstance::solver_options() const {
  // The model's run settings, as `bondsim run` takes them (cli/run_settings.cpp), with
  // the importer's tolerance as rtol and its stop time as IDA's.
  const dae::RunDefaults& d = model_->dae().defaults;
  solve::SolverOptions o;
  o.t_start = start_;
  o.t_end = stop_ ? *stop_ : std::numeric_limits<double>::infinity();
  o.rtol = tolerance_ ? *tolerance_ : d.rtol.value_or(1e-6);
  o.atol = d.atol.value_or(1e-8);
  o.max_step = d.max_step;
  // The output interval only scales the first step after a (re)start.
  if (d.output_interval)
    o.output_interval = *d.output_interval;
  else if (d.t_end)
    o.output_interval = *d.t_end / 1000.0;
  else if (stop_ && *stop_ > start_)
    o.output_interval = (*stop_ - start_) / 1000.0;
  else
    o.output_interval = 1e-3;
  return o;
}

void FmuInstance::build() {
  try {
    std::unique_ptr<dae::System> changed;
    if (!parameters_.empty()) {
      graph::LoadOptions opts = load_options_;
      for (const auto& [vr, v] : parameters_) opts.parameter_overrides[variables_[vr].name] = v;
      changed = std::make_unique<dae::System>(graph::load_model(model_file_, opts).system);
      if (!same_names(fmu_variables(*changed), variables_))
        throw SourceError(SourceLoc{model_file_.string(), 0, 0},
                          "found parameter values that change the model's variables, expected the variables "
                          "of the model description");
    }
    model_ = std::make_unique<dae::CompiledDae>(dae::analyse(changed ? *changed : *defaults_));
    for (const auto& w : model_->dae().warnings) warn_(w);
    sim_ = std::make_unique<solve::Simulator>(*model_, solver_options());
    auto in = sim_->inputs();
    for (std::size_t i = 0; i < in.size(); ++i)
      if (model_->dae().inputs[i].external) in[i] = inputs_[i];
    sim_->start();
    for (const auto& w : sim_->warnings()) warn_(w);
  } catch (...) {
    sim_.reset();
    model_.reset();
    phase_ = Phase::Failed;
    throw;
  }
}

void FmuInstance::do_step(double t, double h) {
  if (phase_ != Phase::Stepping)
    throw std::runtime_error(phase_ == Phase::Failed ? "found fmi2DoStep after a failure, expected fmi2Reset first"
                                                     : "found fmi2DoStep outside step mode");
  const double now = sim_->time();
  if (!(std::fabs(t - now) <= 1e-9 * (1.0 + std::fabs(now))))
    throw std::runtime_error("found communication point " + fmt(t) + " s, expected the FMU's time " + fmt(now) + " s");
  if (!(h > 0.0) || !std::isfinite(h))
    throw std::runtime_error("found communication step " + fmt(h) + " s, expected a positive number");
  try {
    sim_->advance_to(t + h);
  } catch (...) {
    phase_ = Phase::Failed;
    throw;
  }
}

void FmuInstance::terminate() {
  if (phase_ != Phase::Stepping && phase_ != Phase::Failed)
    throw std::runtime_error("found fmi2Terminate outside step mode");
  phase_ = Phase::Terminated;
}

void FmuInstance::reset() {
  sim_.reset();
  model_.reset();
  parameters_.clear();
  inputs_.clear();
  for (const auto& in : defaults_->inputs) inputs_.push_back(in.initial);
  tolerance_.reset();
  stop_.reset();
  start_ = 0.0;
  phase_ = Phase::Instantiated;
}

double FmuInstance::get_real(std::uint32_t vr) {
  const FmuVariable& v = variable(vr);
  switch (v.causality) {
    case Causality::Input: return inputs_[v.index];
    case Causality::Parameter: {
      const auto it = parameters_.find(vr);
      return it != parameters_.end() ? it->second : v.start;
    }
    case Causality::Output:
      if (phase_ == Phase::Instantiated)
        throw std::runtime_error("found a read of output " + v.name + " before initialisation, expected it after");
      if (phase_ == Phase::Failed) throw std::runtime_error("found a read of output " + v.name + " after a failure");
      if (!sim_) build();
      return sim_->outputs()[v.index];
  }
  return 0.0;
}

void FmuInstance::set_real(std::uint32_t vr, double value) {
  const FmuVariable& v = variable(vr);
  if (!std::isfinite(value))
    throw std::runtime_error("found " + fmt(value) + " for " + v.name + ", expected a finite number");
  switch (v.causality) {
    case Causality::Output:
      throw std::runtime_error("found a value for output " + v.name + ", expected values of inputs and parameters only");
    case Causality::Parameter:
      if (phase_ != Phase::Instantiated && phase_ != Phase::Initialization)
        throw std::runtime_error("found a value for parameter " + v.name +
                                 " after initialisation, expected parameters before fmi2ExitInitializationMode "
                                 "(the model is compiled with them)");
      parameters_[vr] = value;
      sim_.reset();  // read in initialisation mode: built again with this value
      model_.reset();
      return;
    case Causality::Input:
      if (inputs_[v.index] == value) return;
      inputs_[v.index] = value;
      if (sim_) {
        sim_->inputs()[v.index] = value;
        sim_->inputs_changed();
      }
      return;
  }
}

FmuInstance::State FmuInstance::get_state() const {
  if (!sim_ || phase_ != Phase::Stepping)
    throw std::runtime_error("found fmi2GetFMUstate outside step mode, expected it after initialisation");
  return sim_->snapshot();
}

void FmuInstance::set_state(const State& s) {
  if (!sim_ || (phase_ != Phase::Stepping && phase_ != Phase::Failed))
    throw std::runtime_error("found fmi2SetFMUstate outside step mode, expected it after initialisation");
  sim_->restore(s);
  for (const auto& v : variables_)
    if (v.causality == Causality::Input) inputs_[v.index] = s.inputs[v.index];
  phase_ = Phase::Stepping;
}

}  // namespace bondsim::fmi
