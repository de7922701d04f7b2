#include "csf/shipped_data.hpp"

#include "build_paths.hpp"
#include "kernel_location.hpp"

namespace csf {

namespace {

const char* source_dir(ShippedData data) {
  switch (data) {
    case ShippedData::networks:
      return CSF_SOURCE_DIR "/networks";
    case ShippedData::role_fields:
      return CSF_SOURCE_DIR "/fields/definitions";
    case ShippedData::strategy:
      return CSF_SOURCE_DIR "/plugins/strategy/data";
  }
  return CSF_SOURCE_DIR;
}

const char* installed_name(ShippedData data) {
  switch (data) {
    case ShippedData::networks:
      return "networks";
    case ShippedData::role_fields:
      return "fields";
    case ShippedData::strategy:
      return "strategy";
  }
  return "";
}

}  // namespace

std::filesystem::path shipped_data_dir(ShippedData data) {
  const std::filesystem::path lib_dir = detail::kernel_library_dir();
  // A kernel that cannot tell where it lies is taken for the build tree's.
  if (lib_dir.empty() || detail::kernel_in_build_tree()) return source_dir(data);
  return (lib_dir / CSF_DATA_FROM_LIBDIR / installed_name(data)).lexically_normal();
}

}  // namespace csf
