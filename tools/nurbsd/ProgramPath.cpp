#include "tools/nurbsd/ProgramPath.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>

namespace nurbsd::daemon {

namespace fs = std::filesystem;

namespace {

class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }

 private:
  int fd_;
};

bool inside(const fs::path& file, const fs::path& directory) {
  const fs::path rel = file.lexically_relative(directory);
  return !rel.empty() && *rel.begin() != ".." && rel != ".";
}

ProgramRead refused(std::string_view name, std::string why) {
  return {{std::string(name), {}, {}}, fmt::format("program '{}': {}", name, why)};
}

}  // namespace

ProgramPath::ProgramPath(const fs::path& directory) {
  std::error_code ec;
  directory_ = fs::canonical(directory, ec);
  if (ec || !fs::is_directory(directory_)) {
    throw std::runtime_error(fmt::format("program directory {}: not an existing directory", directory.string()));
  }
}

ProgramRead ProgramPath::read(std::string_view relative) const {
  if (relative.empty()) return refused(relative, "no path given");
  const fs::path given(relative);
  if (given.is_absolute()) return refused(relative, "absolute paths are refused: give a path relative to the program directory");
  for (const fs::path& part : given) {
    if (part == "..") return refused(relative, "'..' is refused: give a path inside the program directory");
  }
  const fs::path candidate = directory_ / given;
  // Checked before opening, so nothing outside is ever opened, and again on the open file.
  std::error_code ec;
  const fs::path resolved = fs::canonical(candidate, ec);
  if (ec) return refused(relative, ec.message());
  if (!inside(resolved, directory_)) return refused(relative, "leads outside the program directory");

  const FileDescriptor fd(::open(candidate.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK));
  if (fd.get() < 0) return refused(relative, std::strerror(errno));

  const fs::path real = fs::read_symlink(fmt::format("/proc/self/fd/{}", fd.get()), ec);
  if (ec) return refused(relative, "cannot tell where it leads: " + ec.message());
  if (!inside(real, directory_)) return refused(relative, "leads outside the program directory");

  struct stat info {};
  if (::fstat(fd.get(), &info) != 0) return refused(relative, std::strerror(errno));
  if (!S_ISREG(info.st_mode)) return refused(relative, "not a regular file");
  if (static_cast<std::size_t>(info.st_size) > max_program_bytes) {
    return refused(relative, fmt::format("larger than {} bytes", max_program_bytes));
  }

  std::string text(static_cast<std::size_t>(info.st_size), '\0');
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t got = ::read(fd.get(), text.data() + done, text.size() - done);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) return refused(relative, std::strerror(errno));
    if (got == 0) break;  // shrank while we read: take what is there
    done += static_cast<std::size_t>(got);
  }
  text.resize(done);
  return {{std::string(relative), real, std::move(text)}, {}};
}

}  // namespace nurbsd::daemon
