#pragma once
// Run from line N of a loaded KRL program on a 6R robot: what a KUKA does for a block selection.
// The whole program is interpreted and planned from where the robot stands (the dry run with line N
// as its probe), so the state at line N ($BASE, $VEL, $ACC, $APO, $ORI_TYPE, variables, the last
// target that completes partial ones) is the interpreter's own, and so are the joints where the run
// stands when line N starts (the configuration, not only the pose). Then:
//   approach  a PTP to those joints at approach_share_pct % of every joint's speed and acceleration
//             (a KUKA's BCO run, too, is a PTP at reduced speed), validated like any program;
//   program   at rest there (the motion before line N ends exactly: no C_DIS into it), the full run's
//             own setpoints from line N; else (the full run blends into line N) the program from line N
//             from rest at the motion's programmed start (the corner the blend cut), the approach going
//             there: every line as written, the motions before N interpreted and not run
//             (ProgramText::krl_first_line), so line N's path is the one programmed.
// Refused with the reason (file:line:col) inside a SPLINE or NURBS block, before the first motion
// and after the last (interp/krl/KrlLineSelection.hpp).
#include <string>

#include "tools/machine-file/MachineFile.hpp"
#include "tools/machine-file/ProgramTrajectory.hpp"
#include "tools/nurbsd/ProgramDryRun.hpp"
#include "tools/nurbsd/ProgramPath.hpp"
#include "tools/nurbsd/RunFromLine.hpp"

namespace nurbsd::daemon {

inline constexpr double approach_share_pct = 10.0;

// Why line N of a KRL program cannot be selected; empty when it can (cheap: no planning).
std::string krl_line_refusal(const ProgramText& program, int line);

// full: the program's dry run from origin (where the robot stands) with `line` as its probe.
RunFromLine run_from_krl_line(const ProgramText& program, int line, const machine::MachineFile& machine,
                              const machine::ProgramTrajectory::Start& origin, const DryRun& full);

}  // namespace nurbsd::daemon
