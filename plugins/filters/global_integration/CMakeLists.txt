# csf_global_integration: the global sensor integration of the off-field computer (paper III-B
# to III-E) as a filter component, GlobalIntegration: the observations of all robots → one
# global model (ball and player tracks) sent back to them. The math is csf::perception.
# include/ holds the public header of the status representation (counters for evaluations); the
# interface target csf::global_integration_api lets loggers and tests read it.
csf_add_plugin(NAME csf_global_integration
  SOURCES
    src/plugin.cpp
    src/settings.cpp
    src/observation_reader.cpp
    src/global_integration.cpp
  LINK csf::perception csf_global_integration_api fmt::fmt)

add_library(csf_global_integration_api INTERFACE)
add_library(csf::global_integration_api ALIAS csf_global_integration_api)
target_include_directories(csf_global_integration_api INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(csf_global_integration_api INTERFACE csf::kernel)

if(CSF_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # Loads this plugin by path, as the kernel would; the round-trip test also loads
  # csf_world_model to feed it the ObservationReporter's own messages.
  add_executable(csf_global_integration_test
    test/global_integration_test.cpp
    test/garbled_input_test.cpp
    test/round_trip_test.cpp)
  target_link_libraries(csf_global_integration_test PRIVATE csf::testing csf::perception
                        csf::global_integration_api GTest::gtest_main csf_warnings)
  target_compile_definitions(csf_global_integration_test PRIVATE
    CSF_GLOBAL_INTEGRATION_PLUGIN="$<TARGET_FILE:csf_global_integration>"
    CSF_WORLD_MODEL_PLUGIN="$<TARGET_FILE:csf_world_model>")
  add_dependencies(csf_global_integration_test csf_global_integration csf_world_model)
  gtest_discover_tests(csf_global_integration_test DISCOVERY_MODE PRE_TEST)
endif()
