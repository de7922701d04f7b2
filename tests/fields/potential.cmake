# Tests of fields/ potential fields, definitions and scenes. Links the potential part only (no
# CGAL); the shipped definitions and scenes are read from the source tree.
add_executable(fields_tests
  fields/terms_test.cpp
  fields/field_definition_test.cpp
  fields/scene_test.cpp
  fields/preferred_pose_test.cpp
  fields/role_fields_test.cpp)
target_link_libraries(fields_tests PRIVATE csf_fields_potential GTest::gtest_main csf_warnings)
target_compile_definitions(fields_tests PRIVATE CSF_FIELDS_DATA_DIR="${CSF_FIELDS_DATA_DIR}")
gtest_discover_tests(fields_tests DISCOVERY_MODE PRE_TEST)
