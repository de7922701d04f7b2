# csf::perception — the math of the global sensor integration (paper III-B to III-F): the ball
# observation model (eqs. 7–8), the ball Kalman filter (eqs. 5–6, 9–11), the Markov grid used
# as an observation filter (eqs. 12–15) and their combination. A library rather than code inside
# one plugin because the global-integration filter plugin, the `csf fuse` command and the tests
# all need the same math. Static, like csf::sim: linked into its users, never loaded.
add_library(csf_perception STATIC
  src/validate.cpp
  src/ball_observation.cpp
  src/ball_kalman.cpp
  src/markov_grid.cpp
  src/ball_fusion.cpp
  src/assignment.cpp
  src/player_track.cpp
  src/player_tracker.cpp
  src/player_extraction.cpp
  src/fusion_replay.cpp
  # Self-localization (paper III-A): lines from scans, matching, Kalman filter; MCL.
  src/line_extraction.cpp
  src/line_matching.cpp
  src/pose_filter.cpp
  src/laser_localizer.cpp
  src/pole_lines.cpp
  src/likelihood_field.cpp
  src/mcl.cpp
  src/mcl_goals.cpp
)
add_library(csf::perception ALIAS csf_perception)
target_include_directories(csf_perception PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(csf_perception PUBLIC cxx_std_20)
target_link_libraries(csf_perception
  PUBLIC csf::kernel Eigen3::Eigen
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus csf_warnings)
set_target_properties(csf_perception PROPERTIES EXPORT_NAME perception)
