// The descriptor of csf_strategy: role utilities, role negotiation and the fall-back (paper
// IV-B). The components register themselves with CSF_COMPONENT in their own files.
#include <csf/plugin.hpp>

CSF_PLUGIN("csf_strategy", "0.1.0");
