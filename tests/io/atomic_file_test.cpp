#include "grasp/io/atomic_file.hpp"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <sys/stat.h>

namespace grasp {
namespace {

namespace fs = std::filesystem;

class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("grasp_atomic_test_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  static std::string read(const fs::path& p) {
    std::ifstream in(p);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  int entries() const {
    int n = 0;
    for (const auto& e : fs::directory_iterator(dir_)) (void)e, ++n;
    return n;
  }
  fs::path dir_;
};

TEST_F(AtomicFile, WritesWholeFileAndLeavesNoTemporary) {
  const std::string path = (dir_ / "out.json").string();
  write_file_atomically(path, "first\n");
  write_file_atomically(path, "second\n");
  EXPECT_EQ(read(path), "second\n");
  EXPECT_EQ(entries(), 1);
}

TEST_F(AtomicFile, FailureLeavesTheOldFileAndNoTemporary) {
  EXPECT_THROW(write_file_atomically((dir_ / "missing" / "x.json").string(), "x"), OutputError);
  EXPECT_EQ(entries(), 0);
}

TEST_F(AtomicFile, NewFilesGetTheUmaskPermissionsAndTheUmaskIsUntouched) {
  const mode_t before = ::umask(022);
  write_file_atomically((dir_ / "a").string(), "a");
  EXPECT_EQ(fs::status(dir_ / "a").permissions(), fs::perms::owner_read | fs::perms::owner_write |
                                                      fs::perms::group_read |
                                                      fs::perms::others_read);
  ::umask(077);
  write_file_atomically((dir_ / "b").string(), "b");
  EXPECT_EQ(fs::status(dir_ / "b").permissions(), fs::perms::owner_read | fs::perms::owner_write);
  const mode_t after = ::umask(before);
  EXPECT_EQ(after, 077u) << "write_file_atomically changed the process umask";
}

TEST_F(AtomicFile, ConcurrentWritersEachLeaveOneWholeFile) {
  std::vector<std::thread> writers;
  for (int t = 0; t < 8; ++t)
    writers.emplace_back([&, t] {
      for (int k = 0; k < 20; ++k)
        write_file_atomically((dir_ / ("f" + std::to_string(t))).string(),
                              std::string(1000 + k, static_cast<char>('a' + t)));
    });
  for (auto& w : writers) w.join();
  EXPECT_EQ(entries(), 8);
  for (int t = 0; t < 8; ++t) {
    const std::string s = read(dir_ / ("f" + std::to_string(t)));
    EXPECT_EQ(s, std::string(1019, static_cast<char>('a' + t)));
    EXPECT_EQ(fs::status(dir_ / ("f" + std::to_string(t))).permissions() & fs::perms::owner_write,
              fs::perms::owner_write);
  }
}

}  // namespace
}  // namespace grasp
