#include "csf/shipped_data.hpp"

#include "build_paths.hpp"
#include "kernel_location.hpp"

namespace csf {

namespace {

// Where each kind of data lies in the source tree, and its name under <prefix>/share/csf.
struct Location {
  const char* source;
  const char* installed;
};

Location location(ShippedData data) {
  switch (data) {
    case ShippedData::networks:
      return {CSF_SOURCE_DIR "/networks", "networks"};
    case ShippedData::role_fields:
      return {CSF_SOURCE_DIR "/fields/definitions", "fields"};
    case ShippedData::strategy:
      return {CSF_SOURCE_DIR "/plugins/strategy/data", "strategy"};
  }
  return {CSF_SOURCE_DIR, ""};
}

}  // namespace

std::filesystem::path shipped_data_dir(ShippedData data) {
  const std::filesystem::path lib_dir = detail::kernel_library_dir();
  // A kernel that cannot tell where it lies is taken for the build tree's.
  const Location where = location(data);
  if (lib_dir.empty() || detail::is_build_tree_kernel_dir(lib_dir)) return where.source;
  return (lib_dir / CSF_DATA_FROM_LIBDIR / where.installed).lexically_normal();
}

}  // namespace csf
