# The kernel: a shared library, so that every plugin and the executable share one
# representation registry, one logger and one set of kernel symbols.
add_library(csf_kernel SHARED
  src/error.cpp
  src/representation.cpp
  src/parameters.cpp
  src/component.cpp
  src/blackboard.cpp
  src/shared_library.cpp
  src/plugin_loader.cpp
  src/plugin_search_path.cpp
  src/kernel_location.cpp
  src/shipped_data.cpp
  src/registry.cpp
  src/schedule.cpp
  src/player.cpp
  src/clock.cpp
  src/cycle_runner.cpp
  src/cycle_stages.cpp
  src/log.cpp
  src/config.cpp
  src/transport.cpp
  src/in_process_bus.cpp
  src/suggest.cpp
  src/features.cpp
  src/file_watch.cpp
  src/model_registration.cpp
)
add_library(csf::kernel ALIAS csf_kernel)
target_include_directories(csf_kernel PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(csf_kernel PUBLIC cxx_std_20)
target_link_libraries(csf_kernel
  PUBLIC Eigen3::Eigen spdlog::spdlog
  PRIVATE tomlplusplus::tomlplusplus ${CMAKE_DL_LIBS} csf_warnings)
set_target_properties(csf_kernel PROPERTIES
  OUTPUT_NAME csf_kernel
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  EXPORT_NAME kernel)

# Paths the loader searches by default: the build tree's plugins (only while that tree exists)
# and the installed plugin directory relative to the installed library.
# <prefix>/share/csf seen from <prefix>/lib (or lib/<multiarch>): relative, so that
# `cmake --install --prefix` may choose the prefix.
file(RELATIVE_PATH CSF_DATA_FROM_LIBDIR "/prefix/${CMAKE_INSTALL_LIBDIR}"
     "/prefix/${CMAKE_INSTALL_DATADIR}/csf")
configure_file(src/build_paths.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/src/build_paths.hpp @ONLY)
configure_file(include/csf/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/csf/version.hpp @ONLY)
target_include_directories(csf_kernel PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/src)

# Reading TOML files into plain data with every problem at file:line:col (include/csf/
# toml_reader.hpp), for the file formats outside the kernel (scenarios, field definitions,
# scenes). Static and separate from csf_kernel so that toml++ stays out of the kernel's public
# API: only code that reads TOML links this and sees toml++.
add_library(csf_toml_reader STATIC src/toml_reader.cpp)
add_library(csf::toml_reader ALIAS csf_toml_reader)
target_compile_features(csf_toml_reader PUBLIC cxx_std_20)
target_link_libraries(csf_toml_reader
  PUBLIC csf::kernel tomlplusplus::tomlplusplus
  PRIVATE fmt::fmt csf_warnings)
set_target_properties(csf_toml_reader PROPERTIES EXPORT_NAME toml_reader)
add_subdirectory(testing)
