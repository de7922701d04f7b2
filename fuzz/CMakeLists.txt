# libFuzzer targets (clang only): configure with -DCMAKE_CXX_COMPILER=clang++ -DCSF_BUILD_FUZZERS=ON.
# scripts/fuzz.sh builds and runs them for a bounded time; CI calls it.
add_executable(ebn_fuzzer ebn_fuzzer.cpp)
target_link_libraries(ebn_fuzzer PRIVATE csf::dsl)
target_link_options(ebn_fuzzer PRIVATE -fsanitize=fuzzer)
set_target_properties(ebn_fuzzer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
