# csf_world_model: the filters on each robot that turn percepts into the local world model
# (paper III-A/III-B): PlayerExtraction (laser scan → players), LocalWorldModel (own pose, ball,
# players, merged with the global model) and ObservationReporter (observations → the global
# sensor integration). docs/plugins_perception.md describes components and parameters.
# csf::sim is linked only for the field geometry (csf::sim::Field) of PlayerExtraction,
# csf::fields_geometry for the ball memory's line-of-sight test (distance to a segment).
csf_add_plugin(NAME csf_world_model
  SOURCES
    src/plugin.cpp
    src/field_obstacles.cpp
    src/player_extraction_component.cpp
    src/local_ball.cpp
    src/ball_memory.cpp
    src/local_players.cpp
    src/global_entries.cpp
    src/world_model_parameters.cpp
    src/local_world_model.cpp
    src/observation_reporter.cpp
  LINK csf::perception csf::sim csf::fields_geometry)

if(CSF_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # The tests load the plugin by path, exactly as the kernel would.
  add_executable(csf_world_model_test
    test/player_extraction_test.cpp
    test/local_world_model_test.cpp
    test/ball_memory_test.cpp
    test/observation_reporter_test.cpp)
  target_link_libraries(csf_world_model_test PRIVATE csf::testing csf::perception csf::sim
                                                     GTest::gtest_main csf_warnings)
  target_compile_definitions(csf_world_model_test PRIVATE
    CSF_WORLD_MODEL_PLUGIN="$<TARGET_FILE:csf_world_model>")
  add_dependencies(csf_world_model_test csf_world_model)
  gtest_discover_tests(csf_world_model_test DISCOVERY_MODE PRE_TEST)
endif()
