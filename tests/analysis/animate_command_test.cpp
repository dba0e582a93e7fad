// tiplab animate on a real run (renders with /usr/bin/python3 and matplotlib).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include "model/model_text.h"

namespace tiplab {
namespace {

using testing::ModelPath;

struct Cmd {
  int code = -1;
  std::string output;
};
Cmd Shell(const std::string& command) {
  Cmd r;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) r.output.append(buf, n);
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}
std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Renders a short clip of a real run: the frames exist, differ, and the GIF has many frames.
TEST(AnimateCommand, RendersFramesThatDiffer) {
  const std::string tiplab = std::string(TIPLAB_BINARY_DIR) + "/tiplab";
  const std::string dir = ::testing::TempDir() + "animate_" + std::to_string(::getpid());
  std::system(("rm -rf '" + dir + "'").c_str());
  const std::string data = std::string(TIPLAB_SOURCE_DIR) + "/tests/experiments/data/";
  Cmd r = Shell(tiplab + " simulate " + ModelPath("paper_scale.yaml") + " " + data +
              "tiny_scenario.yaml --out " + dir + "/sim");
  ASSERT_EQ(r.code, 0) << r.output;
  r = Shell(tiplab + " animate " + dir + "/sim --out " + dir + "/clip.gif --fps 10 --frames 0.05 0.25");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string a = Slurp(dir + "/clip_t0.050.png"), b = Slurp(dir + "/clip_t0.250.png");
  ASSERT_GT(a.size(), 1000u);
  ASSERT_GT(b.size(), 1000u);
  EXPECT_NE(a, b);
  EXPECT_EQ(Slurp(dir + "/clip.gif").substr(0, 6), "GIF89a");
  r = Shell("/usr/bin/python3 -c \"from PIL import Image; print(Image.open('" + dir +
          "/clip.gif').n_frames)\"");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_GE(std::stoi(r.output), 3);
  // Bad input: a wrong extension, a time outside the record, a folder of nothing.
  EXPECT_EQ(Shell(tiplab + " animate " + dir + "/sim --out " + dir + "/clip.txt").code, 2);
  EXPECT_EQ(Shell(tiplab + " animate " + dir + "/sim --out " + dir + "/f.png --frames 99").code, 2);
  EXPECT_EQ(Shell(tiplab + " animate " + dir + "/sim --out " + dir + "/f.png").code, 2);
  EXPECT_EQ(Shell(tiplab + " animate " + dir + " --out " + dir + "/x.gif").code, 2);
  std::system(("rm -rf '" + dir + "'").c_str());
}

}  // namespace
}  // namespace tiplab
