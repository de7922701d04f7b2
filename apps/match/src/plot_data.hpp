#pragma once
// What the pictures of `csf report --plots` read from a match log, checked once: a cycle that
// lacks a key or has one of the wrong type is a csf::Error(config_invalid) naming the cycle,
// never an exception from the JSON library. Internal to csf_match.
#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

#include <csf/model/geometry.hpp>

#include "csf/match/report.hpp"

namespace csf::match::detail {

struct PlotPlayer {
  int number = 0;
  model::Pose2D truth;
  std::string role;
};

struct PlotEvent {
  double t = 0.0;
  std::string kind;  // EventKind name
  std::string team;  // "own", "opponent" or "" (none)
};

struct PlotCycle {
  double t = 0.0;
  int half = 1;
  Eigen::Vector2d ball = Eigen::Vector2d::Zero();
  std::optional<Eigen::Vector2d> global_ball;
  std::vector<model::Pose2D> opponents;
  std::vector<PlotPlayer> players;
  std::vector<PlotEvent> events;
};

struct PlotData {
  std::string field = "2001";
  std::string opponent;
  double period_s = 0.1;
  int goalkeeper = 1;
  std::vector<PlotCycle> cycles;
  std::vector<int> field_players;  // shirt numbers seen, goalkeeper excluded, ascending
};

PlotData plot_data(const MatchLogData& log);

}  // namespace csf::match::detail
