#pragma once
// One instance of a bondsim FMU (FMI 2.0 co-simulation), behind the C functions of
// fmi2_functions.cpp.  It parses the model shipped in the FMU's resources at
// construction, takes parameter and input values, builds and initialises the model when
// initialisation ends, and advances a stepwise Simulator across each communication step
// with the model's own tolerances (events included).  Every failure is an exception whose
// text is the model's FILE:LINE:COL message where there is one; the C layer turns it into
// fmi2Error and the logger.  Instances share nothing but the read-only builtin registry.

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bondsim/dae/compiled.h"
#include "bondsim/fmi/fmu_variables.h"
#include "bondsim/graph/load_model.h"
#include "bondsim/solve/simulator.h"

namespace bondsim::fmi {

// The model file's path inside resources/, in resources/bondsim-model.txt (written by
// `bondsim export fmu`); imports are also searched in resources/lib.
inline constexpr const char* kModelPointer = "bondsim-model.txt";
inline constexpr const char* kLibraryFolder = "lib";

class FmuInstance {
 public:
  // A warning for the importer's logger.
  using WarningSink = std::function<void(const std::string&)>;

  // Throws SourceError for a model error, std::runtime_error for missing resources.
  FmuInstance(const std::filesystem::path& resources, WarningSink warn);
  ~FmuInstance();
  FmuInstance(const FmuInstance&) = delete;
  FmuInstance& operator=(const FmuInstance&) = delete;

  const std::string& guid() const { return guid_; }
  const std::vector<FmuVariable>& variables() const { return variables_; }

  void setup_experiment(std::optional<double> tolerance, double start, std::optional<double> stop);
  void enter_initialization();
  void exit_initialization();
  void do_step(double t, double h);
  void terminate();
  void reset();

  double get_real(std::uint32_t vr);
  void set_real(std::uint32_t vr, double value);

  // The simulation state at the current communication point (after initialisation).
  using State = solve::Simulator::Snapshot;
  State get_state() const;
  void set_state(const State& s);

 private:
  enum class Phase { Instantiated, Initialization, Stepping, Terminated, Failed };
  const FmuVariable& variable(std::uint32_t vr) const;
  void build();  // the model with the parameters set, initialised
  solve::SolverOptions solver_options() const;

  std::filesystem::path model_file_;
  graph::LoadOptions load_options_;
  WarningSink warn_;
  std::unique_ptr<dae::System> defaults_;  // the model with its own parameter values
  std::vector<FmuVariable> variables_;
  std::string guid_;

  Phase phase_ = Phase::Instantiated;
  std::optional<double> tolerance_, stop_;
  double start_ = 0.0;
  std::map<std::uint32_t, double> parameters_;  // set by the importer, by value reference
  std::vector<double> inputs_;                  // System::inputs order
  std::unique_ptr<dae::CompiledDae> model_;
  std::unique_ptr<solve::Simulator> sim_;
};

}  // namespace bondsim::fmi
