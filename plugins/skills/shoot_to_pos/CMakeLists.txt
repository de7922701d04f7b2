# csf_skill_shoot_to_pos: ShootToPos, the kick close to the opponent goal, directly or off a wall
# (Fig. 14b).
csf_add_plugin(NAME csf_skill_shoot_to_pos SOURCES src/shoot_to_pos.cpp LINK csf::skill_ball_play)

if(CSF_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(csf_skill_shoot_to_pos_test test/shoot_to_pos_test.cpp)
  target_link_libraries(csf_skill_shoot_to_pos_test PRIVATE csf::testing csf::skill_ball_play
                        csf::skill_ball_play_test_support GTest::gtest_main csf_warnings)
  target_compile_definitions(csf_skill_shoot_to_pos_test PRIVATE
    CSF_SHOOT_TO_POS_PLUGIN="$<TARGET_FILE:csf_skill_shoot_to_pos>")
  add_dependencies(csf_skill_shoot_to_pos_test csf_skill_shoot_to_pos)
  gtest_discover_tests(csf_skill_shoot_to_pos_test DISCOVERY_MODE PRE_TEST)
endif()
