// io::write_at_offset, the one in-place writer (the GA's append-only run.journal): it cuts and
// appends a regular file of its own and nothing else. Its predecessor in btforge/ga/checkpoint.cpp
// refused only a symbolic link: through a hard link or onto an input it cut the other file.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "btforge/io/atomic_file.hpp"
#include "tests/io/io_test_files.hpp"

namespace btforge {
namespace {

namespace fs = std::filesystem;

using io_testing::fresh_dir;
using io_testing::read_whole;

TEST(WriteAtOffset, CreatesCutsAndAppends) {
  const std::string path = fresh_dir("offset") + "/run.journal";
  EXPECT_EQ(io::write_at_offset(path, 0, "one\n", false), "");
  EXPECT_EQ(io::write_at_offset(path, 4, "two\ntorn", false), "");
  EXPECT_EQ(io::write_at_offset(path, 8, "three\n", true), "");  // the torn tail is cut
  EXPECT_EQ(read_whole(path), "one\ntwo\nthree\n");
}

TEST(WriteAtOffset, RefusesLinksInputsAndOtherFiles) {
  const std::string dir = fresh_dir("offset_refused");
  std::ofstream(dir + "/victim") << "precious";
  fs::create_symlink(dir + "/victim", dir + "/symlink");
  EXPECT_NE(io::write_at_offset(dir + "/symlink", 0, "x", false), "");
  fs::create_hard_link(dir + "/victim", dir + "/hardlink");
  EXPECT_NE(io::write_at_offset(dir + "/hardlink", 0, "x", false).find("one name"), std::string::npos);
  ASSERT_EQ(::mkfifo((dir + "/fifo").c_str(), 0600), 0);
  EXPECT_NE(io::write_at_offset(dir + "/fifo", 0, "x", false), "");  // and does not wait for a reader
  EXPECT_NE(io::write_at_offset(dir, 0, "x", false), "");
  std::ofstream(dir + "/domain.yaml") << "domain: d\n";
  io::protect_input(dir + "/domain.yaml");
  EXPECT_NE(io::write_at_offset(dir + "/domain.yaml", 0, "x", false).find("an input of this run"), std::string::npos);
  EXPECT_EQ(read_whole(dir + "/victim"), "precious");
  EXPECT_EQ(read_whole(dir + "/domain.yaml"), "domain: d\n");
}

}  // namespace
}  // namespace btforge
