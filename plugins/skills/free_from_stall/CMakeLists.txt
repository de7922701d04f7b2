# csf_skill_free_from_stall: FreeFromStall, backing away from the obstacle it is stuck at, then
# random moves.
csf_add_plugin(NAME csf_skill_free_from_stall
               SOURCES src/free_from_stall.cpp src/nearest_obstacle.cpp LINK csf::skill_support)

if(CSF_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(csf_skill_free_from_stall_test test/free_from_stall_test.cpp)
  target_link_libraries(csf_skill_free_from_stall_test PRIVATE csf::testing csf::skill_test_support
                                                               GTest::gtest_main csf_warnings)
  target_compile_definitions(csf_skill_free_from_stall_test PRIVATE
    CSF_FREE_FROM_STALL_PLUGIN="$<TARGET_FILE:csf_skill_free_from_stall>")
  add_dependencies(csf_skill_free_from_stall_test csf_skill_free_from_stall)
  gtest_discover_tests(csf_skill_free_from_stall_test DISCOVERY_MODE PRE_TEST)
endif()
