# csf_skill_wait_for_pass: WaitForPass, a spot to score from and the pass request.
csf_add_plugin(NAME csf_skill_wait_for_pass
  SOURCES src/wait_for_pass.cpp src/pass_position.cpp
  LINK csf::skill_support csf_fields_geometry)

if(CSF_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(csf_skill_wait_for_pass_test test/wait_for_pass_test.cpp src/pass_position.cpp)
  target_include_directories(csf_skill_wait_for_pass_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(csf_skill_wait_for_pass_test PRIVATE csf::testing csf::skill_support
                        csf::skill_test_support csf_fields_geometry GTest::gtest_main csf_warnings)
  target_compile_definitions(csf_skill_wait_for_pass_test PRIVATE
    CSF_WAIT_FOR_PASS_PLUGIN="$<TARGET_FILE:csf_skill_wait_for_pass>")
  add_dependencies(csf_skill_wait_for_pass_test csf_skill_wait_for_pass)
  gtest_discover_tests(csf_skill_wait_for_pass_test DISCOVERY_MODE PRE_TEST)
endif()
