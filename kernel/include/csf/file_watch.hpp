#pragma once
// Whether the files a component was configured from changed since it last read them, for the
// `watch` parameters (ActionSelection's networks, RoleUtilities' fields): polled between cycles,
// one stat per file, so watching costs nothing measurable and needs no thread.
#include <filesystem>
#include <utility>
#include <vector>

#include "csf/export.hpp"

namespace csf {

class CSF_API FileWatch {
 public:
  FileWatch() = default;
  /// Watches `files`, taking their modification times now.
  explicit FileWatch(std::vector<std::filesystem::path> files) { watch(std::move(files)); }

  /// Replaces the watched files (a recompiled network may include others) and takes their times.
  void watch(std::vector<std::filesystem::path> files);
  /// Takes the current times of the watched files again. Called before re-reading them, so that
  /// a broken version is reported once rather than every cycle, and an edit made while reading
  /// still counts as a change.
  void rearm();
  /// Whether a modification time differs from the one taken. A file that disappears or appears
  /// counts as changed: its time is read as "none".
  bool changed() const;
  const std::vector<std::filesystem::path>& files() const { return files_; }

 private:
  std::vector<std::filesystem::path> files_;
  std::vector<std::filesystem::file_time_type> times_;
};

}  // namespace csf
