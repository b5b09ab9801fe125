#include "tools/machine-file/KeptParameters.hpp"

#include "interp/ParameterFile.hpp"

namespace nurbsd::machine {

KeptParameters::KeptParameters(std::filesystem::path file) : file_(std::move(file)) {
  try {
    values_ = interp::read_parameter_file(file_);
  } catch (const interp::ParameterFileError& e) {
    error_ = e.what();
  }
}

std::string KeptParameters::error() const {
  std::lock_guard lock(mutex_);
  return error_;
}

std::map<int, double> KeptParameters::values() const {
  std::lock_guard lock(mutex_);
  return values_;
}

void KeptParameters::replace(const std::map<int, double>& values) {
  std::lock_guard lock(mutex_);
  if (!error_.empty()) throw interp::ParameterFileError(error_ + " (not replaced: fix or remove the file)");
  interp::write_parameter_file(file_, values);
  values_ = values;
}

}  // namespace nurbsd::machine
