# csf_add_plugin(NAME <name> SOURCES <src>... [LINK <targets>...] [OUTPUT_DIRECTORY <dir>] [NO_INSTALL])
#
# Builds a csf plugin: a shared library exporting only its entry point (csf_plugin_entry),
# linked against the kernel. Used by the tree itself and, through the installed package
# (find_package(csf)), by plugins built outside it.
#
# The library is named lib<name>.so and placed in OUTPUT_DIRECTORY (default: the directory the
# loader searches: ${CSF_BUILD_PLUGIN_DIR} in the tree, ${CMAKE_CURRENT_BINARY_DIR}/plugins
# outside it).
function(csf_add_plugin)
  cmake_parse_arguments(ARG "NO_INSTALL" "NAME;OUTPUT_DIRECTORY" "SOURCES;LINK" ${ARGN})
  if(NOT ARG_NAME)
    message(FATAL_ERROR "csf_add_plugin: NAME is required")
  endif()
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "csf_add_plugin(${ARG_NAME}): SOURCES is required")
  endif()
  if(NOT ARG_OUTPUT_DIRECTORY)
    if(CSF_BUILD_PLUGIN_DIR)
      set(ARG_OUTPUT_DIRECTORY "${CSF_BUILD_PLUGIN_DIR}")
    else()
      set(ARG_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/plugins")
    endif()
  endif()

  add_library(${ARG_NAME} MODULE ${ARG_SOURCES})
  # One target that builds every plugin of the project (tests that load them all depend on it).
  if(NOT TARGET csf_all_plugins)
    add_custom_target(csf_all_plugins)
  endif()
  add_dependencies(csf_all_plugins ${ARG_NAME})
  target_link_libraries(${ARG_NAME} PRIVATE csf::kernel ${ARG_LINK})
  if(TARGET csf_warnings)
    target_link_libraries(${ARG_NAME} PRIVATE csf_warnings)
  endif()
  target_compile_features(${ARG_NAME} PRIVATE cxx_std_20)
  set_target_properties(${ARG_NAME} PROPERTIES
    PREFIX "lib"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY "${ARG_OUTPUT_DIRECTORY}")
  # Refuse undefined symbols at link time rather than at dlopen time.
  target_link_options(${ARG_NAME} PRIVATE "LINKER:--no-undefined")
  if(NOT ARG_NO_INSTALL AND CSF_INSTALL_PLUGIN_DIR)
    install(TARGETS ${ARG_NAME} LIBRARY DESTINATION "${CSF_INSTALL_PLUGIN_DIR}")
  endif()
endfunction()
