// The plugin descriptor of csf_sim_sensors (its components register themselves).
#include <csf/plugin.hpp>

CSF_PLUGIN("csf_sim_sensors", "0.1.0");
