#pragma once
// The lean btforge and btforge-full (docs/ARCHITECTURE.md, "Two executables").
//
// `btforge` is a small, statically linked front that runs `btforge plan` to a text format (text,
// genome, json, dot) itself, so planning at start-up costs what planning costs, not the loading
// of Simbody, Open MPI, TBB and tinyxml2 (bench/RESULTS.md, "Start-up"). Every other command,
// and `plan` to another format, is handed over, arguments unchanged, to `btforge-full` in the same
// folder by execv(): the same process id, standard streams and exit code, before anything was
// read or written. A build without Simbody and MPI makes one `btforge` that runs everything.
namespace btforge::cli {

// Keeps argv for run_full_binary(); main() calls it first.
void remember_arguments(int argc, char** argv);

// True in the lean front, false in btforge-full and in a single-binary build. A constant, so
// the lean front does not link the commands it hands over.
#ifdef BTFORGE_LEAN
inline constexpr bool kLeanBinary = true;
#else
inline constexpr bool kLeanBinary = false;
#endif

// Whether the lean front hands these arguments to btforge-full: every command but `plan`, and
// the bare `--help`/`--version` (and no arguments) only while btforge-full is there to answer:
// without it the front answers them itself, so a copied lean binary still says what it is.
bool hands_over(int argc, char** argv);
// Whether btforge-full is an executable beside this one.
bool full_binary_present();

// Replaces this process with btforge-full and the remembered arguments. Returns only when that
// fails, after printing why, with the exit code to end with.
int run_full_binary();

}  // namespace btforge::cli
