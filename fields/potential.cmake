# Field terms, role fields, field definitions and scenes. Owned by the potential-field part.
# Plain Eigen geometry: no CGAL here (that is csf_fields_geometry's), and no csf::sim.
add_library(csf_fields_potential STATIC
  src/terms.cpp
  src/bound_term.cpp
  src/term_read.cpp
  src/field_definition.cpp
  src/role_fields.cpp
  src/preferred_pose.cpp
  src/situation.cpp
  src/scene.cpp)
target_include_directories(csf_fields_potential PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(csf_fields_potential PUBLIC cxx_std_20)
target_link_libraries(csf_fields_potential
  PUBLIC csf::kernel Eigen3::Eigen
  PRIVATE fmt::fmt csf::toml_reader csf_warnings)
