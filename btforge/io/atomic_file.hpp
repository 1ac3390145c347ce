#pragma once
// Writing a result file safely. What is at the path decides how (docs/commands.md "Files and safety"):
//   nothing, or a regular file   atomic replacement: a process killed at any moment (even with
//                                SIGKILL) leaves either the previous complete file or the new
//                                complete one, never a torn one; an existing file keeps its
//                                permission bits (and, for root, its owner)
//   a character device, a FIFO   written through in place (opened, written, closed: no rename),
//   or a Unix socket             so `-o /dev/stdout` or a named pipe works and is never replaced
//   a symbolic link              followed: the rules above apply to its target, the link stays
//   a directory, a block device, refused (output_problem says why)
//   a dangling link, an input
// Every result file of btforge (trees, traces, GA outputs and checkpoints, compare reports) is
// written this way.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace btforge::io {

// Whether the write must also survive a crash of the machine, not only of the process.
enum class Durability {
  Process,  // rename only: ~10 ms cheaper per file (the GA's frequent checkpoints)
  Machine,  // fsync of the file before the rename and of its directory after it
};

// Why `path` must not be written to, or an empty string when it may: "PATH is a directory",
// "PATH is a block device", "PATH is a symbolic link to nothing", "PATH is ... an input of this
// run". A CLI checks this before it starts working (exit 2); write_file_atomically checks again.
std::string output_problem(const std::string& path);

// Marks a file this process reads as an input: writing onto it (through any name, a hard or
// symbolic link included) is refused by output_problem. Nothing happens when it does not exist.
void protect_input(const std::string& path);

// Writes `content` to `path` as described above. A replacement goes through a temporary created
// exclusively (O_EXCL|O_NOFOLLOW, an unpredictable name ".NAME.tmp-XXXXXXXXXXXX") in the
// target's directory (rename is atomic only within one file system), removed on every failure
// path and on SIGINT/SIGTERM (btforge/io/interrupt.hpp). The directory must exist. Empty string on
// success, else the reason, naming `path` and the system's error (strerror): "cannot open PATH
// for writing: ...", "cannot write PATH: ...", "cannot replace PATH: ...", or output_problem's
// reason. On failure no temporary is left behind and a replaced `path` is untouched.
std::string write_file_atomically(const std::string& path, std::string_view content,
                                  Durability durability = Durability::Machine);

// A new file name in `directory` for a temporary, created exclusively (mode 0666 minus the
// umask), open for writing in `fd`, registered for removal on a signal in `slot`. Empty string on
// success, else the reason. The caller closes it, unlinks or renames it, and calls
// release_temporary(slot).
std::string create_temporary(const std::string& directory, const std::string& base, std::string& path, int& fd,
                             int& slot);
void release_temporary(int slot);

// An append-only file (the GA's run.journal) cannot be replaced atomically: it is cut to
// `offset` and `content` is written there, in place. Only a regular file with one link, never
// through a symbolic link, never an input of this run; created (mode 0644 minus the umask) when
// missing. `sync` fsyncs it. Empty string on success, else the reason naming `path`.
std::string write_at_offset(const std::string& path, std::uint64_t offset, std::string_view content, bool sync);

// Puts the file at `from` (a temporary of this process) at `to` by write_file_atomically's rules
// (so a link at `to` is followed, a device written through, an input refused), then removes
// `from`. Empty string on success, else the reason; `from` is removed either way.
std::string move_into_place(const std::string& from, const std::string& to);

// A directory only this process uses, for the files another program writes (gnuplot's
// pictures): created in `parent` with an unpredictable name (".BASE.tmp-XXXXXX", mode 0700,
// mkdtemp), so nothing planted there can redirect what is written in it. Removed with its files
// when the object is destroyed, and on SIGINT/SIGTERM (the files named by file() first).
class PrivateDirectory {
 public:
  PrivateDirectory() = default;
  PrivateDirectory(const PrivateDirectory&) = delete;
  PrivateDirectory& operator=(const PrivateDirectory&) = delete;
  ~PrivateDirectory();
  // Empty string on success, else "cannot create a temporary directory in PARENT: ...".
  std::string create(const std::string& parent, const std::string& base);
  const std::string& path() const { return path_; }
  // The path of `name` in the directory, registered for removal on a signal.
  std::string file(const std::string& name);

 private:
  std::string path_;
  std::vector<int> slots_;
};

}  // namespace btforge::io
