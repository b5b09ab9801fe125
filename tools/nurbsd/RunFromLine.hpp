#pragma once
// Run from line N of a loaded G-code program (a KRL program's: KrlRunFromLine.hpp): the lines before N are interpreted (nothing moves)
// for the modal state they leave and the point where line N starts; the program then runs as two
// jobs from where the machine stands:
//   approach  gantry: up to the top of Z's soft travel, across in X and Y, down to the point (G1);
//             robot: a PTP to the point with the machine's tool orientation
//   program   lines 1..N-2 blank, line N-1 the reconstructed modal state (units, distance mode,
//             plane, work and tool offsets, G61/G64 P, feed), lines N.. as written: every line
//             keeps its number, so setpoints and errors name the program's own lines.
// Both are validated (dry run) before anything moves; the summary says what the approach does.
#include <Eigen/Core>
#include <optional>
#include <string>

#include "tools/machine-file/MachineFile.hpp"
#include "tools/nurbsd/ProgramPath.hpp"

namespace nurbsd::daemon {

struct RunFromLine {
  ProgramText approach;
  ProgramText program;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // machine coordinates where line N starts
  std::optional<kinematics::JointVector> joints;    // a robot's joints there (KRL); empty: the inverse of point
  std::string approach_summary;                     // "up to Z -5.000, across to X 350.000 Y 300.000, down to Z -75.000"
  std::string error;

  bool ok() const { return error.empty(); }
};

// The tool an M6 before the line loaded (the full run's, at the line): the approach begins with its
// change (the job stands at rest, "change to tool N", until the operator resumes, as at the M6 itself:
// the tool may be in the spindle already), and the program from the line is told it is in the
// spindle (LinuxCNC's M61 Q on the modal line), so its G43 without H, its #5400 and a later M6 to it
// are as in the full run.
void restore_tool_change(RunFromLine& r, int line, int tool);

// started_at: where the program's own run would have started (machine coordinates).
RunFromLine run_from_line(const ProgramText& program, int line, const machine::MachineFile& machine,
                          const Eigen::Vector3d& started_at);

}  // namespace nurbsd::daemon
