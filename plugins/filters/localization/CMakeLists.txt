# csf_localization: the robot's own pose (paper III-A) — line matching fused with odometry in a
# Kalman filter (walls 2001, virtual lines between poles 2002) and Monte-Carlo localization.
# What the components know of the field a priori (line model, MCL's likelihood field), also used
# by the MCL library tests and the localization benchmark, so all build the same map.
add_library(csf_localization_maps STATIC src/field_maps.cpp)
add_library(csf::localization_maps ALIAS csf_localization_maps)
target_include_directories(csf_localization_maps PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(csf_localization_maps PUBLIC csf::perception csf::sim PRIVATE csf_warnings)

csf_add_plugin(NAME csf_localization
  SOURCES src/plugin.cpp src/line_localization.cpp src/monte_carlo_localization.cpp
  LINK csf_localization_maps csf::perception csf::sim)

if(CSF_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(csf_localization_test test/localization_plugin_test.cpp)
  target_link_libraries(csf_localization_test PRIVATE csf::testing csf::sim GTest::gtest_main
                                                      csf_warnings)
  target_compile_definitions(csf_localization_test PRIVATE
    CSF_LOCALIZATION_PLUGIN="$<TARGET_FILE:csf_localization>")
  add_dependencies(csf_localization_test csf_localization)
  gtest_discover_tests(csf_localization_test DISCOVERY_MODE PRE_TEST)
endif()
