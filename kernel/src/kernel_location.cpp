#include "kernel_location.hpp"

#include <dlfcn.h>

#include <system_error>

#include "build_paths.hpp"
#include "csf/plugin_loader.hpp"

namespace csf::detail {

std::filesystem::path kernel_library_dir() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&kernel_abi_version), &info) != 0 && info.dli_fname) {
    return std::filesystem::path(info.dli_fname).parent_path();
  }
  return {};
}

bool is_build_tree_kernel_dir(const std::filesystem::path& lib_dir) {
  std::error_code ec;
  return !lib_dir.empty() && std::filesystem::equivalent(lib_dir, CSF_BUILD_KERNEL_DIR, ec);
}

}  // namespace csf::detail
