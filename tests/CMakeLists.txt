include(GoogleTest)
add_subdirectory(plugins)

# The kernel's unit tests: one executable, to keep link time down.
add_executable(kernel_tests
  kernel/parameters_test.cpp
  kernel/parameter_binding_test.cpp
  kernel/representation_test.cpp
  kernel/loader_test.cpp
  kernel/schedule_test.cpp
  kernel/player_test.cpp
  kernel/cycle_runner_test.cpp
  kernel/config_test.cpp
  kernel/harness_test.cpp
  kernel/transport_test.cpp
  kernel/toml_reader_test.cpp
  kernel/cycle_stages_test.cpp
  kernel/file_watch_test.cpp
  kernel/shipped_data_test.cpp)
target_link_libraries(kernel_tests PRIVATE csf::kernel csf::toml_reader csf::testing GTest::gtest_main GTest::gmock csf_warnings)
target_include_directories(kernel_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(kernel_tests PRIVATE
  CSF_TEST_PLUGIN_DIR="${CSF_TEST_PLUGIN_DIR}"
  CSF_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(kernel_tests csf_test_plugins)
gtest_discover_tests(kernel_tests DISCOVERY_MODE PRE_TEST)

# The behavior-network language and engine.
find_package(rapidcheck REQUIRED)
add_executable(dsl_tests
  dsl/diagnostics_test.cpp
  dsl/action_selection_test.cpp
  dsl/formatter_test.cpp
  dsl/graph_test.cpp
  dsl/engine_test.cpp
  dsl/engine_properties_test.cpp)
target_link_libraries(dsl_tests PRIVATE csf::dsl GTest::gtest_main GTest::gmock rapidcheck rapidcheck_gtest csf_warnings)
target_include_directories(dsl_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(dsl_tests PRIVATE CSF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(dsl_tests DISCOVERY_MODE PRE_TEST)

# The shipped networks: they compile clean and pick the skill the paper would in hand-made states.
add_executable(network_tests networks/network_choice_test.cpp)
target_link_libraries(network_tests PRIVATE csf::dsl GTest::gtest_main nlohmann_json::nlohmann_json csf_warnings)
target_compile_definitions(network_tests PRIVATE CSF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(network_tests DISCOVERY_MODE PRE_TEST)

# The csf command, run as a user runs it.
add_executable(cli_tests apps/cli_test.cpp apps/lint_cli_test.cpp apps/sim_cli_test.cpp
  apps/fuse_cli_test.cpp
  apps/field_cli_test.cpp
  apps/match_cli_test.cpp
  apps/report_cli_test.cpp)
target_link_libraries(cli_tests PRIVATE csf::sim GTest::gtest_main nlohmann_json::nlohmann_json fmt::fmt csf_warnings)
target_include_directories(cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(cli_tests PRIVATE
  CSF_EXECUTABLE="$<TARGET_FILE:csf>"
  CSF_TEST_PLUGIN_DIR="${CSF_TEST_PLUGIN_DIR}"
  CSF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CSF_BUILD_PLUGIN_DIR="${CSF_BUILD_PLUGIN_DIR}")
add_dependencies(cli_tests csf csf_test_plugins hello_skill csf_all_plugins)
gtest_discover_tests(cli_tests DISCOVERY_MODE PRE_TEST)

# The installed package: install to a temporary prefix, then build and test examples/hello_skill
# against it with find_package(csf), so the packaging cannot rot.
add_test(NAME packaging.install_and_build_hello_skill
  COMMAND ${CMAKE_COMMAND}
    -DCSF_BINARY_DIR=${PROJECT_BINARY_DIR}
    -DCSF_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/packaging
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DSANITIZE=${CSF_SANITIZE}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/packaging/install_and_build_example.cmake)
set_tests_properties(packaging.install_and_build_hello_skill PROPERTIES TIMEOUT 600 LABELS packaging)

# The shipped networks stay in the canonical layout.
file(GLOB CSF_SHIPPED_NETWORKS ${PROJECT_SOURCE_DIR}/networks/*.ebn)
add_test(NAME networks.formatted COMMAND csf fmt --check ${CSF_SHIPPED_NETWORKS})
add_test(NAME networks.lint_clean COMMAND csf lint --werror ${CSF_SHIPPED_NETWORKS})

# The simulated world: field, ball, robots, kicker and flippers under Box2D.
add_executable(sim_tests sim/world_test.cpp sim/field_test.cpp sim/config_test.cpp
  sim/scenario_test.cpp
  sim/channel_test.cpp
  sim/sensors_laser_test.cpp
  sim/sensors_ball_test.cpp
  sim/sensors_goals_test.cpp
  sim/sensors_odometry_test.cpp
  sim/sensors_suite_test.cpp
  sim/referee_test.cpp
  sim/referee_ball_test.cpp
  sim/referee_game_state_test.cpp
  sim/render_test.cpp
  sim/team_host_test.cpp
  sim/field_frame_test.cpp
  sim/field_outline_test.cpp)
target_compile_definitions(sim_tests PRIVATE "CSF_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
target_compile_definitions(sim_tests PRIVATE CSF_SIM_SENSORS_PLUGIN="$<TARGET_FILE:csf_sim_sensors>")
add_dependencies(sim_tests csf_sim_sensors)
target_link_libraries(sim_tests PRIVATE csf::sim GTest::gtest_main GTest::gmock nlohmann_json::nlohmann_json
                                        csf_warnings)
target_include_directories(sim_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(sim_tests DISCOVERY_MODE PRE_TEST)

# The perception math of the global sensor integration: ball observation, Kalman, Markov grid.
add_executable(perception_tests
  perception/ball_observation_test.cpp
  perception/ball_kalman_test.cpp
  perception/markov_grid_test.cpp
  perception/ball_fusion_test.cpp
  perception/config_test.cpp
  perception/player_track_test.cpp
  perception/player_tracker_test.cpp
  perception/fusion_replay_test.cpp
  perception/player_extraction_test.cpp
  perception/line_extraction_test.cpp
  perception/line_localization_test.cpp
  perception/pose_filter_test.cpp
  perception/pole_lines_test.cpp
  perception/mcl_test.cpp
  perception/mcl_global_test.cpp
  perception/mcl_goals_test.cpp
  perception/mcl_robustness_test.cpp)
target_link_libraries(perception_tests PRIVATE csf::perception csf::sim csf::localization_maps GTest::gtest_main GTest::gmock
                                               nlohmann_json::nlohmann_json csf_warnings)
target_include_directories(perception_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(perception_tests DISCOVERY_MODE PRE_TEST)

# The whole perception stack of section III through the plugins users get, in a simulated
# minute of play (TeamHost): localization, ball fusion, identity, rejected share.
add_executable(integration_tests integration/perception_stack_test.cpp)
target_link_libraries(integration_tests PRIVATE csf::sim csf::global_integration_api GTest::gtest_main
                                                csf_warnings)
target_compile_definitions(integration_tests PRIVATE CSF_BUILD_PLUGIN_DIR="${CSF_BUILD_PLUGIN_DIR}")
add_dependencies(integration_tests csf_sim_sensors csf_localization csf_world_model
                 csf_global_integration csf_strategy)
gtest_discover_tests(integration_tests DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 600)

# Potential fields and their geometry (fields/), paths (planning/).
include(fields/geometry.cmake)
include(fields/potential.cmake)
add_subdirectory(planning)

# Whole matches (apps/match): the team with the full plugin stack against the rushers, the log
# and the report.
add_executable(match_tests match/match_test.cpp match/rushers_test.cpp)
target_link_libraries(match_tests PRIVATE csf::match GTest::gtest_main csf_warnings)
target_include_directories(match_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(match_tests PRIVATE CSF_BUILD_PLUGIN_DIR="${CSF_BUILD_PLUGIN_DIR}"
                                               CSF_NETWORKS_DIR="${PROJECT_SOURCE_DIR}/networks")
add_dependencies(match_tests csf_all_plugins)
gtest_discover_tests(match_tests DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 600)

# csf report --plots and the pooled report of several logs, on hand-written logs: no match is
# played, no plugin is needed.
add_executable(report_plot_tests match/report_plots_test.cpp match/report_series_test.cpp)
target_link_libraries(report_plot_tests PRIVATE csf::match GTest::gtest_main csf_warnings)
target_include_directories(report_plot_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(report_plot_tests DISCOVERY_MODE PRE_TEST)
