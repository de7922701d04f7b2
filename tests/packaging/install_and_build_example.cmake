# Installs the built tree into a fresh prefix and builds + tests examples/hello_skill against it,
# exactly as a plugin author outside the tree would (find_package(csf)).
foreach(var CSF_BINARY_DIR CSF_SOURCE_DIR WORK_DIR GENERATOR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "${var} is not set")
  endif()
endforeach()

set(prefix ${WORK_DIR}/prefix)
set(build ${WORK_DIR}/hello_skill)
file(REMOVE_RECURSE ${WORK_DIR})

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result)
  if(NOT result EQUAL 0)
    string(JOIN " " command ${ARGN})
    message(FATAL_ERROR "failed (${result}): ${command}")
  endif()
endfunction()

run(${CMAKE_COMMAND} --install ${CSF_BINARY_DIR} --prefix ${prefix})
if(NOT EXISTS ${prefix}/lib/cmake/csf/csfConfig.cmake AND NOT EXISTS ${prefix}/lib64/cmake/csf/csfConfig.cmake)
  file(GLOB_RECURSE found ${prefix}/*csfConfig.cmake)
  if(NOT found)
    message(FATAL_ERROR "no csfConfig.cmake installed under ${prefix}")
  endif()
endif()

set(extra_flags "")
if(SANITIZE)
  set(extra_flags "-fsanitize=${SANITIZE} -fno-omit-frame-pointer")
endif()
run(${CMAKE_COMMAND} -S ${CSF_SOURCE_DIR}/examples/hello_skill -B ${build} -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
    "-DCMAKE_CXX_FLAGS=${extra_flags}" "-DCMAKE_EXE_LINKER_FLAGS=${extra_flags}"
    "-DCMAKE_MODULE_LINKER_FLAGS=${extra_flags}" -DCMAKE_BUILD_TYPE=RelWithDebInfo)
run(${CMAKE_COMMAND} --build ${build})
run(${CMAKE_CTEST_COMMAND} --test-dir ${build} --output-on-failure)

# The installed csf finds the plugin through CSF_PLUGIN_PATH and lists it.
file(GLOB csf_exe ${prefix}/bin/csf)
execute_process(COMMAND ${CMAKE_COMMAND} -E env CSF_PLUGIN_PATH=${build}/plugins ${prefix}/bin/csf plugins --format json
                RESULT_VARIABLE result OUTPUT_VARIABLE out)
if(NOT result EQUAL 0 OR NOT out MATCHES "\"GoToPose\"")
  message(FATAL_ERROR "installed csf did not list the example's GoToPose (exit ${result}):\n${out}")
endif()

# The installed csf and plugins read the installed copy of the shipped data (networks, role
# fields, competence areas), not the source tree's, which may be gone.
foreach(data networks/field_player.ebn networks/goalkeeper.ebn networks/common.ebn
             fields/active.toml fields/strategic.toml fields/support.toml
             strategy/competence_areas.toml)
  if(NOT EXISTS ${prefix}/share/csf/${data})
    message(FATAL_ERROR "share/csf/${data} is not installed")
  endif()
endforeach()
execute_process(COMMAND ${prefix}/bin/csf plugins --format json
                RESULT_VARIABLE result OUTPUT_VARIABLE out)
foreach(default "${prefix}/share/csf/fields" "${prefix}/share/csf/strategy/competence_areas.toml")
  string(FIND "${out}" "\"${default}\"" at)
  if(NOT result EQUAL 0 OR at EQUAL -1)
    message(FATAL_ERROR "the installed plugins' defaults do not name ${default} (exit ${result})")
  endif()
endforeach()
run(${prefix}/bin/csf match --seconds 2 --quiet --log ${WORK_DIR}/installed_match.log)
# Proof that the match read the installed network: broken, the installed copy stops it.
file(WRITE ${prefix}/share/csf/networks/field_player.ebn "network broken {\n")
execute_process(COMMAND ${prefix}/bin/csf match --seconds 2 --quiet
                RESULT_VARIABLE result ERROR_VARIABLE err OUTPUT_VARIABLE out)
string(FIND "${err}${out}" "${prefix}/share/csf/networks/field_player.ebn" at)
if(result EQUAL 0 OR at EQUAL -1)
  message(FATAL_ERROR "a broken installed network did not stop the installed csf match "
                      "(exit ${result}):\n${err}${out}")
endif()
message(STATUS "installed package builds and tests examples/hello_skill, and plays a match from "
               "its own data")
