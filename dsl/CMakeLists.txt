# The behavior-network language: parser (PEGTL), diagnostics, checks, compiler, and the EBN
# engine it compiles to. A shared library: players and the csf command both use it.
find_package(pegtl REQUIRED)

add_library(csf_dsl SHARED
  src/source.cpp
  src/diagnostics.cpp
  src/parser.cpp
  src/loader.cpp
  src/checker.cpp
  src/network_parameters.cpp
  src/skills.cpp
  src/analysis.cpp
  src/compiler.cpp
  src/action_selection.cpp
  src/network.cpp
  src/evaluate.cpp
  src/engine.cpp
  src/formatter.cpp
  src/graph.cpp)
add_library(csf::dsl ALIAS csf_dsl)
target_include_directories(csf_dsl PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(csf_dsl
  PUBLIC csf::kernel
  PRIVATE taocpp::pegtl fmt::fmt nlohmann_json::nlohmann_json csf_warnings)
set_target_properties(csf_dsl PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  EXPORT_NAME dsl)
