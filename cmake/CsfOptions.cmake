# Build-wide options: warnings, warnings-as-errors in CI, sanitizers, ccache.

# CI sets CI=true; there every warning is an error. Locally warnings stay warnings.
if(DEFINED ENV{CI} AND NOT "$ENV{CI}" STREQUAL "" AND NOT "$ENV{CI}" STREQUAL "false")
  set(_csf_werror_default ON)
else()
  set(_csf_werror_default OFF)
endif()
option(CSF_WERROR "Treat warnings as errors" ${_csf_werror_default})
set(CSF_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")

# Interface target carrying the project's warning flags; every csf target links it.
add_library(csf_warnings INTERFACE)
target_compile_options(csf_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                              -Wold-style-cast -Woverloaded-virtual)
if(CSF_WERROR)
  target_compile_options(csf_warnings INTERFACE -Werror)
endif()

if(CSF_SANITIZE)
  add_compile_options(-fsanitize=${CSF_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${CSF_SANITIZE})
endif()

if(CSF_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CSF_BUILD_FUZZERS needs clang: -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Every library is instrumented for coverage; only the fuzz targets link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_program(CSF_CCACHE ccache)
if(CSF_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CSF_CCACHE}")
endif()
