#pragma once
// What a well-formed sample looks like (the bounds are those of nurbsd.idl). Anything a peer sends is checked against these bounds
// before it is used or logged: strings are bounded and free of control characters (no log
// injection), numbers are finite, the joint list is short.
#include <cstddef>
#include <string>

#include "hal/dds/DdsSamples.hpp"

namespace nurbsd::hal {

struct SampleLimits {
  static constexpr std::size_t machine_chars = 64;
  static constexpr std::size_t verb_chars = 16;
  static constexpr std::size_t argument_chars = 1024;
  static constexpr std::size_t client_chars = 128;
  static constexpr std::size_t text_chars = 1024;  // status and reply texts
  static constexpr std::size_t sender_chars = 256;
  static constexpr std::size_t joints = 32;
};

// Empty when `text` is at most `max_chars` bytes without control characters; else why not.
std::string text_problem(const char* field, const char* text, std::size_t max_chars);

// `text` cut to `max_chars` bytes with control characters replaced by spaces: what we send of
// texts we did not write ourselves (executor errors, file names).
std::string printable_text(const std::string& text, std::size_t max_chars);

// Empty when the sample is well formed; else the first reason it is not.
std::string command_problem(const CommandSample& command);
std::string reply_problem(const ReplySample& reply);
std::string status_problem(const StatusSample& status);

}  // namespace nurbsd::hal
