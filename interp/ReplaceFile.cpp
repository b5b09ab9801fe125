#include "interp/ReplaceFile.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cerrno>
#include <cstring>

namespace nurbsd::interp {

namespace {

[[noreturn]] void fail_errno(const std::filesystem::path& file, const char* what) {
  throw ReplaceFileError(fmt::format("{}: cannot {}: {}", file.string(), what, std::strerror(errno)));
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

void replace_file(const std::filesystem::path& file, const std::string& text) {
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
  if (::close(fd) != 0) {
    ::unlink(temporary.c_str());
    fail_errno(temporary, "close");
  }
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
