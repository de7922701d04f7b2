#pragma once
// Line segments for self-localization by line matching (paper III-A): those found in a laser
// scan (fitted to the scan points on the walled field, or candidate lines merged from the
// "virtual lines" between poles on the 2002 field) and those of the a-priori model of the field
// they are matched with.
#include <Eigen/Core>

namespace csf::perception {

/// A line segment found in a scan, in the robot frame (metres).
struct ScanLine {
  Eigen::Vector2d a = Eigen::Vector2d::Zero();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  // What it was made of: scan points (walls) or virtual lines (poles).
  int support = 0;

  double length() const { return (b - a).norm(); }
};

/// A line of the a-priori field model, in the global frame (metres).
struct ModelLine {
  Eigen::Vector2d a = Eigen::Vector2d::Zero();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();

  double length() const { return (b - a).norm(); }
};

}  // namespace csf::perception
