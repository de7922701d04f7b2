#pragma once
// Ordering the components of one player from what they require and provide.
#include <cstddef>
#include <string>
#include <vector>

#include "csf/component.hpp"
#include "csf/export.hpp"

namespace csf {

struct ScheduleNode {
  std::string name;
  ComponentKind kind = ComponentKind::other;
  std::vector<RepresentationId> required;
  std::vector<RepresentationId> provided;
};

/// Returns the indices of `nodes` in execution order: every provider before its readers; where
/// that leaves a choice, sensors before filters before strategy before other before skills, then
/// declaration order. `external` are representations the host writes (no provider needed).
/// Throws csf::Error:
///  - schedule_missing_provider: "component 'B' requires 'csf.model.X', which no component
///  provides"
///  - schedule_duplicate_provider: "'csf.model.X' is provided by both 'A' and 'B'"
///  - schedule_cycle: "cycle: 'A' -> csf.model.X -> 'B' -> csf.model.Y -> 'A'"
/// A missing or duplicate provider is reported for every representation at once (one per line).
CSF_API std::vector<std::size_t> build_schedule(const std::vector<ScheduleNode>& nodes,
                                                const std::vector<RepresentationId>& external = {});

}  // namespace csf
