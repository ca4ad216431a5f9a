#pragma once
// The joints a model declares (`annotate joint (...)`, written by `bondsim import urdf`)
// read back from dae::System::annotations, for `bondsim info`.
//
// Fields: index (number: 1..n the independent joints, n+1.. the mimic joints), name
// (the URDF joint), type (revolute, continuous, prismatic), axis (3-vector, the joint
// frame), mimic_of (the leader's index, 0 for none), multiplier, offset, damping,
// friction, and where the URDF gives them lower, upper, effort, velocity.

#include <nlohmann/json.hpp>

#include "bondsim/dae/system.h"

namespace bondsim::multibody {

// [{"index", "name", "type", "axis": [x, y, z], "damping", "friction", "limit": {"lower",
// "upper", "effort", "velocity"} (when given), "mimic_of", "multiplier", "offset" (mimic
// joints only)}, ...] ordered by index.  Throws SourceError at an annotation that lacks a
// field or has one of the wrong kind.
nlohmann::ordered_json joints_json(const dae::System& sys);

// One line per joint, for people.
std::string joints_text(const nlohmann::ordered_json& joints);

}  // namespace bondsim::multibody
