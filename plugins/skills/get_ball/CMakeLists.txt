# csf_skill_get_ball: GetBall, the reactive approach until the ball is between the flippers.
csf_add_plugin(NAME csf_skill_get_ball SOURCES src/get_ball.cpp src/approach_steering.cpp
               LINK csf::skill_support)

if(CSF_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(csf_skill_get_ball_test test/get_ball_test.cpp)
  target_link_libraries(csf_skill_get_ball_test PRIVATE csf::testing csf::skill_support
                                                         csf::skill_test_support GTest::gtest_main
                                                         csf_warnings)
  target_compile_definitions(csf_skill_get_ball_test PRIVATE
    CSF_GET_BALL_PLUGIN="$<TARGET_FILE:csf_skill_get_ball>")
  add_dependencies(csf_skill_get_ball_test csf_skill_get_ball)
  gtest_discover_tests(csf_skill_get_ball_test DISCOVERY_MODE PRE_TEST)
endif()
