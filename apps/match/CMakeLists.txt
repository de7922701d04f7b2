# csf_match: a whole simulated match — CS Freiburg (every player the full plugin stack) against an
# opponent, refereed — and its log. Used by `csf match`, `csf report` and the match tests.
add_library(csf_match STATIC src/match.cpp src/rushers.cpp src/match_log.cpp src/match_config.cpp
  src/report.cpp)
add_library(csf::match ALIAS csf_match)
target_include_directories(csf_match PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(csf_match
  PUBLIC csf::kernel csf::sim Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE csf::dsl csf::planning csf::global_integration_api csf::toml_reader fmt::fmt csf_warnings)
