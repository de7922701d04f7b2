#pragma once
// Where the running kernel library lies, and whether it is the build tree's: the anchor for the
// default plugin directory and the shipped data.
#include <filesystem>

namespace csf::detail {

/// The directory holding the loaded libcsf_kernel.so (empty if it cannot be told).
std::filesystem::path kernel_library_dir();

/// Whether `lib_dir` (kernel_library_dir()) is the build tree's own (not an installed copy).
bool is_build_tree_kernel_dir(const std::filesystem::path& lib_dir);

}  // namespace csf::detail
