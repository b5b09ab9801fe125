#include "interp/ParameterFile.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <string>

#include "interp/ParameterTable.hpp"

namespace nurbsd::interp {

namespace {

[[noreturn]] void fail_errno(const std::filesystem::path& file, const char* what) {
  throw ParameterFileError(fmt::format("{}: cannot {}: {}", file.string(), what, std::strerror(errno)));
}

void write_all(int fd, const std::string& text, const std::filesystem::path& file) {
  std::size_t done = 0;
  while (done < text.size()) {
    ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail_errno(file, "write");
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace

std::map<int, double> read_parameter_file(const std::filesystem::path& file) {
  std::map<int, double> parameters;
  std::ifstream in(file);
  if (!in) {
    if (!std::filesystem::exists(file)) return parameters;
    throw ParameterFileError(fmt::format("{}: cannot read it", file.string()));
  }
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::string_view s(line);
    if (auto hash = s.find('#'); hash != std::string_view::npos) s = s.substr(0, hash);
    auto skip = [&s] { while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1); };
    skip();
    if (s.empty()) continue;
    int index = 0;
    double value = 0;
    auto [after_index, ec1] = std::from_chars(s.data(), s.data() + s.size(), index);
    if (ec1 != std::errc() || !ParameterTable::valid(index))
      throw ParameterFileError(fmt::format("{}:{}: expected a parameter number from {} to {}", file.string(), number,
                                           ParameterTable::first, ParameterTable::last));
    s.remove_prefix(static_cast<std::size_t>(after_index - s.data()));
    skip();
    auto [after_value, ec2] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec2 != std::errc() || !std::isfinite(value))
      throw ParameterFileError(fmt::format("{}:{}: expected the value of #{}", file.string(), number, index));
    s.remove_prefix(static_cast<std::size_t>(after_value - s.data()));
    skip();
    if (!s.empty()) throw ParameterFileError(fmt::format("{}:{}: unexpected text after #{}'s value", file.string(), number, index));
    parameters[index] = value;
  }
  return parameters;
}

void write_parameter_file(const std::filesystem::path& file, const std::map<int, double>& parameters) {
  std::string text = "# nurbsd parameters kept between jobs (LinuxCNC numbering, mm): number value\n";
  for (const auto& [index, value] : parameters) text += fmt::format("{} {:.17g}\n", index, value);
  const std::filesystem::path temporary = file.string() + ".tmp";
  int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail_errno(temporary, "create");
  try {
    write_all(fd, text, temporary);
    if (::fsync(fd) != 0) fail_errno(temporary, "flush");
  } catch (...) {
    ::close(fd);
    ::unlink(temporary.c_str());
    throw;
  }
  if (::close(fd) != 0) fail_errno(temporary, "close");
  if (::rename(temporary.c_str(), file.c_str()) != 0) {
    ::unlink(temporary.c_str());
    fail_errno(file, "replace");
  }
  // The rename itself is on the disk only once the folder is.
  std::filesystem::path folder = file.parent_path().empty() ? "." : file.parent_path();
  int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

}  // namespace nurbsd::interp
