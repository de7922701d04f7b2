# csf::fields — potential fields and the geometry under them (paper IV-A). Two parts, each in its
# own list file and static library:
#  - geometry.cmake → csf_fields_geometry: CGAL, confined to a few .cpp files behind a plain
#    interface (no CGAL in any header);
#  - potential.cmake → csf_fields_potential: field terms, role fields, field definitions and
#    scenes as data files.
# csf::fields is both; link it (strategy plugins, skills, `csf field`).
add_library(csf_fields INTERFACE)
add_library(csf::fields ALIAS csf_fields)
# Where the shipped field definitions and scenes are, for tests and the command's defaults.
set(CSF_FIELDS_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}" CACHE INTERNAL "")

include(geometry.cmake)
include(potential.cmake)
foreach(part csf_fields_geometry csf_fields_potential)
  if(TARGET ${part})
    target_link_libraries(csf_fields INTERFACE ${part})
  endif()
endforeach()
