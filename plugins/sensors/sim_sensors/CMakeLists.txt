# csf_sim_sensors: the sensor components of a simulated robot (laser, ball and goal sensors,
# odometry).
# They read the simulator through csf::sim_link (an interface, csf/sim/sensor_link.hpp) and do
# not link the simulator itself; a hardware plugin providing the same representations replaces
# this one on a real robot.
csf_add_plugin(NAME csf_sim_sensors
  SOURCES
    src/plugin.cpp
    src/robot_link.cpp
    src/sim_laser.cpp
    src/sim_ball_sensor.cpp
    src/sim_goal_sensor.cpp
    src/sim_odometry.cpp
  LINK csf::sim_link)

if(CSF_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # The test loads the plugin by path, as the kernel does, and feeds it a real World.
  add_executable(csf_sim_sensors_test test/sim_sensors_test.cpp)
  target_link_libraries(csf_sim_sensors_test PRIVATE csf::testing csf::sim GTest::gtest_main
                                                     csf_warnings)
  target_compile_definitions(csf_sim_sensors_test PRIVATE
    CSF_SIM_SENSORS_PLUGIN="$<TARGET_FILE:csf_sim_sensors>")
  add_dependencies(csf_sim_sensors_test csf_sim_sensors)
  gtest_discover_tests(csf_sim_sensors_test DISCOVERY_MODE PRE_TEST)
endif()
