#pragma once
// Where the data shipped with csf lies: the behavior networks, the role fields and the
// competence areas the defaults of `csf match`, RoleUtilities and CompetenceFallback read.
// Found the way the default plugin directory is (plugin_loader.hpp): beside the kernel library
// that is running, so an installed copy reads its own files and never the source tree it was
// built from, which may be gone.
#include <filesystem>

#include "csf/export.hpp"

namespace csf {

enum class ShippedData {
  networks,     // field_player.ebn, goalkeeper.ebn, common.ebn
  role_fields,  // active.toml, strategic.toml, support.toml (docs/fields.md)
  strategy,     // competence_areas.toml (docs/strategy.md)
};

/// The directory of that data: in the build tree, the source tree's (networks/,
/// fields/definitions/, plugins/strategy/data/); installed, <prefix>/share/csf/<networks|fields|
/// strategy> relative to the installed kernel library. The directory is not checked: a missing
/// file is reported by whoever reads it, with its path.
CSF_API std::filesystem::path shipped_data_dir(ShippedData data);

}  // namespace csf
