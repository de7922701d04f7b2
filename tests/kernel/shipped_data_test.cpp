// The shipped data as the build tree's kernel finds it: the source tree's copy, every file the
// defaults name present. (The installed layout, <prefix>/share/csf, is proven by the packaging
// test, which installs, plays a match and breaks the installed network.)
#include <gtest/gtest.h>
#include <csf/shipped_data.hpp>

#include <filesystem>

namespace {

namespace fs = std::filesystem;

// tests/ of the source tree.
const fs::path kSource = fs::path(CSF_TEST_SOURCE_DIR).parent_path();

TEST(ShippedData, TheBuildTreesKernelReadsTheSourceTreesData) {
  using csf::ShippedData;
  EXPECT_TRUE(fs::equivalent(csf::shipped_data_dir(ShippedData::networks), kSource / "networks"));
  EXPECT_TRUE(fs::equivalent(csf::shipped_data_dir(ShippedData::role_fields),
                             kSource / "fields" / "definitions"));
  EXPECT_TRUE(fs::equivalent(csf::shipped_data_dir(ShippedData::strategy),
                             kSource / "plugins" / "strategy" / "data"));
}

TEST(ShippedData, EveryFileTheDefaultsNameIsThere) {
  using csf::ShippedData;
  for (const char* f : {"field_player.ebn", "goalkeeper.ebn", "common.ebn"}) {
    EXPECT_TRUE(fs::is_regular_file(csf::shipped_data_dir(ShippedData::networks) / f)) << f;
  }
  for (const char* f : {"active.toml", "strategic.toml", "support.toml"}) {
    EXPECT_TRUE(fs::is_regular_file(csf::shipped_data_dir(ShippedData::role_fields) / f)) << f;
  }
  EXPECT_TRUE(
      fs::is_regular_file(csf::shipped_data_dir(ShippedData::strategy) / "competence_areas.toml"));
}

}  // namespace
