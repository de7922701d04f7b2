# csf_skill_dribble_ball: DribbleBall, dribbling towards the goal and around obstacles (Fig. 14a).
csf_add_plugin(NAME csf_skill_dribble_ball SOURCES src/dribble_ball.cpp LINK csf::skill_ball_play)

if(CSF_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(csf_skill_dribble_ball_test test/dribble_ball_test.cpp)
  target_link_libraries(csf_skill_dribble_ball_test PRIVATE csf::testing csf::skill_ball_play
                        csf::skill_ball_play_test_support GTest::gtest_main csf_warnings)
  target_compile_definitions(csf_skill_dribble_ball_test PRIVATE
    CSF_DRIBBLE_BALL_PLUGIN="$<TARGET_FILE:csf_skill_dribble_ball>")
  add_dependencies(csf_skill_dribble_ball_test csf_skill_dribble_ball)
  gtest_discover_tests(csf_skill_dribble_ball_test DISCOVERY_MODE PRE_TEST)
endif()
