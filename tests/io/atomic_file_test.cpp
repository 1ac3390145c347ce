// io::write_file_atomically's contract: the whole content lands under the name, an existing file
// is replaced, no temporary is left behind (on success or failure), and a failure names the path
// and the system's reason.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "btforge/io/atomic_file.hpp"
#include "tests/io/io_test_files.hpp"

namespace btforge {
namespace {

namespace fs = std::filesystem;

using io_testing::entries;
using io_testing::fresh_dir;
using io_testing::read_whole;

TEST(AtomicFile, WritesTheWholeContent) {
  const std::string dir = fresh_dir("writes");
  const std::string path = dir + "/out.bin";
  const std::string content = std::string("line\n\0binary\xff", 13) + std::string(1 << 20, 'x');
  ASSERT_EQ(io::write_file_atomically(path, content), "");
  EXPECT_EQ(read_whole(path), content);
  ASSERT_EQ(io::write_file_atomically(path, ""), "");
  EXPECT_TRUE(fs::exists(path));
  EXPECT_EQ(read_whole(path), "");
  fs::remove_all(dir);
}

TEST(AtomicFile, ReplacesAnExistingFile) {
  const std::string dir = fresh_dir("replaces");
  const std::string path = dir + "/f.txt";
  std::ofstream(path) << "a much longer previous content that must not survive in part\n";
  ASSERT_EQ(io::write_file_atomically(path, "two"), "");
  EXPECT_EQ(read_whole(path), "two");
  ASSERT_EQ(io::write_file_atomically(path, "three", io::Durability::Process), "");
  EXPECT_EQ(read_whole(path), "three");
  fs::remove_all(dir);
}

// A file the user may not write is not replaced although its directory allows the rename, as
// `>` would refuse it. Run as an unprivileged user (root may write anything): under root the
// writer runs in a child that drops to nobody.
TEST(AtomicFile, AFileTheUserMayNotWriteIsLeftAlone) {
  const std::string dir = fresh_dir("read_only");
  fs::permissions(dir, fs::perms::all);  // anyone may create and rename in it
  const std::string path = dir + "/ro.xml";
  std::ofstream(path) << "precious\n";
  fs::permissions(path, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  const auto attempt = [&] { return io::write_file_atomically(path, "new"); };
  if (::geteuid() == 0) {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      if (::setgid(65534) != 0 || ::setuid(65534) != 0) ::_exit(3);
      const std::string e = attempt();
      ::_exit(e.find("Permission denied") != std::string::npos ? 0 : e.empty() ? 1 : 2);
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << "1: replaced, 2: another error, 3: could not drop to nobody";
  } else {
    EXPECT_NE(attempt().find("cannot open " + path + " for writing: Permission denied"), std::string::npos);
  }
  EXPECT_EQ(read_whole(path), "precious\n");
  EXPECT_EQ(entries(dir).size(), 1u);  // no temporary left
  fs::remove_all(dir);
}

TEST(AtomicFile, LeavesNoTemporaryBehind) {
  const std::string dir = fresh_dir("no_temporary");
  for (int k = 0; k < 5; ++k) {
    ASSERT_EQ(io::write_file_atomically(dir + "/f.txt", std::to_string(k)), "");
    ASSERT_EQ(io::write_file_atomically(dir + "/g.txt", std::to_string(k), io::Durability::Process), "");
  }
  std::vector<std::string> names = entries(dir);
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"f.txt", "g.txt"}));
  fs::remove_all(dir);
}

TEST(AtomicFile, ReportsAMissingDirectoryWithPathAndReason) {
  const std::string dir = fresh_dir("missing") + "/no/such/dir";
  const std::string path = dir + "/out.json";
  const std::string error = io::write_file_atomically(path, "x");
  EXPECT_EQ(error, "cannot open " + path + " for writing: " + std::strerror(ENOENT));
  EXPECT_FALSE(fs::exists(dir));
  fs::remove_all(fs::path(dir).parent_path().parent_path());
}

TEST(AtomicFile, ADirectoryIsRefusedAndLeftAlone) {
  const std::string dir = fresh_dir("directory");
  const std::string path = dir + "/taken";
  fs::create_directories(path + "/inside");
  const std::string error = io::write_file_atomically(path, "x");
  EXPECT_EQ(error, path + " is a directory; give a file name");
  EXPECT_EQ(io::output_problem(path), error);
  EXPECT_TRUE(fs::is_directory(path + "/inside"));
  EXPECT_EQ(entries(dir), std::vector<std::string>{"taken"});
  fs::remove_all(dir);
}

TEST(AtomicFile, ConcurrentWritersNeverShareATemporary) {
  // Threads of one process have one pid: the temporary's name must still differ per call.
  const std::string dir = fresh_dir("concurrent");
  const std::string path = dir + "/f.txt";
  std::vector<std::string> errors(4);
  std::vector<std::thread> writers;
  for (std::size_t t = 0; t < errors.size(); ++t)
    writers.emplace_back([&, t] {
      const std::string content(100000, static_cast<char>('a' + t));
      for (int k = 0; k < 20 && errors[t].empty(); ++k)
        errors[t] = io::write_file_atomically(path, content, io::Durability::Process);
    });
  for (auto& w : writers) w.join();
  for (const auto& e : errors) EXPECT_EQ(e, "");
  const std::string final_content = read_whole(path);
  ASSERT_EQ(final_content.size(), 100000u);
  EXPECT_EQ(final_content, std::string(100000, final_content[0]));
  EXPECT_EQ(entries(dir), std::vector<std::string>{"f.txt"});
  fs::remove_all(dir);
}

}  // namespace
}  // namespace btforge
