# csf_match: a whole simulated match — CS Freiburg (every player the full plugin stack) against an
# opponent, refereed — and its log. Used by `csf match`, `csf report` and the match tests.
add_library(csf_match STATIC src/match.cpp src/rushers.cpp src/match_log.cpp src/match_config.cpp
  src/report.cpp)
add_library(csf::match ALIAS csf_match)
# csf report --plots: the traces through csf::sim's renderer, the charts with Cairo directly
# (private: no public header of csf_match includes it).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
target_sources(csf_match PRIVATE src/report_plots.cpp src/plot_data.cpp src/plot_layout.cpp
  src/chart_canvas.cpp src/role_timeline.cpp src/skill_shares.cpp)
target_include_directories(csf_match PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(csf_match
  PUBLIC csf::kernel csf::sim Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE csf::dsl csf::planning csf::global_integration_api csf::toml_reader fmt::fmt PkgConfig::CAIRO csf_warnings)
