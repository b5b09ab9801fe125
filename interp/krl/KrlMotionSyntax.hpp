#pragma once
// What every KRL path motion shares, in and out of SPLINE/NURBS blocks: its preconditions, and what
// may follow its target (C_DIS, `, CA angle`).

#include <optional>

#include "interp/krl/KrlTargets.hpp"
#include "interp/krl/KrlTokenCursor.hpp"
#include "interp/krl/RobotBlock.hpp"

namespace nurbsd::interp::krl {

// $VEL.CP must be set; needs_position: the motion starts from a Cartesian position.
void require_path_settings(const KrlTokenCursor& c, const KrlToken& head, const char* motion, bool needs_position,
                           const RobotModal& modal, const KrlTargets& targets);

// C_DIS: true; the other KUKA approximations are errors.
bool take_approximation(KrlTokenCursor& c);

// `, CA angle` after a CIRC/SCIRC target.
std::optional<double> take_circular_angle(KrlTokenCursor& c);

}  // namespace nurbsd::interp::krl
