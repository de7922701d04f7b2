# Plugins built only for the loader tests: one good one, and one for each way a file can be
# refused. Each lands in its own directory under ${CMAKE_CURRENT_BINARY_DIR}, never on the default
# search path.
set(CSF_TEST_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR} PARENT_SCOPE)

function(csf_test_plugin name)
  csf_add_plugin(NAME ${name} SOURCES ${ARGN} OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${name} NO_INSTALL)
endfunction()

csf_test_plugin(good_plugin good_plugin.cpp)
csf_test_plugin(dup_a dup_component.cpp)
csf_test_plugin(dup_b dup_component.cpp)
csf_test_plugin(dup_within dup_within.cpp)
csf_test_plugin(throwing_plugin throwing_plugin.cpp)

# A library without an entry point.
add_library(no_entry MODULE no_entry.cpp)
set_target_properties(no_entry PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/no_entry)

# Hand-made descriptors with one field wrong each.
foreach(variant bad_magic bad_abi bad_tag)
  add_library(${variant} MODULE bad_descriptor.cpp)
  target_link_libraries(${variant} PRIVATE csf::kernel)
  set_target_properties(${variant} PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${variant})
endforeach()
target_compile_definitions(bad_magic PRIVATE TEST_MAGIC=0x1234567890abcdefull)
target_compile_definitions(bad_abi PRIVATE TEST_ABI=999u)
target_compile_definitions(bad_tag PRIVATE "TEST_TAG=\"othercc-1/otherlib\"")

# A text file with a shared library's name.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/not_a_library)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/not_a_library/libnot_a_library.so "this is not a shared library\n")

add_custom_target(csf_test_plugins DEPENDS good_plugin dup_a dup_b dup_within throwing_plugin no_entry
                                           bad_magic bad_abi bad_tag)
