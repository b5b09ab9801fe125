#pragma once
// Program <-> machine coordinates as LinuxCNC's canonical layer computes them:
//   machine = Rz(rotation) * (program + axis offset) + work origin + tool offset
// where the work origin and its XY rotation belong to the selected coordinate system (G54..G59.3,
// set by G10 L2/L20), the axis offset is G92's or G52's, and the tool offset G43's. The offsets
// live in the numbered parameters LinuxCNC keeps them in (#5211.. G92, #5221.. G54, ...), in the
// machine's length unit (mm here; inches for LinuxCNC's standalone interpreter), so that the
// parameter file carries them from job to job.

#include <Eigen/Core>

#include "interp/ParameterTable.hpp"

namespace nurbsd::interp {

namespace parameter {
constexpr int g28_home = 5161;        // X Y Z of G28's stored position (machine, mm)
constexpr int g30_home = 5181;
constexpr int axis_offset_on = 5210;  // G92 in force (1) or suspended/cleared (0)
constexpr int axis_offset = 5211;     // X Y Z of G92 / G52
constexpr int system_number = 5220;   // 1 = G54 .. 9 = G59.3
constexpr int first_system = 5221;    // G54's X; system n starts at 5201 + 20 n
constexpr int rotation_slot = 9;      // R, degrees, after X Y Z A B C U V W
constexpr int tool_number = 5400;
constexpr int tool_offset = 5401;     // X Y Z offsets of the tool in the spindle (its table entry)
constexpr int tool_diameter = 5410;   // ... and its diameter
constexpr int position = 5420;        // X Y Z of the current position, program coordinates
constexpr int systems = 9;
constexpr int system_base(int n) { return first_system + 20 * (n - 1); }
}  // namespace parameter

class WorkCoordinates {
 public:
  WorkCoordinates(ParameterTable& parameters, double parameter_unit_mm)
      : parameters_(&parameters), unit_mm_(parameter_unit_mm) {}

  int system() const;  // 1..9
  void select(int system);
  Eigen::Vector3d origin(int system) const;
  double rotation_deg(int system) const;
  void set_origin(int system, const Eigen::Vector3d& origin);
  void set_rotation(int system, double degrees);

  bool axis_offset_on() const;
  Eigen::Vector3d axis_offset() const;  // zero while suspended (G92.2)
  void set_axis_offset(const Eigen::Vector3d& offset, bool on);
  Eigen::Vector3d stored_axis_offset() const;  // the parameters, also while suspended

  const Eigen::Vector3d& tool_offset() const { return tool_offset_; }
  void set_tool_offset(const Eigen::Vector3d& offset);

  // In the selected system, or in `system`.
  Eigen::Vector3d to_machine(const Eigen::Vector3d& program) const { return to_machine_in(system(), program); }
  Eigen::Vector3d to_program(const Eigen::Vector3d& machine) const { return to_program_in(system(), machine); }
  Eigen::Vector3d to_machine_direction(const Eigen::Vector3d& program) const {  // the rotation only
    return to_machine_direction_in(system(), program);
  }
  Eigen::Vector3d to_machine_in(int system, const Eigen::Vector3d& program) const;
  Eigen::Vector3d to_program_in(int system, const Eigen::Vector3d& machine) const;
  Eigen::Vector3d to_machine_direction_in(int system, const Eigen::Vector3d& program) const;
  Eigen::Vector3d to_program_direction_in(int system, const Eigen::Vector3d& machine) const;

  // machine - (what the planner calls program coordinates): with no rotation, exactly the
  // program's coordinates; see MotionBlock.hpp.
  Eigen::Vector3d translation() const { return origin(system()) + axis_offset(); }

 private:
  Eigen::Vector3d read3(int first) const;
  void write3(int first, const Eigen::Vector3d& v);

  ParameterTable* parameters_;
  double unit_mm_;
  Eigen::Vector3d tool_offset_ = Eigen::Vector3d::Zero();
};

}  // namespace nurbsd::interp
