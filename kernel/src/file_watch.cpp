#include "csf/file_watch.hpp"

#include <system_error>

namespace csf {

namespace {

// The modification time, or the minimum for a file that cannot be read (missing, no access):
// never throws, since a watched file may be mid-save.
std::filesystem::file_time_type stamp(const std::filesystem::path& file) {
  std::error_code ec;
  const auto time = std::filesystem::last_write_time(file, ec);
  return ec ? std::filesystem::file_time_type::min() : time;
}

}  // namespace

void FileWatch::watch(std::vector<std::filesystem::path> files) {
  files_ = std::move(files);
  rearm();
}

void FileWatch::rearm() {
  times_.clear();
  for (const auto& f : files_) times_.push_back(stamp(f));
}

bool FileWatch::changed() const {
  for (std::size_t i = 0; i < files_.size(); ++i) {
    if (stamp(files_[i]) != times_[i]) return true;
  }
  return false;
}

}  // namespace csf
