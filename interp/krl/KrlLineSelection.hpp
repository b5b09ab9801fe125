#pragma once
// Whether a KRL program may be started at line N (a KUKA block selection), read off the interpreter's
// own blocks for the whole program: the line must lie between the program's first motion and its
// last, and not inside a multi-line motion (SPLINE ... ENDSPLINE, NURBS ... ENDNURBS), whose pieces
// are one motion planned together: select its first line instead. A CIRC's auxiliary point is on the
// CIRC's own line in this subset, so a CIRC is selected as a whole. Errors are file:line:col of line N.
#include <string>

namespace nurbsd::interp::krl {

struct KrlLineSelection {
  std::string error;     // empty: line N may be selected
  int first_motion = 0;  // the line of the program's first motion or wait
  int last_motion = 0;   // the first line of its last

  bool ok() const { return error.empty(); }
};

// Throws ProgramError for a program the interpreter refuses (LOAD has refused it before).
KrlLineSelection select_krl_line(const std::string& program, const std::string& name, int line);

}  // namespace nurbsd::interp::krl
