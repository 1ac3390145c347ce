#include "btforge/io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/random.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <utility>
#include <vector>

#include "btforge/io/interrupt.hpp"

namespace btforge::io {
namespace {

std::string directory_of(const std::string& path) {
  const std::string::size_type slash = path.rfind('/');
  return slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
}

std::string base_of(const std::string& path) {
  const std::string::size_type slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string system_error(const std::string& what, int error) { return what + ": " + std::strerror(error); }

std::mutex g_inputs_mutex;
std::vector<std::pair<dev_t, ino_t>> g_inputs;  // (device, inode) of every protected input
std::vector<std::string> g_input_names;

// The input `st` is, or nullptr.
const std::string* protected_input(const struct stat& st) {
  std::lock_guard<std::mutex> lock(g_inputs_mutex);
  for (std::size_t i = 0; i < g_inputs.size(); ++i)
    if (g_inputs[i].first == st.st_dev && g_inputs[i].second == st.st_ino) return &g_input_names[i];
  return nullptr;
}

bool write_all(int fd, std::string_view content) {
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

// A character device or a FIFO: open (no O_CREAT, no O_TRUNC) and write in place.
std::string write_through(const std::string& path, std::string_view content) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) return system_error("cannot open " + path + " for writing", errno);
  if (!write_all(fd, content)) {
    const int error = errno;
    ::close(fd);
    return system_error("cannot write " + path, error);
  }
  if (::close(fd) != 0) return system_error("cannot write " + path, errno);
  return {};
}

// A listening Unix stream socket: connect and send.
std::string write_to_socket(const std::string& path, std::string_view content) {
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  if (path.size() >= sizeof address.sun_path) return "cannot connect to " + path + ": socket path too long";
  std::memcpy(address.sun_path, path.c_str(), path.size() + 1);
  const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return system_error("cannot connect to " + path, errno);
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0 || !write_all(fd, content)) {
    const int error = errno;
    ::close(fd);
    return system_error("cannot write to socket " + path, error);
  }
  ::close(fd);
  return {};
}

// What `path` resolves to for writing: the path itself, or a symbolic link's final target.
struct Target {
  std::string path;
  bool exists = false;
  struct stat st {};
  std::string problem;
};

Target resolve(const std::string& path) {
  Target t;
  t.path = path;
  if (path.empty()) {
    t.problem = "empty output path";
    return t;
  }
  struct stat lst {};
  if (::lstat(path.c_str(), &lst) != 0) {
    if (errno != ENOENT) t.problem = system_error("cannot inspect " + path, errno);
    return t;  // a new file
  }
  if (S_ISLNK(lst.st_mode)) {
    char* real = ::realpath(path.c_str(), nullptr);
    if (!real) {
      t.problem = path + " is a symbolic link to nothing (btforge writes through a link only to an existing file)";
      return t;
    }
    t.path = real;
    std::free(real);
    if (::stat(t.path.c_str(), &lst) != 0) {
      t.problem = system_error("cannot inspect " + t.path, errno);
      return t;
    }
  }
  t.exists = true;
  t.st = lst;
  const char* shown = path.c_str();
  if (S_ISDIR(lst.st_mode))
    t.problem = std::string(shown) + " is a directory; give a file name";
  else if (S_ISBLK(lst.st_mode))
    t.problem = std::string(shown) + " is a block device; btforge does not write to block devices";
  else if (const std::string* input = protected_input(lst))
    t.problem = std::string(shown) + (*input == path ? "" : " is " + *input + ", which") +
                " is an input of this run; btforge does not write over its own inputs";
  return t;
}

std::string random_suffix() {
  static const char kAlphabet[] = "abcdefghijklmnopqrstuvwxyz0123456789";
  unsigned char bytes[12];
  std::size_t got = 0;
  while (got < sizeof bytes) {
    const ssize_t n = ::getrandom(bytes + got, sizeof bytes - got, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    got += static_cast<std::size_t>(n);
  }
  std::string out;
  for (unsigned char b : bytes) out += kAlphabet[b % 36];
  return out;
}

}  // namespace

void protect_input(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return;
  std::lock_guard<std::mutex> lock(g_inputs_mutex);
  g_inputs.emplace_back(st.st_dev, st.st_ino);
  g_input_names.push_back(path);
}

std::string output_problem(const std::string& path) { return resolve(path).problem; }

std::string create_temporary(const std::string& directory, const std::string& base, std::string& path, int& fd,
                             int& slot) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    path = directory + "/." + base + ".tmp-" + random_suffix();
    fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd >= 0) {
      slot = detail::register_temporary(path.c_str());
      return {};
    }
    if (errno != EEXIST) return system_error("cannot create a temporary file in " + directory, errno);
  }
  return "cannot create a temporary file in " + directory + ": every name tried exists";
}

void release_temporary(int slot) { detail::unregister_temporary(slot); }

