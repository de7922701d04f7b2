# csf::planning — collision-free paths (OMPL, validity checked with FCL) and prioritized path
# coordination (paper IV-C).
#
# OMPL and FCL stay inside src/ (ompl_planner.cpp, collision_checker.cpp): the public headers use
# Eigen and csf::model types only, so users neither compile OMPL's headers nor see its deps.
find_package(ompl REQUIRED)
find_package(fcl REQUIRED)
find_package(ccd REQUIRED)

# OMPL's CMake config defines no target, only variables. Wrap them; only OMPL's own include
# directory is kept (the config also lists /usr/include and Eigen, which must not become SYSTEM
# directories here) and it is a SYSTEM directory so -Werror does not trip on OMPL's headers.
add_library(csf_ompl INTERFACE)
target_include_directories(csf_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIR})
target_link_libraries(csf_ompl INTERFACE ${OMPL_LIBRARIES})

add_library(csf_planning STATIC
  src/polyline.cpp
  src/collision_checker.cpp
  src/reachability.cpp
  src/ompl_planner.cpp
  src/planner.cpp
  src/replanner.cpp
  src/follower.cpp
  src/coordination.cpp
)
add_library(csf::planning ALIAS csf_planning)
target_include_directories(csf_planning PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(csf_planning PUBLIC cxx_std_20)
target_link_libraries(csf_planning
  PUBLIC csf::kernel Eigen3::Eigen
  PRIVATE csf_ompl fcl ccd csf_warnings)
set_target_properties(csf_planning PROPERTIES EXPORT_NAME planning)
