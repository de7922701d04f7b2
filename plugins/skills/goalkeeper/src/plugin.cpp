// The descriptor of csf_skill_goalkeeper: the goalkeeper's six tactics (paper V-A, Fig. 13), one
// skill component each, registered with CSF_COMPONENT in their own files.
// docs/skills_goalkeeper.md.
#include <csf/plugin.hpp>

CSF_PLUGIN("csf_skill_goalkeeper", "0.1.0");
