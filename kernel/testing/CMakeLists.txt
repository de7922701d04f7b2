# csf::testing — the test kit installed for plugin authors (see include/csf/testing/harness.hpp).
add_library(csf_testing SHARED src/harness.cpp)
add_library(csf::testing ALIAS csf_testing)
target_include_directories(csf_testing PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(csf_testing PUBLIC csf::kernel PRIVATE fmt::fmt csf_warnings)
set_target_properties(csf_testing PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  EXPORT_NAME testing)
