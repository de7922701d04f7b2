// The plugin's descriptor: its name and version. Components register themselves with
// CSF_COMPONENT in their own files.
#include <csf/plugin.hpp>

CSF_PLUGIN("hello_skill", "0.1.0");
