#include "tools/nurbsd-web/ToolpathPreview.hpp"

#include <sstream>

#include <fmt/format.h>

#include "planner/trajectory/PathError.hpp"
#include "tools/machine-file/ProgramTrajectory.hpp"

namespace nurbsd::web {

namespace {

std::vector<PreviewPoint> thinned(const std::vector<PreviewPoint>& all, std::size_t max_points) {
  if (all.size() <= max_points || max_points < 2) return all;
  const std::size_t stride = (all.size() + max_points - 1) / max_points;
  std::vector<PreviewPoint> kept;
  kept.reserve(max_points + 64);
  for (std::size_t i = 0; i < all.size(); ++i) {
    const bool new_line = i > 0 && all[i].line != all[i - 1].line;
    if (i % stride == 0 || new_line || i + 1 == all.size()) kept.push_back(all[i]);
  }
  return kept;
}

}  // namespace

ToolpathPreview plan_preview(const daemon::ProgramText& program, const machine::MachineFile& machine,
                             const Eigen::Vector3d& start_machine, std::size_t max_points) {
  ToolpathPreview preview;
  std::vector<PreviewPoint> all;
  try {
    std::istringstream text(program.text);
    machine::ProgramTrajectory motion(text, program.name, machine, {start_machine, std::nullopt});
    planner::PathSetpoint sp;
    while (motion.next(sp)) {
      all.push_back({sp.machine, sp.program, sp.line, sp.path.s});
      if (sp.last) preview.duration_s = sp.t;
    }
    preview.length_mm = motion.trajectory().planner().stats().path_length_mm;
  } catch (const planner::PathError& e) {
    preview.error = fmt::format("{}:{}:1: {}", program.name, e.line(), e.what());
    return preview;
  } catch (const std::exception& e) {
    preview.error = e.what();
    return preview;
  }
  preview.points = thinned(all, max_points);
  return preview;
}

}  // namespace nurbsd::web
