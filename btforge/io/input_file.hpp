#pragma once
// Reading an input file (a domain, a tree) with a size cap, so that /dev/zero or a 100 MB file
// is an error after reading at most the cap, not gigabytes of memory.
#include <cstdint>
#include <string>

namespace btforge::io {

// 16 MiB: far above any domain or tree btforge writes (the largest planner tree in the tests is
// well under 1 MiB); `--max-input-mb` raises it.
inline constexpr std::uint64_t kDefaultMaxInputBytes = 16ull << 20;

void set_max_input_bytes(std::uint64_t bytes);
std::uint64_t max_input_bytes();

// Reads the whole of `path` into `content`, up to the cap. Empty string on success, else the
// reason without the path: "is a directory", "is a named pipe (FIFO), not a regular file ...",
// "cannot open: No such file or directory", "is larger than the 16 MiB input limit (raise it with
// --max-input-mb)". Character devices are read up to the cap; FIFOs, sockets and block devices
// are refused by name unless the name is a descriptor's (/dev/stdin, /dev/fd/N,
// /proc/self/fd/N: a shell pipe), which is read as it comes.
// A UTF-8 byte-order mark is kept (the readers skip it).
std::string read_input_file(const std::string& path, std::string& content);

// "16 MiB", "512 KiB", "100 bytes".
std::string size_text(std::uint64_t bytes);

}  // namespace btforge::io
