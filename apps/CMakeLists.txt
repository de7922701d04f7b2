add_subdirectory(match)

# The csf command. CLI11 is slow to compile: only main.cpp includes it; each subcommand is a
# plain function in its own file.
add_executable(csf
  src/main.cpp
  src/plugins_command.cpp
  src/config_command.cpp
  src/network_tools.cpp
  src/lint_command.cpp
  src/ebn_eval_command.cpp
  src/fmt_command.cpp
  src/graph_command.cpp
  src/sim_command.cpp
  src/fuse_command.cpp
  src/fuse_pictures.cpp
  src/field_command.cpp
  src/match_command.cpp
  src/match_series.cpp
  src/report_command.cpp)
target_link_libraries(csf PRIVATE csf::match csf::kernel csf::dsl csf::sim csf::perception csf::fields CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt csf_warnings)
# `csf match` and `csf field render` read the shipped networks and field definitions
# (csf::shipped_data_dir) unless told otherwise.
set_target_properties(csf PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS csf RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
