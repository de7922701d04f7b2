# The geometry of fields and shots (CGAL). Owned by the geometry part of fields/.
# CGAL is confined to src/geometry.cpp (its compile time and memory are paid once); the other
# files build on the plain primitives it exports and never include CGAL.
find_package(CGAL REQUIRED)

add_library(csf_fields_geometry STATIC
  src/geometry.cpp          # the CGAL translation unit: predicates, distances, intersections
  src/geometry_checks.cpp
  src/geometry_sight.cpp
  src/geometry_goal.cpp
  src/geometry_rebound.cpp)
add_library(csf::fields_geometry ALIAS csf_fields_geometry)
target_include_directories(csf_fields_geometry PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(csf_fields_geometry PUBLIC cxx_std_20)
target_link_libraries(csf_fields_geometry
  PUBLIC csf::kernel Eigen3::Eigen
  PRIVATE CGAL::CGAL fmt::fmt csf_warnings)
# CGAL's own casts trip UBSan's vptr check; the rest of the library keeps every check.
if(CSF_SANITIZE MATCHES "undefined")
  set_property(SOURCE src/geometry.cpp APPEND PROPERTY COMPILE_OPTIONS -fno-sanitize=vptr)
endif()
