// The plugin loader: each way a file can be refused gives one message naming the file and the
// reason; a good plugin loads and stays loaded while its objects live.
#include <dlfcn.h>
#include <gtest/gtest.h>
#include <csf/model/geometry.hpp>
#include <csf/plugin_loader.hpp>
#include <csf/registry.hpp>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>

namespace {

namespace fs = std::filesystem;

fs::path plugin_file(const std::string& name) {
  return fs::path(CSF_TEST_PLUGIN_DIR) / name / ("lib" + name + ".so");
}

// Loads a file expecting refusal; returns the error.
csf::Error refusal(const fs::path& file) {
  try {
    csf::load_plugin(file);
  } catch (const csf::Error& e) {
    return e;
  }
  ADD_FAILURE() << file << " was not refused";
  return csf::Error(csf::ErrorCode::io, "");
}

TEST(PluginLoader, LoadsAGoodPluginWithItsDescriptorAndComponents) {
  const csf::LoadedPlugin plugin = csf::load_plugin(plugin_file("good_plugin"));
  EXPECT_EQ(plugin.name, "good_plugin");
  EXPECT_EQ(plugin.version, "1.2.3");
  EXPECT_EQ(plugin.abi_version, csf::kernel_abi_version());
  EXPECT_EQ(plugin.compiler_tag, csf::kernel_compiler_tag());
  ASSERT_EQ(plugin.components.size(), 2u);
  EXPECT_EQ(plugin.components[0].spec.name(), "PoseSource");
  EXPECT_EQ(plugin.components[0].spec.kind(), csf::ComponentKind::sensor);
  EXPECT_EQ(plugin.components[1].spec.name(), "Creep");
  EXPECT_EQ(plugin.components[1].spec.kind(), csf::ComponentKind::skill);
  ASSERT_EQ(plugin.components[0].spec.provided().size(), 1u);
  EXPECT_EQ(plugin.components[0].spec.provided()[0].id,
            csf::representation_id<csf::model::Pose2D>());
}

TEST(PluginLoader, RefusesAFileThatIsNotASharedLibrary) {
  const auto file = plugin_file("not_a_library");
  const csf::Error e = refusal(file);
  EXPECT_EQ(e.code(), csf::ErrorCode::plugin_not_a_library);
  EXPECT_EQ(std::string(e.what()), file.string() + ": not a shared library (no ELF header)");
}

TEST(PluginLoader, RefusesADirectoryAndAMissingFile) {
  EXPECT_EQ(refusal(CSF_TEST_PLUGIN_DIR).code(), csf::ErrorCode::plugin_not_a_library);
  EXPECT_EQ(refusal(plugin_file("no_such_plugin")).code(), csf::ErrorCode::plugin_not_a_library);
}

TEST(PluginLoader, RefusesALibraryWithoutEntryPoint) {
  const auto file = plugin_file("no_entry");
  const csf::Error e = refusal(file);
  EXPECT_EQ(e.code(), csf::ErrorCode::plugin_no_entry_point);
  EXPECT_EQ(std::string(e.what()), file.string() +
                                       ": no entry point 'csf_plugin_entry' (not a csf plugin, or "
                                       "CSF_PLUGIN(...) is missing)");
}

TEST(PluginLoader, RefusesAWrongMagicNumber) {
  const auto file = plugin_file("bad_magic");
  const csf::Error e = refusal(file);
  EXPECT_EQ(e.code(), csf::ErrorCode::plugin_bad_magic);
  EXPECT_EQ(std::string(e.what()),
            file.string() +
                ": wrong magic number 0x1234567890abcdef (expected 0x4353462d504c5547): "
                "not a csf plugin descriptor");
}

TEST(PluginLoader, RefusesAnotherAbiVersion) {
  const auto file = plugin_file("bad_abi");
  const csf::Error e = refusal(file);
  EXPECT_EQ(e.code(), csf::ErrorCode::plugin_abi_mismatch);
  EXPECT_EQ(std::string(e.what()),
            file.string() + ": built for kernel ABI version 999, this kernel has ABI version " +
                std::to_string(csf::kernel_abi_version()) +
                "; rebuild the plugin against this csf");
}

TEST(PluginLoader, RefusesAnotherCompilerTag) {
  const auto file = plugin_file("bad_tag");
  const csf::Error e = refusal(file);
  EXPECT_EQ(e.code(), csf::ErrorCode::plugin_compiler_mismatch);
  EXPECT_EQ(std::string(e.what()),
            file.string() + ": built with compiler tag 'othercc-1/otherlib', this kernel with '" +
                csf::kernel_compiler_tag() +
                "'; rebuild the plugin with the kernel's compiler and standard library");
}

TEST(PluginLoader, RefusesTwoComponentsOfOneNameInOnePlugin) {
  const auto file = plugin_file("dup_within");
  const csf::Error e = refusal(file);
  EXPECT_EQ(e.code(), csf::ErrorCode::duplicate_component);
  EXPECT_EQ(std::string(e.what()),
            file.string() + ": component name 'PoseSource' is registered twice in this plugin");
}

TEST(ComponentRegistry, RefusesAComponentNameAlreadyProvidedByAnotherPlugin) {
  csf::ComponentRegistry registry;
  const auto errors = registry.load_all({plugin_file("dup_a"), plugin_file("dup_b")});
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].code, csf::ErrorCode::duplicate_component);
  EXPECT_EQ(errors[0].message, plugin_file("dup_b").string() +
                                   ": component 'PoseSource' is already provided by " +
                                   plugin_file("dup_a").string());
  // The first one stays usable.
  ASSERT_NE(registry.find("PoseSource"), nullptr);
  EXPECT_EQ(registry.find("PoseSource")->plugin_file, plugin_file("dup_a"));
}

