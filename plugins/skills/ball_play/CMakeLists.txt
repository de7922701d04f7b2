# csf_skill_ball_play: what the skills with the ball share (the ball between the flippers,
# keeping it while driving, aiming a kick, the goal mouths, border and rebound walls), used by
# ShootGoal, TurnBall, DribbleBall and the other skills with the ball.
add_library(csf_skill_ball_play STATIC
  src/aiming.cpp
  src/clearance.cpp
  src/field_lines.cpp
  src/kick_parameter.cpp
  src/situation.cpp
  src/steering.cpp)
add_library(csf::skill_ball_play ALIAS csf_skill_ball_play)
target_include_directories(csf_skill_ball_play PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(csf_skill_ball_play
  PUBLIC csf::skill_support csf::fields_geometry
  PRIVATE csf_warnings)

# The scripted ball of the closed-loop tests (header only).
add_library(csf_skill_ball_play_test_support INTERFACE)
add_library(csf::skill_ball_play_test_support ALIAS csf_skill_ball_play_test_support)
target_include_directories(csf_skill_ball_play_test_support INTERFACE
  ${CMAKE_CURRENT_SOURCE_DIR}/test_support)
target_link_libraries(csf_skill_ball_play_test_support INTERFACE csf::skill_support
  csf::skill_test_support csf::testing)
