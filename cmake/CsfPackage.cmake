# Installation and the exported CMake package: find_package(csf) gives csf::kernel, csf::dsl,
# csf::testing and csf_add_plugin().
include(CMakePackageConfigHelpers)

install(TARGETS csf_kernel csf_dsl csf_testing EXPORT csfTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY kernel/include/csf DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
install(FILES ${CMAKE_BINARY_DIR}/kernel/include/csf/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/csf)
install(DIRECTORY dsl/include/csf DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
install(DIRECTORY kernel/testing/include/csf DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")

set(CSF_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/csf)
install(EXPORT csfTargets NAMESPACE csf:: DESTINATION ${CSF_CMAKE_DIR})
configure_package_config_file(cmake/csfConfig.cmake.in ${CMAKE_BINARY_DIR}/csfConfig.cmake
  INSTALL_DESTINATION ${CSF_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/csfConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/csfConfig.cmake ${CMAKE_BINARY_DIR}/csfConfigVersion.cmake
  cmake/CsfPlugin.cmake DESTINATION ${CSF_CMAKE_DIR})

# The shipped data the installed csf and plugins read by default (csf/shipped_data.hpp):
# <prefix>/share/csf/{networks,fields,strategy}.
install(DIRECTORY networks/ DESTINATION ${CMAKE_INSTALL_DATADIR}/csf/networks
  FILES_MATCHING PATTERN "*.ebn" PATTERN "README.md")
install(DIRECTORY fields/definitions/ DESTINATION ${CMAKE_INSTALL_DATADIR}/csf/fields
  FILES_MATCHING PATTERN "*.toml")
install(FILES plugins/strategy/data/competence_areas.toml DESTINATION ${CMAKE_INSTALL_DATADIR}/csf/strategy)
