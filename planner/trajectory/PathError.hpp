#pragma once
// A path the machine cannot follow, found while planning and before any motion: it leaves the
// workspace, crosses a joint's travel, needs an unbounded joint speed (a singularity) or a path
// acceleration the joints cannot give there. Carries the program line of the move, so that the
// tools can say file:line:col; the planner knows no file names.

#include <stdexcept>
#include <string>

namespace nurbsd::planner {

class PathError : public std::runtime_error {
 public:
  // joint: index of the joint named in the message, or -1.
  PathError(int line, int joint, const std::string& message)
      : std::runtime_error(message), line_(line), joint_(joint) {}

  int line() const { return line_; }
  int joint() const { return joint_; }

 private:
  int line_;
  int joint_;
};

}  // namespace nurbsd::planner
