# csf_skill_search_ball: SearchBall, turning on the spot until the ball is seen, driving towards
# the last sighting when a full turn does not find it.
csf_add_plugin(NAME csf_skill_search_ball SOURCES src/search_ball.cpp LINK csf::skill_support)

if(CSF_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(csf_skill_search_ball_test test/search_ball_test.cpp)
  target_link_libraries(csf_skill_search_ball_test PRIVATE csf::testing csf::skill_test_support
                                                     GTest::gtest_main csf_warnings)
  target_compile_definitions(csf_skill_search_ball_test PRIVATE
    CSF_SEARCH_BALL_PLUGIN="$<TARGET_FILE:csf_skill_search_ball>")
  add_dependencies(csf_skill_search_ball_test csf_skill_search_ball)
  gtest_discover_tests(csf_skill_search_ball_test DISCOVERY_MODE PRE_TEST)
endif()
