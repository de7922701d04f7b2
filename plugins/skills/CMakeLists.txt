# The basic skills (paper V-B), one shared library each, and the library they share
# (planning scenes, the path-following navigator, common parameters). docs/skills.md.
add_subdirectory(support)
add_subdirectory(ball_play)
# One folder per skill plugin. A folder is added once it has its CMakeLists.txt, so skills can
# land one by one.
foreach(skill
    go_to_pos
    go_to_ball get_ball search_ball observe_ball free_from_stall wait_and_block
    leave_penalty_area turn_ball turn_away_ball
    shoot_goal move_shoot_feint dribble_ball shoot_to_pos bump_shoot pass_ball wait_for_pass kick_off
    goalkeeper)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${skill}/CMakeLists.txt")
    add_subdirectory(${skill})
  endif()
endforeach()
