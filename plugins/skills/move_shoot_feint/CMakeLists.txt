# csf_skill_move_shoot_feint: MoveShootFeint, heading for a clear part of the goal and turning
# sharply before the kick if the goalkeeper followed.
csf_add_plugin(NAME csf_skill_move_shoot_feint SOURCES src/move_shoot_feint.cpp LINK csf::skill_ball_play)

if(CSF_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(csf_skill_move_shoot_feint_test test/move_shoot_feint_test.cpp)
  target_link_libraries(csf_skill_move_shoot_feint_test PRIVATE csf::testing csf::skill_ball_play
                        csf::skill_ball_play_test_support GTest::gtest_main csf_warnings)
  target_compile_definitions(csf_skill_move_shoot_feint_test PRIVATE
    CSF_MOVE_SHOOT_FEINT_PLUGIN="$<TARGET_FILE:csf_skill_move_shoot_feint>")
  add_dependencies(csf_skill_move_shoot_feint_test csf_skill_move_shoot_feint)
  gtest_discover_tests(csf_skill_move_shoot_feint_test DISCOVERY_MODE PRE_TEST)
endif()
