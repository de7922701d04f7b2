// The descriptor of csf_world_model: the robot-side perception filters. The components register
// themselves with CSF_COMPONENT in their own files.
#include <csf/plugin.hpp>

CSF_PLUGIN("csf_world_model", "0.1.0");
