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

add_executable(dsl_bench dsl_bench.cpp)
target_link_libraries(dsl_bench PRIVATE csf::dsl benchmark::benchmark_main csf_warnings)
target_compile_definitions(dsl_bench PRIVATE "CSF_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
set_target_properties(dsl_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_executable(sim_bench sim_bench.cpp)
target_link_libraries(sim_bench PRIVATE csf::sim benchmark::benchmark_main csf_warnings)
set_target_properties(sim_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_executable(perception_bench perception_bench.cpp)
target_link_libraries(perception_bench PRIVATE csf::perception benchmark::benchmark_main csf_warnings)
set_target_properties(perception_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# One localization update: line matching with the Kalman filter, and Monte-Carlo localization,
# on simulated scans.
add_executable(localization_bench line_localization_bench.cpp mcl_bench.cpp pole_lines_bench.cpp)
target_link_libraries(localization_bench PRIVATE csf::perception csf::sim benchmark::benchmark_main
                                                 csf_warnings)
set_target_properties(localization_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# `cmake --build --preset release --target bench`: runs every benchmark, JSON to stdout and to
# build/<preset>/bench/kernel_bench.json.
add_custom_target(bench
  COMMAND kernel_bench --benchmark_format=json
                       --benchmark_out=${CMAKE_BINARY_DIR}/bench/kernel_bench.json
  COMMAND dsl_bench --benchmark_format=json --benchmark_out=${CMAKE_BINARY_DIR}/bench/dsl_bench.json
  COMMAND sim_bench --benchmark_format=json --benchmark_out=${CMAKE_BINARY_DIR}/bench/sim_bench.json
  COMMAND perception_bench --benchmark_format=json
                           --benchmark_out=${CMAKE_BINARY_DIR}/bench/perception_bench.json
  COMMAND localization_bench --benchmark_format=json
                             --benchmark_out=${CMAKE_BINARY_DIR}/bench/localization_bench.json
  DEPENDS kernel_bench bench_plugin dsl_bench sim_bench perception_bench localization_bench
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  COMMENT "Running kernel_bench (results in ${CMAKE_BINARY_DIR}/bench/kernel_bench.json)"
  USES_TERMINAL
  VERBATIM)
