#pragma once
// The three kinds of picture of `csf report --plots`, each in its own file (report_plots.cpp,
// role_timeline.cpp, skill_shares.cpp). Internal to csf_match.
#include <filesystem>
#include <vector>

#include "csf/match/report.hpp"
#include "plot_data.hpp"

namespace csf::match::detail {

/// One trace picture per window of `window_s` seconds within each half (0: per half); appends
/// the files written to `written`.
void write_traces(const PlotData& data, const std::filesystem::path& dir, double window_s,
                  std::vector<std::filesystem::path>& written);
void write_role_timeline(const PlotData& data, const std::filesystem::path& file);
void write_skill_shares(const Report& report, const PlotData& data,
                        const std::filesystem::path& file);

/// "m:ss", for titles and the time axis.
std::string clock(double seconds);

}  // namespace csf::match::detail
