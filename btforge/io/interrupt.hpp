#pragma once
// Ctrl-C and SIGTERM for every command. By default a signal removes the temporaries that are being
// written (io::write_file_atomically registers them) and ends the process with exit status 130 at
// once: result files are replaced atomically, so nothing torn is left. A long run that can stop
// cleanly (evolve) turns on graceful mode: the first signal only sets a flag that its loops poll,
// so it ends at a consistent point and writes what is complete; a second signal exits at once.
#include <string>

namespace btforge::io {

inline constexpr int kExitInterrupted = 130;  // 128 + SIGINT, as a shell reports Ctrl-C

// Installs the SIGINT/SIGTERM handlers (idempotent).
void install_interrupt_handlers();
// While on, the first signal sets the stop flag instead of exiting.
void set_graceful_stop(bool on);
// Whether a signal arrived (in graceful mode). Thread-safe.
bool stop_requested();
void clear_stop_request();
// Async-signal-safe: unlinks every temporary being written now.
void remove_pending_temporaries();

// What a signal that ends the process at once writes first (a command busy where it polls no stop
// flag, the planner, still answers): the stderr note, and the stdout note unless stdout_written()
// was called, so that it never follows a partial answer. Each is cut to 4 KiB.
void set_interrupt_stderr_note(const std::string& text);
void set_interrupt_stdout_note(const std::string& text);
// Something was written on stdout: the stdout note is no longer written.
void stdout_written();

namespace detail {
// A temporary in flight; -1 when the table (16 slots) is full, then it is not removed on a signal.
int register_temporary(const char* path);
// An empty directory to remove on a signal, after every registered file.
int register_temporary_directory(const char* path);
void unregister_temporary(int slot);
}  // namespace detail

}  // namespace btforge::io
