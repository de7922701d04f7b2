# Tests of fields/ geometry (CGAL).
add_executable(fields_geometry_tests
  fields/geometry_test.cpp
  fields/geometry_sight_test.cpp
  fields/geometry_goal_test.cpp
  fields/geometry_rebound_test.cpp)
target_link_libraries(fields_geometry_tests PRIVATE csf_fields_geometry GTest::gtest_main csf_warnings)
gtest_discover_tests(fields_geometry_tests DISCOVERY_MODE PRE_TEST)
