# csf_skill_goalkeeper: the goalkeeper's six tactics (paper V-A, Fig. 13) as skills, the modules
# of networks/goalkeeper.ebn. docs/skills_goalkeeper.md.
#
# csf_goalkeeper_logic (static, internal): the own goal's geometry as the tactics see it, the
# line-keeping controller they share, and their common skill base and parameters.
add_library(csf_goalkeeper_logic STATIC
  lib/src/keeper_geometry.cpp
  lib/src/line_keeper.cpp
  lib/src/keeper_skill.cpp)
target_include_directories(csf_goalkeeper_logic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/lib/include)
target_link_libraries(csf_goalkeeper_logic
  PUBLIC csf::kernel csf::sim csf::skill_support Eigen3::Eigen
  PRIVATE csf_warnings)

csf_add_plugin(NAME csf_skill_goalkeeper
  SOURCES
    src/plugin.cpp
    src/goalie_search_ball.cpp
    src/goalie_block.cpp
    src/goalie_intercept.cpp
    src/goalie_turn_to_corner.cpp
    src/goalie_intercept_opponent_heading.cpp
    src/goalie_opponent_ball_heading.cpp
  LINK csf_goalkeeper_logic)

if(CSF_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(csf_skill_goalkeeper_test
    test/keeper_geometry_test.cpp
    test/line_keeper_test.cpp
    test/goalie_skills_test.cpp
    test/goalie_opponent_tactics_test.cpp
    test/goalie_network_test.cpp)
  target_link_libraries(csf_skill_goalkeeper_test PRIVATE csf::testing csf_goalkeeper_logic
                                                          csf::skill_test_support csf::dsl
                                                          GTest::gtest_main csf_warnings)
  target_compile_definitions(csf_skill_goalkeeper_test PRIVATE
    CSF_GOALKEEPER_PLUGIN="$<TARGET_FILE:csf_skill_goalkeeper>"
    CSF_NETWORKS_DIR="${PROJECT_SOURCE_DIR}/networks")
  add_dependencies(csf_skill_goalkeeper_test csf_skill_goalkeeper)
  gtest_discover_tests(csf_skill_goalkeeper_test DISCOVERY_MODE PRE_TEST)
endif()
