// Built twice (dup_a, dup_b): two plugins offering a component of the same name.
#include "test_components.hpp"

CSF_PLUGIN("dup", "1.0.0");
CSF_COMPONENT(csf_test::PoseSource);
