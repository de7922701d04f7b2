// A plugin entry point returning a descriptor with one field wrong (chosen by a compile
// definition), as a plugin from another csf build or another compiler would.
#include <csf/plugin.hpp>

#ifndef TEST_MAGIC
#define TEST_MAGIC CSF_PLUGIN_MAGIC
#endif
#ifndef TEST_ABI
#define TEST_ABI CSF_ABI_VERSION
#endif
#ifndef TEST_TAG
#define TEST_TAG CSF_COMPILER_TAG
#endif

extern "C" __attribute__((visibility("default"))) const csf_plugin_descriptor* csf_plugin_entry(
    void) {
  static const csf_plugin_descriptor descriptor{
      TEST_MAGIC, TEST_ABI, sizeof(csf_plugin_descriptor), TEST_TAG, "bad", "0.0.0", 0, nullptr};
  return &descriptor;
}
