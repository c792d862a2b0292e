// The dem library: the MAIC device as a discrete element model (thesis sec. 4.3, 4.4). This layer
// runs the engine: parameters -> engine inputs (plugin/parse.hpp: species.cpp, device_params.cpp),
// the time loop with progress (plugin/device_run.cpp), engine results -> tables
// (plugin/tables.cpp); the component itself in plugin/component.cpp. Every formula (contacts,
// dipoles, fields, integration, diagnostics) is in engine/.
#include "maic/plugin.hpp"
#include "plugin/component.hpp"

namespace {

using namespace maic;
using namespace maic::dem_plugin;

Library make_library() {
  // The shared materials file (libs/materials): a species bound to a particle of the workflow
  // takes its material's density from it.
  return Library{"dem",
                 MAIC_VERSION_STRING,
                 {device_component()},
                 {{"materials", "materials/materials.yaml"}}};
}

}  // namespace

MAIC_PLUGIN(make_library)
