#pragma once
// Reading a joint trajectory from CSV, in the form the dynamics writes it:
//
//   t_s,q1_rad,q2_rad,...      (header: column names)
//   0,0.0,0.1,...              (one row per output time)
//
// The unit of each joint column is read from its name: q<k>_rad or q<k>_deg for a
// revolute joint, q<k>_mm for a prismatic one.  Columns are matched by name, in any
// order; other columns (velocities, probe outputs, ...) are ignored, as are blank lines
// and lines starting with '#'.  Every error is reported as
// `FILE:LINE:COL: error: <what was found>, expected <what>`.

#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

#include "visual/render/sequence/trajectory.h"
#include "visual/scene/scene.h"

namespace bondsim::visual {

// what() is the whole "FILE:LINE:COL: error: ..." line; the parts are kept for callers
// that print diagnostics their own way.
struct TrajectoryCsvError : std::runtime_error {
  TrajectoryCsvError(std::string file_name, std::size_t line_number, std::size_t column_number,
                     std::string text)
      : std::runtime_error(file_name + ":" + std::to_string(line_number) + ":" +
                           std::to_string(column_number) + ": error: " + text),
        file(std::move(file_name)), line(line_number), column(column_number), message(std::move(text)) {}
  std::string file;
  std::size_t line;
  std::size_t column;
  std::string message;  // "<what was found>, expected <what>"
};

// `joints` gives the type of joint 1, 2, ... (the scene's); values come back in the
// scene's units (rad, mm).
Trajectory parse_trajectory_csv(std::string_view text, const std::string& file_name,
                                std::span<const JointType> joints);

// Reads the file; an unreadable file is a TrajectoryCsvError naming it.
Trajectory load_trajectory_csv(const std::filesystem::path& path, std::span<const JointType> joints);

}  // namespace bondsim::visual
