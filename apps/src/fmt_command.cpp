// csf fmt: rewrite network files in the canonical layout, or with --check only report the files
// that are not. A file is replaced through a temporary file in its directory and a rename, so a
// failure at any point leaves the original as it was. Exit 0 ok, 1 syntax errors or (--check)
// unformatted files, 2 unreadable or unwritable files.
#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "csf/dsl/formatter.hpp"
#include "network_tools.hpp"

namespace csf::app {

namespace {

namespace fs = std::filesystem;

// Reads a regular file whole; false (with the reason) otherwise.
bool read_file(const fs::path& file, std::string& text, std::string& error) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    error = std::strerror(errno);
    return false;
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    error = "not a regular file";
    ::close(fd);
    return false;
  }
  text.clear();
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      error = std::strerror(errno);
      ::close(fd);
      return false;
    }
    text.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return true;
}

bool write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

// Replaces `file` by `text`: temporary file in the same directory (same file system, so the
// rename is atomic), same permissions, flushed to disk, then renamed over the original. A
// symbolic link is followed, so the link stays a link. Returns an error message or "".
std::string replace_file(const fs::path& file, const std::string& text) {
  std::error_code ec;
  fs::path target = file;
  if (fs::is_symlink(file, ec)) target = fs::canonical(file, ec);
  if (ec) return fmt::format("cannot resolve '{}': {}", file.string(), ec.message());
  const fs::path directory = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  std::string name = (directory / ("." + target.filename().string() + ".csf-fmt-XXXXXX")).string();
  std::vector<char> temp(name.begin(), name.end());
  temp.push_back('\0');
  const int fd = ::mkstemp(temp.data());
  if (fd < 0)
    return fmt::format("cannot create a temporary file in '{}': {}", directory.string(),
                       std::strerror(errno));
  struct stat st {};
  bool ok = ::stat(target.c_str(), &st) != 0 || ::fchmod(fd, st.st_mode & 07777) == 0;
  ok = ok && write_all(fd, text) && ::fsync(fd) == 0;
  const int saved = errno;
  ok = (::close(fd) == 0) && ok;
  if (ok && ::rename(temp.data(), target.c_str()) == 0) return "";
  const std::string reason = std::strerror(ok ? errno : saved);
  ::unlink(temp.data());
  return fmt::format("cannot write '{}': {}", file.string(), reason);
}

}  // namespace

int fmt_command(const FmtOptions& options) {
  const dsl::RenderOptions render = terminal_render_options(STDERR_FILENO);
  int status = 0;
  for (const auto& file : options.files) {
    std::string text, error;
    if (!read_file(file, text, error)) {
      fmt::print(stderr, "error: cannot read '{}': {}\n", file.string(), error);
      status = 2;
      continue;
    }
    dsl::Diagnostics diagnostics;
    const std::optional<std::string> formatted = dsl::format_text(text, file.string(), diagnostics);
    if (!formatted) {
      // A file with syntax errors is left alone: its tree lacks what did not parse.
      for (const auto& d : diagnostics.items()) std::cerr << dsl::render(d, render);
      status = std::max(status, 1);
      continue;
    }
    if (*formatted == text) continue;
    if (options.check) {
      fmt::print("{}: not formatted\n", file.string());
      status = std::max(status, 1);
      continue;
    }
    if (const std::string problem = replace_file(file, *formatted); !problem.empty()) {
      fmt::print(stderr, "error: {}\n", problem);
      status = 2;
    }
  }
  std::fflush(stdout);
  return status;
}

}  // namespace csf::app
