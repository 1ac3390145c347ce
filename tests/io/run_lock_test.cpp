// io::RunLock: a second holder of one run directory is refused with the first
// holder's PID, in another process as in this one; the lock goes with its holder.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "btforge/io/run_lock.hpp"

namespace btforge {
namespace {

TEST(RunLock, ASecondHolderIsRefusedWithTheFirstHoldersPid) {
  const std::string dir = ::testing::TempDir() + "btforge_lock_" + std::to_string(::getpid());
  std::filesystem::remove_all(dir);
  {
    io::RunLock first;
    ASSERT_EQ(first.acquire(dir), "");
    const pid_t child = ::fork();
    if (child == 0) {
      io::RunLock second;
      const std::string error = second.acquire(dir);
      const std::string expected =
          dir + " is in use by another btforge process (pid " + std::to_string(::getppid()) + ")";
      ::_exit(error.rfind(expected, 0) == 0 ? 0 : 1);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  }
  io::RunLock again;  // released with the first
  EXPECT_EQ(again.acquire(dir), "");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace btforge
