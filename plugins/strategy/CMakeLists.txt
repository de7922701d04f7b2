# csf_strategy: role utilities (eq. 16), role negotiation and the communication fall-back (paper
# IV-B). docs/strategy.md describes components, parameters and the competence-area file. The
# plain logic (utility math, assignment, hysteresis, areas) is the static csf_strategy_logic,
# testable and benchmarkable without the kernel's plugin machinery; the components are thin.
add_library(csf_strategy_logic STATIC
  src/utility.cpp
  src/negotiation.cpp
  src/negotiator.cpp
  src/competence.cpp
  src/path_book.cpp)
add_library(csf::strategy_logic ALIAS csf_strategy_logic)
target_include_directories(csf_strategy_logic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(csf_strategy_logic
  PUBLIC csf::kernel Eigen3::Eigen
  PRIVATE csf::fields csf::toml_reader fmt::fmt csf_warnings)
# The shipped data, for the tests: the competence areas here, the role fields of fields/.
set(CSF_STRATEGY_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data" CACHE INTERNAL "")

csf_add_plugin(NAME csf_strategy
  SOURCES
    src/plugin.cpp
    src/fallback_component.cpp
    src/role_utilities_component.cpp
    src/role_negotiation_component.cpp
    src/path_sharing_component.cpp
  LINK csf_strategy_logic csf::fields)
# Their default paths: csf::shipped_data_dir (the source tree's data, or the installed copy's).

if(CSF_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # Plain logic, no plugin.
  add_executable(csf_strategy_logic_test
    test/utility_test.cpp
    test/negotiation_test.cpp
    test/competence_test.cpp
    test/path_book_test.cpp)
  target_link_libraries(csf_strategy_logic_test PRIVATE csf_strategy_logic GTest::gtest_main
                                                        csf_warnings)
  target_compile_definitions(csf_strategy_logic_test PRIVATE
    CSF_STRATEGY_DATA_DIR="${CSF_STRATEGY_DATA_DIR}")
  gtest_discover_tests(csf_strategy_logic_test DISCOVERY_MODE PRE_TEST)
  # The components, loaded by path exactly as the kernel would, in a simulated message exchange.
  add_executable(csf_strategy_test
    test/components_test.cpp
    test/team_negotiation_test.cpp
    test/fallback_test.cpp
    test/role_utilities_watch_test.cpp)
  target_link_libraries(csf_strategy_test PRIVATE csf::testing csf_strategy_logic csf::planning
                                                  GTest::gtest_main csf_warnings)
  target_compile_definitions(csf_strategy_test PRIVATE
    CSF_STRATEGY_PLUGIN="$<TARGET_FILE:csf_strategy>"
    CSF_STRATEGY_DATA_DIR="${CSF_STRATEGY_DATA_DIR}"
    CSF_FIELDS_DEFINITIONS_DIR="${CSF_FIELDS_DATA_DIR}/definitions")
  add_dependencies(csf_strategy_test csf_strategy)
  gtest_discover_tests(csf_strategy_test DISCOVERY_MODE PRE_TEST)
endif()
