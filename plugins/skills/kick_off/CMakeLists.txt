# csf_skill_kick_off: KickOff, the own kick-off played at once: onto the ball, flippers closed,
# turn with it to the freest line into the opponent half, kick.
csf_add_plugin(NAME csf_skill_kick_off SOURCES src/kick_off.cpp LINK csf::skill_ball_play)

if(CSF_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(csf_skill_kick_off_test test/kick_off_test.cpp)
  target_link_libraries(csf_skill_kick_off_test PRIVATE csf::testing csf::skill_ball_play
                        csf::skill_ball_play_test_support GTest::gtest_main csf_warnings)
  target_compile_definitions(csf_skill_kick_off_test PRIVATE
    CSF_KICK_OFF_PLUGIN="$<TARGET_FILE:csf_skill_kick_off>")
  add_dependencies(csf_skill_kick_off_test csf_skill_kick_off)
  gtest_discover_tests(csf_skill_kick_off_test DISCOVERY_MODE PRE_TEST)
endif()
