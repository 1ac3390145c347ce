#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>

namespace btforge::io {
namespace {

std::string directory_of(const std::string& path) {
  const std::string::size_type slash = path.rfind('/');
  return slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
}

}  // namespace

std::string write_file_atomically(const std::string& path, std::string_view content, Durability durability) {
  // Unique per live process and call, so two writers (threads or processes) never share one; a
  // stale one left by a killed process whose pid came back is truncated.
  static std::atomic<unsigned> counter{0};
  const std::string tmp = path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  // Reads errno first: close and unlink may change it.
  auto fail = [&](const char* verb, int fd) {
    const int error = errno;
    if (fd >= 0) ::close(fd);
    ::unlink(tmp.c_str());
    return std::string("cannot ") + verb + " " + path + ": " + std::strerror(error);
  };
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) {
    const int error = errno;
    return "cannot open " + path + " for writing: " + std::strerror(error);
  }
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return fail("write", fd);
    done += static_cast<std::size_t>(n);
  }
  // fsync before rename: a killed process cannot tear the file either way, but after a crash of
  // the machine the new name could otherwise point at data that never reached the disk.
  if (durability == Durability::Machine && ::fsync(fd) != 0) return fail("write", fd);
  if (::close(fd) != 0) return fail("write", -1);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) return fail("replace", -1);
  if (durability == Durability::Machine) {
    // Makes the rename itself durable; best effort (some file systems refuse fsync on directories).
    const int dir_fd = ::open(directory_of(path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir_fd >= 0) {
      ::fsync(dir_fd);
      ::close(dir_fd);
    }
  }
  return {};
}

}  // namespace btforge::io
