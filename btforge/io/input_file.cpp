#include "btforge/io/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>

namespace btforge::io {
namespace {
std::atomic<std::uint64_t> g_max_input{kDefaultMaxInputBytes};
}

void set_max_input_bytes(std::uint64_t bytes) { g_max_input = bytes; }
std::uint64_t max_input_bytes() { return g_max_input; }

std::string size_text(std::uint64_t bytes) {
  if (bytes >= (1ull << 20) && bytes % (1ull << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  if (bytes >= (1ull << 10) && bytes % (1ull << 10) == 0) return std::to_string(bytes >> 10) + " KiB";
  return std::to_string(bytes) + " bytes";
}

std::string read_input_file(const std::string& path, std::string& content) {
  content.clear();
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) return std::string("cannot open: ") + std::strerror(errno);
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
    ::close(fd);
    return "is a directory, not a file";
  }
  const std::uint64_t cap = g_max_input;
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int error = errno;
      ::close(fd);
      content.clear();
      return std::string("cannot read: ") + std::strerror(error);
    }
    if (n == 0) break;
    content.append(buffer, static_cast<std::size_t>(n));
    if (content.size() > cap) {
      ::close(fd);
      content.clear();
      return "is larger than the " + size_text(cap) + " input limit (raise it with --max-input-mb)";
    }
  }
  ::close(fd);
  return {};
}

}  // namespace btforge::io
