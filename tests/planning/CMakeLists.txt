# Tests of planning/. csf::sim only for the field's wall blocks (the library does not link it).
add_executable(planning_tests
  polyline_test.cpp
  planner_test.cpp
  replanner_test.cpp
  follower_test.cpp
  coordination_test.cpp)
target_link_libraries(planning_tests PRIVATE csf::planning csf::sim GTest::gtest_main csf_warnings)
target_include_directories(planning_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(planning_tests DISCOVERY_MODE PRE_TEST)
