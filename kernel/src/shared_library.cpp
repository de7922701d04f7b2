#include <dlfcn.h>
#include <fmt/format.h>

#include <array>
#include <fstream>

#include "csf/plugin_loader.hpp"

namespace csf {

std::shared_ptr<SharedLibrary> SharedLibrary::open(const std::filesystem::path& file) {
  // Check the ELF header ourselves: dlopen's message for a text file ("invalid ELF header",
  // "file too short") is less clear, and a directory or FIFO must not reach dlopen at all.
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw Error(ErrorCode::plugin_not_a_library,
                fmt::format("{}: not a shared library (not a regular file)", file.string()));
  }
  std::ifstream in(file, std::ios::binary);
  std::array<char, 4> magic{};
  if (!in || !in.read(magic.data(), magic.size()) ||
      magic != std::array<char, 4>{0x7f, 'E', 'L', 'F'}) {
    throw Error(ErrorCode::plugin_not_a_library,
                fmt::format("{}: not a shared library (no ELF header)", file.string()));
  }
  dlerror();
  // RTLD_NODELETE: the code stays mapped after the last dlclose. Libraries a plugin uses keep
  // objects it created in their own process-wide caches (OMPL's SelfConfig map holds the
  // planner's validity checkers until exit); unmapping the plugin would leave them pointing at
  // nothing and crash the process at exit.
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
  if (handle == nullptr) {
    const char* reason = dlerror();
    throw Error(
        ErrorCode::plugin_open_failed,
        fmt::format("{}: cannot be loaded: {}", file.string(), reason ? reason : "unknown"));
  }
  return std::shared_ptr<SharedLibrary>(new SharedLibrary(file, handle));
}

SharedLibrary::~SharedLibrary() {
  if (handle_ != nullptr) dlclose(handle_);
}

void* SharedLibrary::symbol(const char* name) const {
  dlerror();
  return dlsym(handle_, name);
}

}  // namespace csf
