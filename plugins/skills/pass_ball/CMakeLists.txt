# csf_skill_pass_ball: PassBall, the pass to the teammate nearest the opponent goal.
csf_add_plugin(NAME csf_skill_pass_ball SOURCES src/pass_ball.cpp LINK csf::skill_ball_play)

if(CSF_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(csf_skill_pass_ball_test test/pass_ball_test.cpp)
  target_link_libraries(csf_skill_pass_ball_test PRIVATE csf::testing csf::skill_ball_play
                        csf::skill_ball_play_test_support GTest::gtest_main csf_warnings)
  target_compile_definitions(csf_skill_pass_ball_test PRIVATE
    CSF_PASS_BALL_PLUGIN="$<TARGET_FILE:csf_skill_pass_ball>")
  add_dependencies(csf_skill_pass_ball_test csf_skill_pass_ball)
  gtest_discover_tests(csf_skill_pass_ball_test DISCOVERY_MODE PRE_TEST)
endif()
