// The descriptor of csf_localization: the robot's own pose. The components register themselves
// with CSF_COMPONENT in their own files.
#include <csf/plugin.hpp>

CSF_PLUGIN("csf_localization", "0.1.0");
