# Kernel micro-benchmarks (Google Benchmark). See README.md for how to run them and what each
# one measures.

# A tiny plugin of our own for the load-time benchmarks; never installed, never on the default
# search path.
csf_add_plugin(NAME bench_plugin SOURCES bench_plugin.cpp
               OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/plugin NO_INSTALL)

add_executable(kernel_bench
  blackboard_bench.cpp
  schedule_bench.cpp
  player_cycle_bench.cpp
  plugin_load_bench.cpp)
target_link_libraries(kernel_bench PRIVATE csf::kernel benchmark::benchmark_main csf_warnings
                                           ${CMAKE_DL_LIBS})
target_compile_definitions(kernel_bench PRIVATE
  "CSF_BENCH_PLUGIN_PATH=\"$<TARGET_FILE:bench_plugin>\"")
add_dependencies(kernel_bench bench_plugin)
set_target_properties(kernel_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# csf_add_bench(NAME <name> SOURCES <files...> LIBS <targets...>): a Google Benchmark executable
# in build/<preset>/bin that `--target bench` runs, writing build/<preset>/bench/<name>.json.
set(CSF_BENCHES kernel_bench)
function(csf_add_bench)
  cmake_parse_arguments(B "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${B_NAME} ${B_SOURCES})
  target_link_libraries(${B_NAME} PRIVATE ${B_LIBS} benchmark::benchmark_main csf_warnings)
  set_target_properties(${B_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  set(CSF_BENCHES ${CSF_BENCHES} ${B_NAME} PARENT_SCOPE)
endfunction()

csf_add_bench(NAME dsl_bench SOURCES dsl_bench.cpp LIBS csf::dsl)
target_compile_definitions(dsl_bench PRIVATE "CSF_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
csf_add_bench(NAME sim_bench SOURCES sim_bench.cpp LIBS csf::sim)
csf_add_bench(NAME perception_bench SOURCES perception_bench.cpp LIBS csf::perception)
# One localization update: line matching with the Kalman filter, and Monte-Carlo localization,
# on simulated scans.
csf_add_bench(NAME localization_bench
              SOURCES line_localization_bench.cpp mcl_bench.cpp pole_lines_bench.cpp
              LIBS csf::perception csf::sim csf::localization_maps)
# fields/ geometry queries: free goal intervals and line of sight with 7 robots, rebounds.
csf_add_bench(NAME fields_geometry_bench SOURCES fields_geometry_bench.cpp LIBS csf_fields_geometry)
# fields/ potential fields: the preferred poses of the three field-player roles, 4 against 4.
csf_add_bench(NAME fields_bench SOURCES fields_bench.cpp LIBS csf_fields_potential)
target_compile_definitions(fields_bench PRIVATE CSF_FIELDS_DATA_DIR="${CSF_FIELDS_DATA_DIR}")
# planning/: one path query in a crowded scene (7 robots) per planner kind, median and p95.
csf_add_bench(NAME planning_bench SOURCES planning_bench.cpp LIBS csf::planning csf::sim)

# plugins/strategy/: one role-negotiation round for four players, and one eq. 16 utility.
csf_add_bench(NAME strategy_bench SOURCES strategy_bench.cpp LIBS csf_strategy_logic)

# `cmake --build --preset release --target bench`: runs every benchmark, JSON to stdout and to
# build/<preset>/bench/<name>.json.
set(bench_commands)
foreach(b ${CSF_BENCHES})
  list(APPEND bench_commands COMMAND ${b} --benchmark_format=json
                                     --benchmark_out=${CMAKE_BINARY_DIR}/bench/${b}.json)
endforeach()
add_custom_target(bench
  ${bench_commands}
  DEPENDS ${CSF_BENCHES} bench_plugin
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  COMMENT "Running ${CSF_BENCHES} (results in ${CMAKE_BINARY_DIR}/bench/)"
  USES_TERMINAL
  VERBATIM)

# A whole match (not Google Benchmark: one run printing JSON; `--target bench` does not run it):
# simulated seconds per wall second and one player cycle broken down by component.
add_executable(match_bench match_bench.cpp)
target_link_libraries(match_bench PRIVATE csf::match nlohmann_json::nlohmann_json csf_warnings)
target_compile_definitions(match_bench PRIVATE CSF_BUILD_PLUGIN_DIR="${CSF_BUILD_PLUGIN_DIR}"
                                               CSF_NETWORKS_DIR="${PROJECT_SOURCE_DIR}/networks")
add_dependencies(match_bench csf_all_plugins)
set_target_properties(match_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
