#include "interp/ProgramFiles.hpp"

namespace nurbsd::interp {

ProgramFiles::ProgramFiles(std::istream& program, std::string file_name) {
  files_.push_back(File{std::make_shared<const std::string>(std::move(file_name)), nullptr,
                        std::make_unique<ProgramReader>(program)});
}

void ProgramFiles::seek(const ProgramMark& mark) {
  current_ = static_cast<std::size_t>(mark.file);
  // Back into a file where its reader stands (a return from another file, or the entry into the
  // subroutine just found): nothing to seek.
  ProgramReader& r = reader();
  if (r.mark().offset == mark.offset && r.mark().line == mark.line) return;
  r.seek(mark);
}

bool ProgramFiles::open(const std::filesystem::path& file) {
  const std::string name = file.string();
  for (std::size_t i = 1; i < files_.size(); ++i) {
    if (*files_[i].name != name) continue;
    current_ = i;
    files_[i].reader->seek(ProgramMark{});
    return true;
  }
  auto stream = std::make_unique<std::ifstream>(file);
  if (!*stream) return false;
  auto reader = std::make_unique<ProgramReader>(*stream);
  files_.push_back(File{std::make_shared<const std::string>(name), std::move(stream), std::move(reader)});
  current_ = files_.size() - 1;
  return true;
}

}  // namespace nurbsd::interp
