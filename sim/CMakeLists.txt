# csf::sim — the simulated world (issue 4): field, walls/poles, ball and robots under Box2D.
# Static: it is linked into the csf command and the tests, never loaded as a plugin. Box2D stays
# a private dependency: no public header includes it.
find_package(box2d REQUIRED)

add_library(csf_sim STATIC
  src/field.cpp
  src/field_outline.cpp
  src/drive.cpp
  src/validate.cpp
  src/world_build.cpp
  src/ball_handling.cpp
  src/world.cpp
  src/scenario_parse.cpp
  src/scenario_sections.cpp
  src/scenario_run.cpp
  src/json_lines.cpp
  src/channel.cpp
  # What simulated sensor plugins read, and the host running kernel players in the world.
  src/sensor_link.cpp
  src/field_frame.cpp
  src/team_host.cpp
)
add_library(csf::sim ALIAS csf_sim)
target_include_directories(csf_sim PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(csf_sim PUBLIC cxx_std_20)
target_link_libraries(csf_sim
  PUBLIC csf::kernel
  PRIVATE box2d::box2d fmt::fmt csf::toml_reader csf_warnings)
set_target_properties(csf_sim PROPERTIES EXPORT_NAME sim)

# What the simulated sensor plugins see of the simulator: the header csf/sim/sensor_link.hpp
# (an abstract sensor source and the SimulatedRobot representation), nothing to link but the
# kernel. A plugin links this, never csf::sim (Box2D, Cairo, a static library).
add_library(csf_sim_link INTERFACE)
add_library(csf::sim_link ALIAS csf_sim_link)
target_include_directories(csf_sim_link INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(csf_sim_link INTERFACE csf::kernel)

# Sensor models (laser, ball and goal sensors, odometry): see include/csf/sim/sensors.hpp.
target_sources(csf_sim PRIVATE
  src/sensor_suite.cpp
  src/sensor_random.cpp
  src/sensor_validate.cpp
  src/sensor_geometry.cpp
  src/sensor_laser.cpp
  src/sensor_ball.cpp
  src/sensor_goals.cpp
  src/sensor_odometry.cpp
)

# The referee: kick-off, goals, halves, the 10-second rule, dropped balls.
target_sources(csf_sim PRIVATE
  src/referee.cpp
  src/referee_placement.cpp
)

# Pictures (Cairo, private: no public header includes it).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
target_sources(csf_sim PRIVATE
  src/render.cpp
  src/render_heatmap.cpp
  src/render_read.cpp
  src/picture_files.cpp
)
target_link_libraries(csf_sim PRIVATE PkgConfig::CAIRO)
