// csf::FileWatch: an edit, a removal and a re-creation count as changes; rearm() takes the
// current version as seen. Times are set explicitly: no sleeping, and coarse stamps still differ.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include <csf/file_watch.hpp>

namespace {

namespace fs = std::filesystem;

class FileWatchTest : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("csf_file_watch_" + std::to_string(testing::UnitTest::GetInstance()->random_seed()) +
            "_" + testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    a_ = dir_ / "a.toml";
    b_ = dir_ / "b.toml";
    touch(a_);
    touch(b_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void touch(const fs::path& file) {
    std::ofstream(file) << "x = " << ++edits_ << "\n";
    fs::last_write_time(file, fs::file_time_type::clock::now() + std::chrono::seconds(edits_));
  }
  fs::path dir_, a_, b_;
  int edits_ = 0;
};

TEST_F(FileWatchTest, AnEditIsAChangeUntilRearmed) {
  csf::FileWatch watch({a_, b_});
  EXPECT_FALSE(watch.changed());
  touch(b_);
  EXPECT_TRUE(watch.changed());
  EXPECT_TRUE(watch.changed());  // polling does not consume it
  watch.rearm();
  EXPECT_FALSE(watch.changed());
}

TEST_F(FileWatchTest, ARemovedOrNewFileIsAChangeAndNeverAnError) {
  csf::FileWatch watch({a_, dir_ / "missing.toml"});
  EXPECT_FALSE(watch.changed());
  fs::remove(a_);
  EXPECT_TRUE(watch.changed());
  watch.rearm();
  EXPECT_FALSE(watch.changed());
  touch(dir_ / "missing.toml");
  EXPECT_TRUE(watch.changed());
}

TEST_F(FileWatchTest, WatchReplacesTheFiles) {
  csf::FileWatch watch({a_});
  watch.watch({b_});
  ASSERT_EQ(watch.files().size(), 1u);
  EXPECT_EQ(watch.files().front(), b_);
  touch(a_);
  EXPECT_FALSE(watch.changed());
  touch(b_);
  EXPECT_TRUE(watch.changed());
  EXPECT_FALSE(csf::FileWatch().changed());
}

}  // namespace
