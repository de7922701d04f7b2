// The descriptor of csf_global_integration. GlobalIntegration registers itself with
// CSF_COMPONENT in global_integration.cpp.
#include <csf/plugin.hpp>

CSF_PLUGIN("csf_global_integration", "0.1.0");
