#pragma once
// A machine file that cannot be used: the message names the file, line:column, the key and what
// was expected.
#include <stdexcept>

namespace nurbsd::machine {

class MachineFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace nurbsd::machine