TEST(ComponentRegistry, ScanningADirectoryReportsEveryRefusedFileAndLoadsTheRest) {
  // All the test plugins in one directory, as a user's messy plugin folder would be.
  const fs::path dir =
      fs::temp_directory_path() / ("csf_loader_scan_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const char* name :
       {"good_plugin", "no_entry", "bad_magic", "bad_abi", "bad_tag", "not_a_library"}) {
    fs::copy_file(plugin_file(name), dir / plugin_file(name).filename());
  }
  fs::copy_file(plugin_file("good_plugin"), dir / "README.txt");  // not *.so: not a candidate
  csf::ComponentRegistry registry;
  const auto errors = registry.load_all({dir});
  EXPECT_EQ(errors.size(), 5u);
  std::set<csf::ErrorCode> codes;
  for (const auto& e : errors) {
    codes.insert(e.code);
    EXPECT_EQ(e.message.rfind(e.file.string() + ": ", 0), 0u) << e.message;
  }
  EXPECT_EQ(codes.size(), 5u);
  ASSERT_EQ(registry.plugins().size(), 1u);
  EXPECT_NE(registry.find("Creep"), nullptr);
  fs::remove_all(dir);
}

TEST(ComponentRegistry, AMissingSearchPathEntryIsReported) {
  csf::ComponentRegistry registry;
  const auto errors = registry.load_all({"/nonexistent/csf/plugins"});
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].message, "/nonexistent/csf/plugins: no such file or directory");
}

TEST(ComponentRegistry, UnknownComponentSuggestsTheClosestName) {
  csf::ComponentRegistry registry;
  ASSERT_TRUE(registry.load_all({plugin_file("good_plugin")}).empty());
  try {
    registry.get("PoseSorce");
    FAIL();
  } catch (const csf::Error& e) {
    EXPECT_EQ(e.code(), csf::ErrorCode::unknown_component);
    EXPECT_EQ(std::string(e.what()), "unknown component 'PoseSorce'; did you mean 'PoseSource'?");
  }
}

TEST(ComponentRegistry, LibraryStaysLoadedWhileAnInstanceLives) {
  const auto file = plugin_file("good_plugin");
  csf::ComponentInstance instance;
  {
    csf::ComponentRegistry registry;
    ASSERT_TRUE(registry.load_all({file}).empty());
    instance = registry.instantiate("PoseSource", {{"step", 0.25, {}}});
  }
  // The registry is gone; the library must still be mapped (RTLD_NOLOAD finds it only then).
  void* still = dlopen(file.c_str(), RTLD_NOW | RTLD_NOLOAD);
  ASSERT_NE(still, nullptr);
  dlclose(still);
  // And the instance still works: its code lives in that library.
  csf::Blackboard bb;
  bb.ensure(csf::RepresentationRef::of<csf::model::Pose2D>());
  csf::Context ctx(bb, instance.type->spec, {}, {}, 0);
  instance.object->tick(ctx);
  EXPECT_DOUBLE_EQ(bb.get<csf::model::Pose2D>().x, 0.25);
}

TEST(ComponentRegistry, LibraryCodeStaysMappedAfterTheLastUserIsGone) {
  // Libraries a plugin uses may keep its objects in process-wide caches until exit (OMPL's
  // SelfConfig): the code must outlive every handle (RTLD_NODELETE).
  const auto file = plugin_file("throwing_plugin");
  {
    csf::ComponentRegistry registry;
    ASSERT_TRUE(registry.load_all({file}).empty());
    auto instance = registry.instantiate("Faulty", {});
  }
  void* still = dlopen(file.c_str(), RTLD_NOW | RTLD_NOLOAD);
  EXPECT_NE(still, nullptr);
  if (still) dlclose(still);
}

TEST(PluginSearchPath, ExplicitDirectoriesComeFirstThenTheEnvironment) {
  ::setenv("CSF_PLUGIN_PATH", "/opt/a:/opt/b", 1);
  const auto path = csf::plugin_search_path({"/first"}, false);
  ::unsetenv("CSF_PLUGIN_PATH");
  ASSERT_EQ(path.size(), 3u);
  EXPECT_EQ(path[0], "/first");
  EXPECT_EQ(path[1], "/opt/a");
  EXPECT_EQ(path[2], "/opt/b");
}

}  // namespace
