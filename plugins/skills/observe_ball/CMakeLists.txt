# csf_skill_observe_ball: ObserveBall, turning on the spot until facing the ball.
csf_add_plugin(NAME csf_skill_observe_ball SOURCES src/observe_ball.cpp)

if(CSF_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(csf_skill_observe_ball_test test/observe_ball_test.cpp)
  target_link_libraries(csf_skill_observe_ball_test PRIVATE csf::testing csf::skill_test_support
                                                     GTest::gtest_main csf_warnings)
  target_compile_definitions(csf_skill_observe_ball_test PRIVATE
    CSF_OBSERVE_BALL_PLUGIN="$<TARGET_FILE:csf_skill_observe_ball>")
  add_dependencies(csf_skill_observe_ball_test csf_skill_observe_ball)
  gtest_discover_tests(csf_skill_observe_ball_test DISCOVERY_MODE PRE_TEST)
endif()
