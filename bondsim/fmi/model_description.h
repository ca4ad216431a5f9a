#pragma once
// modelDescription.xml of a co-simulation FMU (FMI 2.0) for a model and its variables
// (fmu_variables.h): outputs with the units of their column names, inputs and
// parameters with the model's values as start values, the model's run settings as the
// default experiment.

#include <optional>
#include <string>
#include <vector>

#include "bondsim/dae/system.h"
#include "bondsim/fmi/fmu_variables.h"

namespace bondsim::fmi {

struct DescriptionHeader {
  std::string model_identifier;  // the shared library's name: binaries/linux64/<id>.so
  std::string model_name;
  std::string guid;
  std::string description;
  std::optional<double> stop_time, tolerance, step_size;
};

std::string model_description_xml(const std::vector<FmuVariable>& variables, const DescriptionHeader& header);

}  // namespace bondsim::fmi
