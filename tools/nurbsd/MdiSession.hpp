#pragma once
// MDI as a controller keeps it: each `mdi` command's lines (separated by '|') run as a small
// program from where the machine stands, and the modal state they leave (G-code: units, distance
// mode, plane, work offset, tool length offset, path mode, motion mode, feed; KRL: the $ system variables
// assigned) holds for the next MDI command. The modal state is carried as a first line (G-code)
// or the lines after DEF (KRL), so the interpreter validates MDI exactly as it validates LOAD;
// error positions are given in the operator's lines (mdi:LINE:COL).
#include <map>
#include <string>
#include <vector>

#include "tools/nurbsd/ProgramPath.hpp"

namespace nurbsd::daemon {

class MdiSession {
 public:
  explicit MdiSession(bool krl) : krl_(krl) {}

  // The program for `lines`; empty `error` when the lines can be split.
  struct Program {
    ProgramText program;
    std::string error;
  };
  Program program(const std::string& lines) const;
  // An interpreter or dry-run error of program(lines), with its line number in the operator's lines.
  std::string locate(const std::string& error) const;
  // `lines` ran: their modal settings hold for the next MDI command.
  void accept(const std::string& lines);
  // The modal state as it is carried ("" at first), the motion mode included (G0..G3 without an
  // axis word do not move).
  std::string modal_text() const;
  // G41/G42 is in force after the lines accepted (it is not carried: a program, and so an MDI
  // command, ends it).
  bool cutter_comp_on() const;

 private:
  std::size_t carried_lines() const;

  bool krl_;
  std::map<std::string, std::string> groups_;  // G-code: modal group -> its words, e.g. "units" -> "G20"
  std::vector<std::string> assignments_;       // KRL: `$NAME = value` lines, the last per name
};

// The operator's lines of an MDI argument ('|'-separated), trimmed; blank ones dropped.
std::vector<std::string> mdi_lines(const std::string& argument);

}  // namespace nurbsd::daemon
