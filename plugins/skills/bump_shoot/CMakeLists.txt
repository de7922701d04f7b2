# csf_skill_bump_shoot: BumpShootOffense and BumpShootDefense, rushing at the ball and hitting it
# forwards without capturing it.
csf_add_plugin(NAME csf_skill_bump_shoot SOURCES src/bump_shoot.cpp LINK csf::skill_ball_play)

if(CSF_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(csf_skill_bump_shoot_test test/bump_shoot_test.cpp)
  target_link_libraries(csf_skill_bump_shoot_test PRIVATE csf::testing csf::skill_ball_play
                        csf::skill_ball_play_test_support GTest::gtest_main csf_warnings)
  target_compile_definitions(csf_skill_bump_shoot_test PRIVATE
    CSF_BUMP_SHOOT_PLUGIN="$<TARGET_FILE:csf_skill_bump_shoot>")
  add_dependencies(csf_skill_bump_shoot_test csf_skill_bump_shoot)
  gtest_discover_tests(csf_skill_bump_shoot_test DISCOVERY_MODE PRE_TEST)
endif()
