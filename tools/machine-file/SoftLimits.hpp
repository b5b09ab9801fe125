#pragma once
// Soft limits: per joint (a gantry's motors, named by their axis; a robot's joints) a travel
// tighter than the hard one, from [[joints]] soft_min / soft_max (mm or deg). Programs are
// checked against them at load and MDI, and jogs stop at them. A joint without them keeps its
// hard travel.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "kinematics/MachineKinematics.hpp"

namespace nurbsd::machine {

struct SoftLimit {
  double min = 0.0;  // rad or mm
  double max = 0.0;
  bool from_file = false;  // soft_min or soft_max given; else the hard travel
};

struct SoftLimitViolation {
  std::size_t joint = 0;
  double value = 0.0;  // rad or mm
  double bound = 0.0;  // the soft limit passed
};

class SoftLimits {
 public:
  SoftLimits() = default;
  // One per joint, in the kinematics' order (read by load_machine_file).
  explicit SoftLimits(std::vector<SoftLimit> joints) : joints_(std::move(joints)) {}

  const std::vector<SoftLimit>& joints() const { return joints_; }
  // Joint j's soft limits; its hard travel when the machine has none (a machine file read elsewhere).
  SoftLimit of(std::size_t j, const kinematics::Kinematics& k) const {
    if (j < joints_.size()) return joints_[j];
    return {k.joints()[j].min, k.joints()[j].max, false};
  }
  bool empty() const { return joints_.empty(); }
  // The first joint of q beyond its soft limits. A joint that stood beyond them at `start` may move
  // back towards them but not further out (a machine switched on outside its soft travel).
  std::optional<SoftLimitViolation> check(const kinematics::JointVector& q, const kinematics::JointVector& start) const;
  // "axis X (joint 'X') at 612.000 mm, beyond its soft limit 595.000 mm" (user units).
  std::string describe(const SoftLimitViolation& v, const kinematics::MachineKinematics& kinematics) const;

 private:
  std::vector<SoftLimit> joints_;
};

// The name an operator uses for joint j: a gantry motor's axis letter ("Y" for Y1 and Y2), a
// robot joint's name.
std::string axis_label(const kinematics::MachineKinematics& kinematics, std::size_t joint);

}  // namespace nurbsd::machine
