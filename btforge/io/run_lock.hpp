#pragma once
// An advisory lock on a run directory (flock on DIR/run.lock, which holds the holder's PID), so
// two processes never write one run at once. Released when the RunLock is destroyed or the
// process ends, however it ends (the kernel drops flocks with the last descriptor).
#include <string>

namespace btforge::io {

inline constexpr const char* kRunLockFile = "run.lock";

class RunLock {
 public:
  RunLock() = default;
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;
  ~RunLock();
  // Creates `dir` if needed and takes the lock without waiting. Empty string on success, else
  // "DIR is in use by another btforge process (pid N); ..." or the system's error.
  std::string acquire(const std::string& dir);
  bool held() const { return fd_ >= 0; }
  // Whether the last acquire failed because another process holds the lock (not a system error).
  bool in_use() const { return in_use_; }

 private:
  int fd_ = -1;
  bool in_use_ = false;
};

}  // namespace btforge::io
