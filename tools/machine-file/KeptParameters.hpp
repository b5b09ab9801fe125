#pragma once
// The numbered parameters a machine keeps from job to job in its parameter file
// ([interpreter].parameter_file, LinuxCNC's var file): read once when the machine file is loaded,
// replaced (interp::write_parameter_file: whole or old, never half) after every job. Every program's
// interpreter on the machine starts from them (ProgramTrajectory::interpreter_at). Shared between
// the daemon thread that replaces them and the threads that plan, hence the lock.
#include <filesystem>
#include <map>
#include <mutex>
#include <string>

namespace nurbsd::machine {

class KeptParameters {
 public:
  // Reads `file` (absent: none kept yet). A damaged file is not an exception here: error() says
  // file:line, and whoever runs jobs refuses them rather than run them from zeros.
  explicit KeptParameters(std::filesystem::path file);

  const std::filesystem::path& file() const { return file_; }
  std::string error() const;
  std::map<int, double> values() const;
  // Writes them to the file, then keeps them. Throws interp::ParameterFileError (the old file and
  // values stand); refused while error() is set, so a damaged file is never overwritten unseen.
  void replace(const std::map<int, double>& values);

 private:
  std::filesystem::path file_;
  mutable std::mutex mutex_;
  std::map<int, double> values_;
  std::string error_;
};

}  // namespace nurbsd::machine
