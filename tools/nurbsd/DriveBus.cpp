#include "tools/nurbsd/DriveBus.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "hal/CanBusSpec.hpp"
#include "interp/ProgramPathSource.hpp"

namespace nurbsd::daemon {

DriveBus open_socketcan_bus(const machine::MachineFile&, const BusSpec& bus) {
  if (bus.kind == BusSpec::Kind::sim)
    throw std::runtime_error(
        "--bus sim: this nurbsd drives real buses only; simulated drives are in nurbsd-sim (same options)");
  return {hal::open_can_bus("socketcan:" + bus.interface).bus, nullptr};
}

std::vector<double> power_on_joints(const machine::MachineFile& machine) {
  const kinematics::Kinematics& k = *machine.kinematics.kinematics;
  const Eigen::Vector3d position = interp::start_position(machine.interpreter);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = machine.kinematics.tool_orientation.toRotationMatrix();
  pose.translation() = position;
  kinematics::JointVector q = kinematics::JointVector::Zero(k.joint_count());
  if (const kinematics::IkResult r = k.inverse(pose, kinematics::JointVector::Zero(k.joint_count()), q); !r)
    throw std::runtime_error(fmt::format("{}: the start position ({:.3f}, {:.3f}, {:.3f}) mm is out of reach: {}",
                                         machine.path.string(), position.x(), position.y(), position.z(),
                                         kinematics::describe(r, k)));
  std::vector<double> out;
  for (int j = 0; j < k.joint_count(); ++j)
    out.push_back(kinematics::to_user_units(k.joints()[std::size_t(j)], q[j]));
  return out;
}

}  // namespace nurbsd::daemon
