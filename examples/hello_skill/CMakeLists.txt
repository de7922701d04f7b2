# hello_skill: a csf plugin with one skill, built against an installed csf:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<csf prefix> && cmake --build build && ctest --test-dir build
# Inside the csf tree the same file is used with the tree's targets.
cmake_minimum_required(VERSION 3.25)
project(hello_skill VERSION 0.1.0 LANGUAGES CXX)

if(TARGET csf::kernel)
  # Built inside the csf tree: an example, not part of the installed package.
  set(hello_install NO_INSTALL)
else()
  find_package(csf 0.1 REQUIRED)
  enable_testing()
  set(hello_install "")
endif()

csf_add_plugin(NAME hello_skill SOURCES src/plugin.cpp src/go_to_pose.cpp ${hello_install})

find_package(GTest)
if(GTest_FOUND)
  add_executable(hello_skill_test test/go_to_pose_test.cpp)
  target_link_libraries(hello_skill_test PRIVATE csf::testing GTest::gtest_main)
  # The test loads the plugin by path, exactly as the kernel would.
  target_compile_definitions(hello_skill_test PRIVATE HELLO_SKILL_PLUGIN="$<TARGET_FILE:hello_skill>")
  add_dependencies(hello_skill_test hello_skill)
  include(GoogleTest)
  gtest_discover_tests(hello_skill_test DISCOVERY_MODE PRE_TEST)
endif()
