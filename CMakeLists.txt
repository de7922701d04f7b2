cmake_minimum_required(VERSION 3.25)
project(csf VERSION 0.1.0 DESCRIPTION "Framework for teams of autonomous soccer robots (CS Freiburg design)"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(CsfOptions)        # warnings, sanitizers, ccache
include(CsfPlugin)         # csf_add_plugin(), shared with the installed package

option(CSF_BUILD_TESTS "Build the GoogleTest suites" ON)
option(CSF_BUILD_BENCH "Build the Google Benchmark suites" ON)
option(CSF_BUILD_EXAMPLES "Build examples/ in the tree as well" ON)
option(CSF_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang only)" OFF)

# Where in-tree plugins land; the loader searches here by default (see kernel/src/plugin_search_path.cpp).
set(CSF_BUILD_PLUGIN_DIR "${CMAKE_BINARY_DIR}/plugins")
set(CSF_INSTALL_PLUGIN_DIR "${CMAKE_INSTALL_LIBDIR}/csf/plugins")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)

if(CSF_BUILD_TESTS)
  enable_testing()
endif()

add_subdirectory(kernel)
add_subdirectory(dsl)
add_subdirectory(sim)
add_subdirectory(perception)
add_subdirectory(fields)
add_subdirectory(planning)
add_subdirectory(apps)
add_subdirectory(plugins)

if(CSF_BUILD_EXAMPLES)
  add_subdirectory(examples/hello_skill)
endif()

if(CSF_BUILD_TESTS)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(CSF_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

if(CSF_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

include(CsfPackage)