std::string write_file_atomically(const std::string& path, std::string_view content, Durability durability) {
  const Target target = resolve(path);
  if (!target.problem.empty()) return target.problem;
  if (target.exists && (S_ISCHR(target.st.st_mode) || S_ISFIFO(target.st.st_mode)))
    return write_through(target.path, content);
  if (target.exists && S_ISSOCK(target.st.st_mode)) return write_to_socket(target.path, content);
  if (target.exists && !S_ISREG(target.st.st_mode)) return path + " is not a regular file, a device or a FIFO";
  // The rename would replace a file the user may not write (its directory is what rename needs):
  // refused as `>` would refuse it. access() answers for the real user, root included.
  if (target.exists && ::access(target.path.c_str(), W_OK) != 0)
    return "cannot open " + path + " for writing: " + std::strerror(errno);

  const std::string directory = directory_of(target.path);
  std::string tmp;
  int fd = -1, slot = -1;
  if (std::string e = create_temporary(directory, base_of(target.path), tmp, fd, slot); !e.empty()) {
    // Say which file could not be written; the reason is the directory's.
    return "cannot open " + path + " for writing: " + e.substr(e.find(": ") + 2);
  }
  // Reads errno first: close and unlink may change it.
  auto fail = [&](const char* verb, bool open) {
    const int error = errno;
    if (open) ::close(fd);
    ::unlink(tmp.c_str());
    release_temporary(slot);
    return std::string("cannot ") + verb + " " + path + ": " + std::strerror(error);
  };
  if (target.exists) {
    // The replacement keeps what the user set on the file; the owner only when we may (root).
    if (::fchmod(fd, target.st.st_mode & 07777) != 0) return fail("write", true);
    if (::geteuid() == 0 && (target.st.st_uid != 0 || target.st.st_gid != 0))
      if (::fchown(fd, target.st.st_uid, target.st.st_gid) != 0) return fail("write", true);
  }
  if (!write_all(fd, content)) return fail("write", true);
  // fsync before rename: a killed process cannot tear the file either way, but after a crash of
  // the machine the new name could otherwise point at data that never reached the disk.
  if (durability == Durability::Machine && ::fsync(fd) != 0) return fail("write", true);
  if (::close(fd) != 0) return fail("write", false);
  if (std::rename(tmp.c_str(), target.path.c_str()) != 0) return fail("replace", false);
  release_temporary(slot);
  if (durability == Durability::Machine) {
    // Makes the rename itself durable; best effort (some file systems refuse fsync on directories).
    const int dir_fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir_fd >= 0) {
      ::fsync(dir_fd);
      ::close(dir_fd);
    }
  }
  return {};
}

std::string write_at_offset(const std::string& path, std::uint64_t offset, std::string_view content, bool sync) {
  // O_NONBLOCK: a FIFO planted there fails to open instead of waiting for a reader.
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_NOFOLLOW | O_NOCTTY | O_NONBLOCK | O_CLOEXEC, 0644);
  if (fd < 0) return system_error("cannot open " + path + " for writing", errno);
  auto fail = [&](const std::string& why) {
    ::close(fd);
    return why;
  };
  struct stat st {};
  if (::fstat(fd, &st) != 0) return fail(system_error("cannot inspect " + path, errno));
  // A hard link would make the cut reach another name (a planted link to the user's file).
  if (!S_ISREG(st.st_mode) || st.st_nlink != 1)
    return fail(path + " is not a regular file with one name; btforge appends only to its own files");
  if (const std::string* input = protected_input(st))
    return fail(path + " is " + *input + ", an input of this run; btforge does not write over its own inputs");
  if (::ftruncate(fd, static_cast<off_t>(offset)) != 0) return fail(system_error("cannot truncate " + path, errno));
  if (::lseek(fd, static_cast<off_t>(offset), SEEK_SET) < 0) return fail(system_error("cannot seek in " + path, errno));
  if (!write_all(fd, content)) return fail(system_error("cannot write " + path, errno));
  if (sync && ::fsync(fd) != 0) return fail(system_error("cannot flush " + path, errno));
  if (::close(fd) != 0) return system_error("cannot close " + path, errno);
  return {};
}

std::string move_into_place(const std::string& from, const std::string& to) {
  std::string content;
  const int fd = ::open(from.c_str(), O_RDONLY | O_NOFOLLOW | O_NOCTTY | O_CLOEXEC);
  std::string error;
  if (fd < 0) {
    error = system_error("cannot read " + from, errno);
  } else {
    char buffer[65536];
    for (;;) {
      const ssize_t n = ::read(fd, buffer, sizeof buffer);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) error = system_error("cannot read " + from, errno);
      if (n <= 0) break;
      content.append(buffer, static_cast<std::size_t>(n));
    }
    ::close(fd);
  }
  ::unlink(from.c_str());
  if (!error.empty()) return error;
  return write_file_atomically(to, content);
}

PrivateDirectory::~PrivateDirectory() {
  if (path_.empty()) return;
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);  // never follows a link inside
  for (int slot : slots_) release_temporary(slot);
}

std::string PrivateDirectory::create(const std::string& parent, const std::string& base) {
  std::string pattern = parent + "/." + base + ".tmp-XXXXXX";
  if (::mkdtemp(pattern.data()) == nullptr)
    return system_error("cannot create a temporary directory in " + parent, errno);
  path_ = pattern;
  slots_.push_back(detail::register_temporary_directory(path_.c_str()));
  return {};
}

std::string PrivateDirectory::file(const std::string& name) {
  std::string path = path_ + "/" + name;
  slots_.push_back(detail::register_temporary(path.c_str()));
  return path;
}

}  // namespace btforge::io
