# csf_skill_shoot_goal: ShootGoal, the kick into the widest free part of the goal.
csf_add_plugin(NAME csf_skill_shoot_goal SOURCES src/shoot_goal.cpp LINK csf::skill_ball_play)

if(CSF_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(csf_skill_shoot_goal_test test/shoot_goal_test.cpp)
  target_link_libraries(csf_skill_shoot_goal_test PRIVATE csf::testing csf::skill_ball_play
                        csf::skill_test_support csf::skill_ball_play_test_support
                        GTest::gtest_main csf_warnings)
  target_compile_definitions(csf_skill_shoot_goal_test PRIVATE
    CSF_SHOOT_GOAL_PLUGIN="$<TARGET_FILE:csf_skill_shoot_goal>")
  add_dependencies(csf_skill_shoot_goal_test csf_skill_shoot_goal)
  gtest_discover_tests(csf_skill_shoot_goal_test DISCOVERY_MODE PRE_TEST)
endif()
