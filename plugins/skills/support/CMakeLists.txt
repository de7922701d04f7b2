# csf_skill_support: what skills share — the planning scene of the field and the world model,
# the Navigator (plan, coordinate with the teammates' paths, follow), common parameters.
add_library(csf_skill_support STATIC
  src/field_scene.cpp
  src/navigator.cpp
  src/skill_parameters.cpp)
add_library(csf::skill_support ALIAS csf_skill_support)
target_include_directories(csf_skill_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(csf_skill_support
  PUBLIC csf::kernel csf::planning csf::sim Eigen3::Eigen
  PRIVATE csf_warnings)

# Scripted situations for the skill tests (header only).
add_library(csf_skill_test_support INTERFACE)
add_library(csf::skill_test_support ALIAS csf_skill_test_support)
target_include_directories(csf_skill_test_support INTERFACE
  ${CMAKE_CURRENT_SOURCE_DIR}/test_support)
target_link_libraries(csf_skill_test_support INTERFACE csf::kernel csf::planning)
