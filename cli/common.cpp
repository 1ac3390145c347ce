#include "cli/common.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>

#include "bt/tree_file.hpp"

namespace btforge::cli {

std::optional<std::string> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::cerr << path << ": error: cannot open file\n";
    return std::nullopt;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool write_file_atomically(const std::string& path, const std::string& content) {
  // The temporary sits beside the target (rename is atomic only within one file system) and is
  // unique per live process and call, so two writers never share one (a stale one left by a
  // killed process whose pid came back is truncated).
  static std::atomic<unsigned> counter{0};
  const std::string tmp = path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  auto fail = [&](const char* what) {
    std::cerr << path << ": error: " << what << ": " << std::strerror(errno) << '\n';
    return false;
  };
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) return fail("cannot write file");
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int saved = errno;
      ::close(fd);
      ::unlink(tmp.c_str());
      errno = saved;
      return fail("write failed");
    }
    done += static_cast<std::size_t>(n);
  }
  // fsync before rename: a killed process cannot tear the file either way, but after a crash of
  // the machine the new name could otherwise point at data that never reached the disk.
  if (::fsync(fd) != 0) {
    const int saved = errno;
    ::close(fd);
    ::unlink(tmp.c_str());
    errno = saved;
    return fail("write failed");
  }
  if (::close(fd) != 0) {
    const int saved = errno;
    ::unlink(tmp.c_str());
    errno = saved;
    return fail("write failed");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int saved = errno;
    ::unlink(tmp.c_str());
    errno = saved;
    return fail("cannot replace file");
  }
  // Make the rename itself durable; best effort (some file systems refuse fsync on directories).
  const std::string::size_type slash = path.rfind('/');
  const std::string dir = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
  const int dir_fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir_fd >= 0) {
    ::fsync(dir_fd);
    ::close(dir_fd);
  }
  return true;
}

bool stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }

std::unique_ptr<LoadedDomain> load_domain(const std::string& path, std::size_t max_ground) {
  model::LoadResult loaded = model::load_domain_file(path);
  for (const auto& d : loaded.diagnostics) std::cerr << d.str() << '\n';
  if (!loaded.domain) return nullptr;
  auto out = std::make_unique<LoadedDomain>();
  out->domain = std::move(*loaded.domain);
  for (const auto& d : loaded.diagnostics)
    if (d.severity == model::Severity::Warning) out->warnings.push_back(d);
  model::GroundLimits limits;
  limits.max_ground_actions = max_ground;
  model::GroundResult grounded = model::ground(out->domain, limits);
  for (const auto& d : grounded.diagnostics) std::cerr << d.str() << '\n';
  if (!grounded.grounded) return nullptr;
  for (const auto& d : grounded.diagnostics)
    if (d.severity == model::Severity::Warning) out->warnings.push_back(d);
  out->grounded = std::move(*grounded.grounded);
  out->grounded.domain = &out->domain;
  return out;
}

std::optional<bt::Tree> read_tree(const LoadedDomain& loaded, const std::string& tree_file,
                                  const std::string& genome_text) {
  std::string text = genome_text;
  std::string source = "--genome";
  if (!tree_file.empty()) {
    auto content = read_file(tree_file);
    if (!content) return std::nullopt;
    text = std::move(*content);
    source = tree_file;
  }
  bt::TreeParse parsed = bt::load_tree_text(text, loaded.grounded.vocabulary);
  if (!parsed.ok()) {
    const bt::ParseError& e = *parsed.error;
    std::cerr << source;
    if (e.line > 0) std::cerr << ':' << e.line;
    if (e.line > 0 && e.column > 0) std::cerr << ':' << e.column;
    std::cerr << ": error: " << e.message << '\n';
    return std::nullopt;
  }
  return parsed.tree;
}

}  // namespace btforge::cli
