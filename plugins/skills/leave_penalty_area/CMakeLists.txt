# csf_skill_leave_penalty_area: LeavePenaltyArea, the path out of the penalty area (10-seconds
# rule).
csf_add_plugin(NAME csf_skill_leave_penalty_area
               SOURCES src/leave_penalty_area.cpp src/exit_point.cpp
               LINK csf::skill_support csf::skill_ball_play)

if(CSF_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(csf_skill_leave_penalty_area_test test/leave_penalty_area_test.cpp)
  target_link_libraries(csf_skill_leave_penalty_area_test PRIVATE csf::testing csf::skill_support
                                                                  csf::skill_test_support
                                                                  GTest::gtest_main csf_warnings)
  target_compile_definitions(csf_skill_leave_penalty_area_test PRIVATE
    CSF_LEAVE_PENALTY_AREA_PLUGIN="$<TARGET_FILE:csf_skill_leave_penalty_area>")
  add_dependencies(csf_skill_leave_penalty_area_test csf_skill_leave_penalty_area)
  gtest_discover_tests(csf_skill_leave_penalty_area_test DISCOVERY_MODE PRE_TEST)
endif()
