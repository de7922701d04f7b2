# csf_skill_go_to_pos: GoToPos, the path to the role's preferred pose.
csf_add_plugin(NAME csf_skill_go_to_pos SOURCES src/go_to_pos.cpp LINK csf::skill_support)

if(CSF_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(csf_skill_go_to_pos_test test/go_to_pos_test.cpp)
  target_link_libraries(csf_skill_go_to_pos_test PRIVATE csf::testing csf::skill_support csf::skill_test_support
                                                         GTest::gtest_main csf_warnings)
  target_compile_definitions(csf_skill_go_to_pos_test PRIVATE
    CSF_GO_TO_POS_PLUGIN="$<TARGET_FILE:csf_skill_go_to_pos>"
    CSF_STRATEGY_PLUGIN="$<TARGET_FILE:csf_strategy>")
  add_dependencies(csf_skill_go_to_pos_test csf_skill_go_to_pos csf_strategy)
  gtest_discover_tests(csf_skill_go_to_pos_test DISCOVERY_MODE PRE_TEST)
endif()
