# csf_action_selection: runs a behavior network (csf::dsl) and selects the module to run.
csf_add_plugin(NAME csf_action_selection
  SOURCES src/action_selection_component.cpp
  LINK csf::dsl)

if(CSF_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(csf_action_selection_test test/action_selection_test.cpp)
  target_link_libraries(csf_action_selection_test PRIVATE csf::testing csf::dsl GTest::gtest_main
                                                          csf_warnings)
  target_compile_definitions(csf_action_selection_test PRIVATE
    CSF_ACTION_SELECTION_PLUGIN="$<TARGET_FILE:csf_action_selection>"
    CSF_NETWORKS_DIR="${PROJECT_SOURCE_DIR}/networks")
  add_dependencies(csf_action_selection_test csf_action_selection)
  gtest_discover_tests(csf_action_selection_test DISCOVERY_MODE PRE_TEST)
endif()
