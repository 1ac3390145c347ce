// Result files are written atomically: a writer killed at any moment leaves the
// previous complete file or the new complete one, never a torn one. A child process rewrites a
// large file in a loop with io::write_file_atomically and is SIGKILLed at random moments; after
// every kill the file must be one whole version. The same harness run against a plain truncating
// writer must catch torn files, which shows the check can fail.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <thread>

#include "btforge/io/atomic_file.hpp"

namespace btforge {
namespace {

constexpr std::size_t kFileSize = 4 << 20;

// Version v: a header, kFileSize bytes in all, filler that depends on v, a trailer.
std::string version_content(unsigned v) {
  const std::string head = "version " + std::to_string(v) + "\n";
  const std::string tail = "end " + std::to_string(v) + "\n";
  std::string out = head;
  out.append(kFileSize - head.size() - tail.size(), static_cast<char>('a' + v % 26));
  out += tail;
  return out;
}

std::string read_whole(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The version whose complete content `text` is, or -1 when it is torn or foreign.
long complete_version(const std::string& text) {
  unsigned v = 0;
  if (std::sscanf(text.c_str(), "version %u\n", &v) != 1) return -1;
  return text == version_content(v) ? static_cast<long>(v) : -1;
}

void remove_temporaries(const std::string& path) {
  const std::filesystem::path p(path);
  for (const auto& entry : std::filesystem::directory_iterator(p.parent_path()))
    if (entry.path().filename().string().rfind("." + p.filename().string() + ".tmp-", 0) == 0)
      std::filesystem::remove(entry.path());
}

bool temporary_exists(const std::string& path) {
  const std::filesystem::path p(path);
  for (const auto& entry : std::filesystem::directory_iterator(p.parent_path()))
    if (entry.path().filename().string().rfind("." + p.filename().string() + ".tmp-", 0) == 0) return true;
  return false;
}

struct KillStats {
  int rounds = 0;
  int torn = 0;              // the file was not one complete version after a kill
  int killed_mid_write = 0;  // a temporary was left behind: the kill hit a write in progress
  int advanced = 0;          // the file held a newer version than before the round
};

// Forks `rounds` writers that loop `write(path, version_content(v))` for v = next, next + 1,
// next, ... and kills each at a random moment below `max_delay`.
KillStats kill_writers(const std::string& path, int rounds, std::chrono::microseconds max_delay,
                       const std::function<void(const std::string&, const std::string&)>& write) {
  KillStats stats;
  std::mt19937 rng(7);
  std::uniform_int_distribution<long> delay(0, max_delay.count());
  unsigned next = 1;
  long last = complete_version(read_whole(path));
  for (int r = 0; r < rounds; ++r) {
    const pid_t child = ::fork();
    if (child == 0) {
      ::alarm(60);  // never outlive a parent that died
      // Two versions built once and written in turn, so the child spends its time writing.
      const std::string versions[2] = {version_content(next), version_content(next + 1)};
      for (unsigned k = 0;; ++k) write(path, versions[k % 2]);
    }
    if (child < 0) {
      ADD_FAILURE() << "fork failed";
      return stats;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(delay(rng)));
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    ++stats.rounds;
    if (temporary_exists(path)) ++stats.killed_mid_write;
    const long now = complete_version(read_whole(path));
    if (now < 0) {
      ++stats.torn;
    } else {
      if (now != last) ++stats.advanced;
      last = now;
      next = static_cast<unsigned>(now) + 2;  // the next round writes versions not seen yet
    }
    remove_temporaries(path);
  }
  return stats;
}

// How long one atomic write of the test file takes here, to aim the kills at writes.
std::chrono::microseconds one_write_time(const std::string& path) {
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(io::write_file_atomically(path, version_content(0)), "");
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - start);
}

TEST(AtomicFileKill, KilledWriterNeverLeavesATornFile) {
  const std::string path = ::testing::TempDir() + "btforge_atomic_kill_" + std::to_string(::getpid());
  const auto write_time = one_write_time(path);  // also writes version 0, the "previous" file
  ASSERT_EQ(complete_version(read_whole(path)), 0);
  const KillStats stats = kill_writers(path, 60, 3 * write_time + std::chrono::microseconds(500),
                                       [](const std::string& p, const std::string& c) {
                                         if (!io::write_file_atomically(p, c).empty()) ::_exit(3);
                                       });
  std::cout << stats.rounds << " kills: " << stats.killed_mid_write << " inside a write, " << stats.advanced
            << " after a newer version landed, " << stats.torn << " torn\n";
  EXPECT_EQ(stats.rounds, 60);
  EXPECT_EQ(stats.torn, 0);
  // The test means something only if kills landed inside writes and writes also completed.
  EXPECT_GT(stats.killed_mid_write, 0);
  EXPECT_GT(stats.advanced, 0);
  std::remove(path.c_str());
}

TEST(AtomicFileKill, TheHarnessCatchesATruncatingWriter) {
  const std::string path = ::testing::TempDir() + "btforge_naive_kill_" + std::to_string(::getpid());
  const auto write_time = one_write_time(path);
  const KillStats stats = kill_writers(
      path, 60, 3 * write_time + std::chrono::microseconds(500), [](const std::string& p, const std::string& c) {
        // What the helper must not be: truncate, then write in pieces.
        const int fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
        if (fd < 0) ::_exit(3);
        for (std::size_t done = 0; done < c.size(); done += 65536)
          if (::write(fd, c.data() + done, std::min<std::size_t>(65536, c.size() - done)) < 0) ::_exit(3);
        ::close(fd);
      });
  std::cout << stats.rounds << " kills of the truncating writer: " << stats.torn << " torn\n";
  EXPECT_GT(stats.torn, 0);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace btforge
