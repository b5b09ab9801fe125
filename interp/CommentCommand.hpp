#pragma once
// LinuxCNC's active comments: (MSG,text) shows text to the operator, (DEBUG,text) shows it with
// its parameters' values (#5, #<name>; a %d, %f or %.Nf before them picks the format),
// (PRINT,text) writes the same to the log, (ABORT,text) stops the program with text as the error.
// Any other comment is only a comment.

#include <string>
#include <string_view>

#include "interp/ParameterTable.hpp"

namespace nurbsd::interp {

enum class CommentKind { plain, message, debug, print, abort_program };

struct CommentCommand {
  CommentKind kind = CommentKind::plain;
  std::string text;  // after the comma, runs of spaces as one (as LinuxCNC reads them)
};

CommentCommand read_comment(std::string_view comment);

// The text of a DEBUG, PRINT or ABORT comment with its parameters' values written in; a named
// parameter nobody set reads ######.
std::string with_parameter_values(std::string_view text, const ParameterTable& parameters);

}  // namespace nurbsd::interp
