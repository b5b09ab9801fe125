#pragma once
// How a machine finds home, from its [homing] table: per joint a method (a CiA 402 homing method that
// the drive runs in homing mode 6, or "absolute": an absolute encoder's position is the machine's
// already), the position the home point gets, the speeds and acceleration of the search; the order
// in steps (the joints of one step home together: a gantry's two Y motors; Z first on a gantry, joint
// by joint on a robot); and whether start, MDI and jogs beyond the soft limits wait for it.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "kinematics/MachineKinematics.hpp"

namespace nurbsd::machine {

struct JointHoming {
  std::size_t joint = 0;
  std::optional<int> method;  // 0x6098; none: absolute encoder, nothing to run
  // Joint units of the machine file (mm or deg) and per second: what the home point reads afterwards
  // (none for an absolute encoder), and the search (0x6099:1 towards the switch, 0x6099:2 off it, 0x609A).
  double position = 0.0;
  double search_speed = 0.0;
  double zero_speed = 0.0;
  double acceleration = 0.0;
};

struct HomingPlan {
  bool required = false;
  std::vector<std::vector<std::size_t>> steps;  // joint indices, in order
  std::vector<JointHoming> joints;              // one per joint of the kinematics, by index
};

// [homing] of a machine file; none without it. Throws MachineFileError (file:line:col, key, what was
// expected) for an unknown joint, a joint missing from `order` or named twice, a bad method or speed.
std::optional<HomingPlan> read_homing_plan(const std::filesystem::path& file, const toml::table& root,
                                           const kinematics::MachineKinematics& kinematics);

}  // namespace nurbsd::machine
