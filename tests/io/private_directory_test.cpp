// io::PrivateDirectory and io::move_into_place: what another program (gnuplot) writes is written
// where nobody else can plant anything, then put in place by write_file_atomically's rules.
// Without them gnuplot would write a fixed name such as DIR/.cost_vs_episodes.png.tmp, which a
// planted symbolic link could redirect onto any file the user can write.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>

#include "btforge/io/atomic_file.hpp"
#include "btforge/io/interrupt.hpp"
#include "tests/io/io_test_files.hpp"

namespace btforge {
namespace {

namespace fs = std::filesystem;

using io_testing::entries;
using io_testing::fresh_dir;
using io_testing::read_whole;

void write(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

TEST(PrivateDirectory, IsFreshUnpredictableOwnerOnlyAndGoneAfterwards) {
  const std::string dir = fresh_dir("private");
  std::string first, second;
  {
    io::PrivateDirectory a, b;
    ASSERT_EQ(a.create(dir, "pic"), "");
    ASSERT_EQ(b.create(dir, "pic"), "");
    first = a.path();
    second = b.path();
    EXPECT_NE(first, second);
    EXPECT_EQ(fs::path(first).parent_path(), fs::path(dir));
    EXPECT_EQ(fs::path(first).filename().string().rfind(".pic.tmp-", 0), 0u) << first;
    struct stat st {};
    ASSERT_EQ(::lstat(first.c_str(), &st), 0);
    EXPECT_TRUE(S_ISDIR(st.st_mode));
    EXPECT_EQ(st.st_mode & 0777, 0700u);
    write(a.file("x.png"), "data");
    fs::create_directory(first + "/sub");
    write(first + "/sub/y", "y");
  }
  EXPECT_FALSE(fs::exists(first));
  EXPECT_FALSE(fs::exists(second));
  EXPECT_TRUE(entries(dir).empty());
}

TEST(PrivateDirectory, MissingParentIsAnError) {
  io::PrivateDirectory d;
  const std::string e = d.create(fresh_dir("private_missing") + "/none", "pic");
  EXPECT_NE(e.find("cannot create a temporary directory in"), std::string::npos) << e;
}

TEST(MoveIntoPlace, FollowsTheOutputRulesAndRemovesTheSource) {
  const std::string dir = fresh_dir("move");
  write(dir + "/victim", "precious");
  fs::create_symlink(dir + "/victim", dir + "/link.png");
  write(dir + "/from", "new picture");
  // A link at the target is followed (docs/commands.md "Files and safety"): the link stays a link.
  EXPECT_EQ(io::move_into_place(dir + "/from", dir + "/link.png"), "");
  EXPECT_TRUE(fs::is_symlink(dir + "/link.png"));
  EXPECT_EQ(read_whole(dir + "/victim"), "new picture");
  EXPECT_FALSE(fs::exists(dir + "/from"));
  // A directory at the target is refused and the source still removed.
  fs::create_directory(dir + "/adir");
  write(dir + "/from", "x");
  EXPECT_NE(io::move_into_place(dir + "/from", dir + "/adir").find("is a directory"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir + "/from"));
  // A source that is a link is not read through.
  fs::create_symlink(dir + "/victim", dir + "/from");
  EXPECT_NE(io::move_into_place(dir + "/from", dir + "/out"), "");
  EXPECT_FALSE(fs::exists(dir + "/out"));
}

TEST(PrivateDirectory, ASignalRemovesItAndItsFiles) {
  const std::string dir = fresh_dir("private_signal");
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    io::install_interrupt_handlers();
    io::PrivateDirectory d;
    if (!d.create(dir, "pic").empty()) ::_exit(3);
    write(d.file("a.png"), "a");
    write(d.file("b.svg"), "b");
    ::raise(SIGTERM);
    ::_exit(4);  // not reached: the handler exits 130
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), io::kExitInterrupted);
  EXPECT_TRUE(entries(dir).empty());
}

}  // namespace
}  // namespace btforge
