#pragma once
// Atomic replacement of a whole file: a process killed at any moment (even with SIGKILL) leaves
// either the previous complete file or the new complete one, never a torn one. Every result file
// of btforge (trees, traces, GA outputs and checkpoints, compare reports) is written this way.
#include <string>
#include <string_view>

namespace btforge::io {

// Whether the write must also survive a crash of the machine, not only of the process.
enum class Durability {
  Process,  // rename only: ~10 ms cheaper per file (the GA's frequent checkpoints)
  Machine,  // fsync of the file before the rename and of its directory after it
};

// Writes `content` to a temporary file beside `path` (rename is atomic only within one file
// system) whose name is unique per process and call, then renames it over `path`. The directory
// must exist. Empty string on success, else the reason, naming `path` and the system's error
// (strerror): "cannot open PATH for writing: ...", "cannot write PATH: ...", "cannot replace
// PATH: ...". On failure no temporary is left behind and `path` is untouched.
std::string write_file_atomically(const std::string& path, std::string_view content,
                                  Durability durability = Durability::Machine);

}  // namespace btforge::io
