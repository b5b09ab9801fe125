#pragma once
// Writes an object dictionary as a CiA 306 electronic data sheet (EDS, INI format), so that
// standard CANopen tools can talk to the simulated drive. machines/nurbsd-drive.eds is its output
// (`nurbs-drive-sim --write-eds`), and a unit test checks the shipped file against the dictionary.
#include <ostream>

#include "tools/nurbs-drive-sim/ObjectDictionary.hpp"

namespace nurbsd::drive_sim {

// What the EDS says of the device beside its dictionary.
struct EdsDevice {
  const char* file_name;
  const char* description;
  const char* product_name;
  unsigned product_number;
  const char* comment;  // one or more lines, each ending in '\n'
};

// The simulated CiA 402 drive (machines/nurbsd-drive.eds) and the CiA 401 I/O node (machines/nurbsd-io.eds).
const EdsDevice& drive_eds_device();
const EdsDevice& io_eds_device();

void write_eds(std::ostream& out, const ObjectDictionary& dictionary, const EdsDevice& device = drive_eds_device());

}  // namespace nurbsd::drive_sim
