// Checked and atomic file writes: a failed write is an error naming the file, never a silent
// short file.
#include "common/files.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace tiplab {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class Files : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("tiplab_files_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& n) const { return (dir_ / n).string(); }
  fs::path dir_;
};

// /dev/full fails every write with ENOSPC: the disk-full case without a full disk.
TEST_F(Files, AFullDiskIsAnErrorNamingTheFile) {
  try {
    OutputFile f("/dev/full");
    f.write(std::string(100000, 'x'));  // more than stdio's buffer: fails here or at close
    f.close();
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("/dev/full: No space left on device"));
  }
  try {
    OutputFile f("/dev/full");
    f.write("short");  // buffered: the failure shows at close
    f.close();
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot write /dev/full: No space left on device"));
  }
}

TEST_F(Files, AtomicWritesLeaveNoTemporariesAndCreateOnlyOnce) {
  WriteFileAtomically(path("a.json"), "one");
  WriteFileAtomically(path("a.json"), "two");
  EXPECT_EQ(ReadWholeFile(path("a.json")), "two");
  EXPECT_TRUE(CreateFileAtomically(path("b.json"), "first"));
  EXPECT_FALSE(CreateFileAtomically(path("b.json"), "second"));
  EXPECT_EQ(ReadWholeFile(path("b.json")), "first");
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir_)) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 2);  // no temporaries left behind
  EXPECT_THROW(WriteFileAtomically(path("no/such/folder/c.json"), "x"), std::runtime_error);
  EXPECT_THROW(ReadWholeFile(path("missing")), std::runtime_error);
}

}  // namespace
}  // namespace tiplab
