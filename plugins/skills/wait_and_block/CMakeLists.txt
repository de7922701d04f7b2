# csf_skill_wait_and_block: WaitAndBlock, holding its ground with the ball stuck at an opponent.
csf_add_plugin(NAME csf_skill_wait_and_block SOURCES src/wait_and_block.cpp)

if(CSF_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(csf_skill_wait_and_block_test test/wait_and_block_test.cpp)
  target_link_libraries(csf_skill_wait_and_block_test PRIVATE csf::testing csf::skill_test_support
                                                              GTest::gtest_main csf_warnings)
  target_compile_definitions(csf_skill_wait_and_block_test PRIVATE
    CSF_WAIT_AND_BLOCK_PLUGIN="$<TARGET_FILE:csf_skill_wait_and_block>")
  add_dependencies(csf_skill_wait_and_block_test csf_skill_wait_and_block)
  gtest_discover_tests(csf_skill_wait_and_block_test DISCOVERY_MODE PRE_TEST)
endif()
