// A shared library that is not a csf plugin: it exports a function, but no csf_plugin_entry.
extern "C" int some_other_library_function(void) {
  return 42;
}
