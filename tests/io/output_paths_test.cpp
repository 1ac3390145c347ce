// What io::write_file_atomically does with what already is at the path:
// devices and FIFOs are written through and stay what they are, symbolic links are followed,
// directories, block devices and the run's own inputs are refused, the temporary is created
// exclusively with an unpredictable name and removed on failure, permission bits are kept. A
// plain rename would replace a FIFO (or /dev/null, as root) with a regular file, and a
// predictable NAME.tmp.PID.N would follow a planted symbolic link.
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "btforge/io/atomic_file.hpp"
#include "btforge/io/input_file.hpp"
#include "tests/io/io_test_files.hpp"

namespace btforge {
namespace {

namespace fs = std::filesystem;

using io_testing::entries;
using io_testing::fresh_dir;
using io_testing::read_whole;

TEST(OutputPaths, AFifoIsWrittenThroughAndStaysAFifo) {
  const std::string dir = fresh_dir("fifo");
  const std::string fifo = dir + "/pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] { received = read_whole(fifo); });
  EXPECT_EQ(io::write_file_atomically(fifo, "through the pipe\n"), "");
  reader.join();
  EXPECT_EQ(received, "through the pipe\n");
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_EQ(entries(dir), std::vector<std::string>{"pipe"});
  fs::remove_all(dir);
}

TEST(OutputPaths, ACharacterDeviceIsWrittenThroughNotReplaced) {
  // /dev/full is a character device whose writes fail with ENOSPC: written through, the error
  // is the device's, and the device is still a device (a rename would replace it).
  struct stat before {};
  ASSERT_EQ(::stat("/dev/full", &before), 0);
  ASSERT_TRUE(S_ISCHR(before.st_mode));
  const std::string error = io::write_file_atomically("/dev/full", "x");
  EXPECT_EQ(error, std::string("cannot write /dev/full: ") + std::strerror(ENOSPC));
  struct stat after {};
  ASSERT_EQ(::stat("/dev/full", &after), 0);
  EXPECT_TRUE(S_ISCHR(after.st_mode));
  EXPECT_EQ(after.st_rdev, before.st_rdev);
}

TEST(OutputPaths, AUnixSocketIsWrittenThrough) {
  const std::string dir = fresh_dir("socket");
  const std::string path = dir + "/sock";
  const int server = ::socket(AF_UNIX, SOCK_STREAM, 0);
  ASSERT_GE(server, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  std::strncpy(address.sun_path, path.c_str(), sizeof address.sun_path - 1);
  ASSERT_EQ(::bind(server, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  ASSERT_EQ(::listen(server, 1), 0);
  std::string received;
  std::thread reader([&] {
    const int client = ::accept(server, nullptr, nullptr);
    char buffer[256];
    ssize_t n;
    while ((n = ::read(client, buffer, sizeof buffer)) > 0) received.append(buffer, static_cast<std::size_t>(n));
    ::close(client);
  });
  EXPECT_EQ(io::write_file_atomically(path, "over the socket"), "");
  reader.join();
  ::close(server);
  EXPECT_EQ(received, "over the socket");
  EXPECT_TRUE(fs::is_socket(path));
  fs::remove_all(dir);
}

TEST(OutputPaths, ASymbolicLinkIsFollowedAndStaysALink) {
  const std::string dir = fresh_dir("symlink");
  fs::create_directories(dir + "/real");
  std::ofstream(dir + "/real/target.txt") << "old";
  fs::create_symlink("real/target.txt", dir + "/link.txt");
  EXPECT_EQ(io::write_file_atomically(dir + "/link.txt", "new"), "");
  EXPECT_TRUE(fs::is_symlink(dir + "/link.txt"));
  EXPECT_EQ(read_whole(dir + "/real/target.txt"), "new");
  // The temporary went to the target's directory and is gone.
  EXPECT_EQ(entries(dir + "/real"), std::vector<std::string>{"target.txt"});
  EXPECT_EQ(entries(dir), (std::vector<std::string>{"link.txt", "real"}));
  fs::remove_all(dir);
}

TEST(OutputPaths, ADanglingLinkIsRefused) {
  const std::string dir = fresh_dir("dangling");
  fs::create_symlink(dir + "/nowhere", dir + "/link");
  const std::string error = io::write_file_atomically(dir + "/link", "x");
  EXPECT_NE(error.find("is a symbolic link to nothing"), std::string::npos) << error;
  EXPECT_FALSE(fs::exists(dir + "/nowhere"));
  fs::remove_all(dir);
}

TEST(OutputPaths, APlantedLinkAtTheOldTemporaryNameIsNotFollowed) {
  // A temporary at a predictable name (NAME.tmp.PID.0) opened with O_CREAT|O_TRUNC would let a
  // link planted there make btforge truncate and overwrite the link's target.
  const std::string dir = fresh_dir("planted");
  std::ofstream(dir + "/victim") << "precious";
  for (int k = 0; k < 4; ++k)
    fs::create_symlink(dir + "/victim", dir + "/out.txt.tmp." + std::to_string(::getpid()) + "." + std::to_string(k));
  EXPECT_EQ(io::write_file_atomically(dir + "/out.txt", "result"), "");
  EXPECT_EQ(read_whole(dir + "/victim"), "precious");
  EXPECT_EQ(read_whole(dir + "/out.txt"), "result");
  fs::remove_all(dir);
}

TEST(OutputPaths, TemporariesAreCreatedExclusivelyWithUnpredictableNames) {
  const std::string dir = fresh_dir("names");
  std::string a, b;
  int fa = -1, fb = -1, sa = -1, sb = -1;
  ASSERT_EQ(io::create_temporary(dir, "out.txt", a, fa, sa), "");
  ASSERT_EQ(io::create_temporary(dir, "out.txt", b, fb, sb), "");
  EXPECT_NE(a, b);
  EXPECT_EQ(fs::path(a).filename().string().rfind(".out.txt.tmp-", 0), 0u) << a;
  EXPECT_EQ(fs::path(a).filename().string().find(std::to_string(::getpid())), std::string::npos)
      << "the name must not be the pid: " << a;
  for (int fd : {fa, fb}) ::close(fd);
  for (const auto& p : {a, b}) fs::remove(p);
  io::release_temporary(sa);
  io::release_temporary(sb);
  fs::remove_all(dir);
}

TEST(OutputPaths, AFailedWriteLeavesNoTemporaryAndTheOldFile) {
  // A file-size limit makes the write itself fail (EFBIG); in a child, so the limit stays there.
  const std::string dir = fresh_dir("efbig");
  std::ofstream(dir + "/out.txt") << "old";
  const pid_t child = ::fork();
  if (child == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    rlimit limit{100, 100};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    const std::string error = io::write_file_atomically(dir + "/out.txt", std::string(1000, 'x'));
    ::_exit(error.rfind("cannot write " + dir + "/out.txt: ", 0) == 0 ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_EQ(read_whole(dir + "/out.txt"), "old");
  EXPECT_EQ(entries(dir), std::vector<std::string>{"out.txt"});
  fs::remove_all(dir);
}

TEST(OutputPaths, AReplacedFileKeepsItsPermissionBits) {
  const std::string dir = fresh_dir("mode");
  const std::string path = dir + "/secret.txt";
  std::ofstream(path) << "old";
  fs::permissions(path, fs::perms::owner_read | fs::perms::owner_write);
  ASSERT_EQ(io::write_file_atomically(path, "new"), "");
  EXPECT_EQ(fs::status(path).permissions() & fs::perms::mask, fs::perms::owner_read | fs::perms::owner_write);
  fs::permissions(path, fs::perms::owner_all | fs::perms::group_read | fs::perms::others_read);
  ASSERT_EQ(io::write_file_atomically(path, "newer"), "");
  EXPECT_EQ(fs::status(path).permissions() & fs::perms::mask,
            fs::perms::owner_all | fs::perms::group_read | fs::perms::others_read);
  fs::remove_all(dir);
}

TEST(OutputPaths, ANewFileGetsTheUmaskNotPrivateMode) {
  const std::string dir = fresh_dir("umask");
  const mode_t old = ::umask(022);
  ASSERT_EQ(io::write_file_atomically(dir + "/new.txt", "x"), "");
  ::umask(old);
  EXPECT_EQ(fs::status(dir + "/new.txt").permissions() & fs::perms::mask,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read | fs::perms::others_read);
  fs::remove_all(dir);
}

TEST(OutputPaths, AProtectedInputIsRefusedUnderEveryName) {
  const std::string dir = fresh_dir("input");
  std::ofstream(dir + "/domain.yaml") << "domain: x\n";
  fs::create_symlink("domain.yaml", dir + "/alias.yaml");
  fs::create_hard_link(dir + "/domain.yaml", dir + "/hard.yaml");
  io::protect_input(dir + "/domain.yaml");
  for (const char* name : {"/domain.yaml", "/alias.yaml", "/hard.yaml"}) {
    const std::string error = io::write_file_atomically(dir + name, "overwritten");
    EXPECT_NE(error.find("is an input of this run"), std::string::npos) << name << ": " << error;
  }
  EXPECT_EQ(read_whole(dir + "/domain.yaml"), "domain: x\n");
  fs::remove_all(dir);
}

TEST(InputFile, ADirectoryAndAnEndlessDeviceAreErrors) {
  std::string content;
  EXPECT_EQ(io::read_input_file("/", content), "is a directory, not a file");
  io::set_max_input_bytes(1 << 20);
  EXPECT_EQ(io::read_input_file("/dev/zero", content),
            "is larger than the 1 MiB input limit (raise it with --max-input-mb)");
  EXPECT_TRUE(content.empty());
  io::set_max_input_bytes(io::kDefaultMaxInputBytes);
  const std::string dir = fresh_dir("input_ok");
  std::ofstream(dir + "/f") << "abc";
  EXPECT_EQ(io::read_input_file(dir + "/f", content), "");
  EXPECT_EQ(content, "abc");
  fs::remove_all(dir);
}

// A link's message is about the link the user named, not only its target.
TEST(InputFile, ALinkToNothingOrToADirectoryIsNamedAsALink) {
  std::string content;
  const std::string dir = fresh_dir("input_links");
  fs::create_directory(dir + "/sub");
  fs::create_symlink(dir + "/nowhere", dir + "/dangling.yaml");
  fs::create_symlink("sub", dir + "/to-dir.yaml");
  EXPECT_EQ(io::read_input_file(dir + "/dangling.yaml", content),
            "is a symbolic link to nothing ('" + dir + "/nowhere' does not exist)");
  EXPECT_EQ(io::read_input_file(dir + "/to-dir.yaml", content),
            "is a symbolic link to a directory ('sub'), not a file");
  EXPECT_EQ(io::read_input_file(dir + "/missing.yaml", content), "cannot open: No such file or directory");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace btforge
