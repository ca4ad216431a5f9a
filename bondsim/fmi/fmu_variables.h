#pragma once
// The FMI variables of a model (docs/fmi.md): its outputs (named as the CSV columns),
// its own inputs (`input NAME;` in the model) and its scalar parameters (by instance
// path, as --set names them), in that order; a variable's value reference is its
// position in the list.  The exporter writes modelDescription.xml from this list and the
// FMU builds the same list from the model it loads, so the two always agree; the GUID
// is a hash of the list, which fmi2Instantiate checks.

#include <cstdint>
#include <string>
#include <vector>

#include "bondsim/dae/system.h"

namespace bondsim::fmi {

enum class Causality { Output, Input, Parameter };

struct FmuVariable {
  std::string name;
  Causality causality = Causality::Output;
  // Output: index into System::outputs; Input: into System::inputs; Parameter: none.
  std::uint32_t index = 0;
  double start = 0.0;  // Input, Parameter: the model's value
  SourceLoc where;     // Output, Input: the declaration
};

// Throws SourceError for two variables of one name (an output column named as a
// parameter path).
std::vector<FmuVariable> fmu_variables(const dae::System& system);

// "{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}" from the model's name and its variables'
// names and causalities.
std::string fmu_guid(const std::string& model_name, const std::vector<FmuVariable>& variables);

const char* causality_name(Causality c);

}  // namespace bondsim::fmi
