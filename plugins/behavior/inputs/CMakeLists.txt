# csf_behavior_inputs: the propositions and features the networks read (docs/behavior.md). The
# computation is the static csf_behavior_inputs_logic, tested without the plugin machinery.
add_library(csf_behavior_inputs_logic STATIC src/soccer_inputs.cpp)
target_include_directories(csf_behavior_inputs_logic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(csf_behavior_inputs_logic
  PUBLIC csf::kernel csf::sim csf::skill_support
  PRIVATE csf::fields csf_warnings)

csf_add_plugin(NAME csf_behavior_inputs
  SOURCES src/soccer_inputs_component.cpp
  LINK csf_behavior_inputs_logic csf::skill_support)

if(CSF_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(csf_behavior_inputs_test test/soccer_inputs_test.cpp test/soccer_inputs_component_test.cpp)
  target_link_libraries(csf_behavior_inputs_test PRIVATE csf_behavior_inputs_logic csf::testing
                                                         csf::skill_test_support GTest::gtest_main
                                                         csf_warnings)
  target_compile_definitions(csf_behavior_inputs_test PRIVATE
    CSF_BEHAVIOR_INPUTS_PLUGIN="$<TARGET_FILE:csf_behavior_inputs>")
  add_dependencies(csf_behavior_inputs_test csf_behavior_inputs)
  gtest_discover_tests(csf_behavior_inputs_test DISCOVERY_MODE PRE_TEST)
endif()
