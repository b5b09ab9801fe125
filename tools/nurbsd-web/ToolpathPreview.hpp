#pragma once
// The toolpath a program will follow, for the page to draw before and while it runs: the one
// pipeline of the daemon's dry run and jobs (machine::ProgramTrajectory), sampled cycle by cycle and thinned
// to at most `max_points` (every segment's start and the last point kept, so corners stay).
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tools/machine-file/MachineFile.hpp"
#include "tools/nurbsd/ProgramPath.hpp"

namespace nurbsd::web {

struct PreviewPoint {
  Eigen::Vector3d machine;
  Eigen::Vector3d program;
  int line = 0;
  double s_mm = 0.0;  // along the path
};

struct ToolpathPreview {
  std::vector<PreviewPoint> points;
  double length_mm = 0.0;
  double duration_s = 0.0;
  std::string error;  // file:line:col when the program cannot be planned
};

ToolpathPreview plan_preview(const daemon::ProgramText& program, const machine::MachineFile& machine,
                             const Eigen::Vector3d& start_machine, std::size_t max_points = 4000);

}  // namespace nurbsd::web
