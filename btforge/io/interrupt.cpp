#include "btforge/io/interrupt.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstring>

namespace btforge::io {
namespace {

constexpr int kSlots = 16;
constexpr std::size_t kPathMax = 4096;
// 0 free, 1 being filled, 2 holds a file the handler may unlink, 3 a directory it may rmdir
// (after the files, which may be in it).
std::atomic<int> g_slot_state[kSlots];
char g_slot_path[kSlots][kPathMax];

std::atomic<bool> g_graceful{false};
std::atomic<bool> g_stop{false};
std::atomic<bool> g_installed{false};

constexpr std::size_t kNoteMax = 4096;
struct Note {
  char text[kNoteMax];
  std::atomic<std::size_t> size{0};
};
Note g_out_note, g_err_note;

void set_note(Note& note, const std::string& text) {
  note.size = 0;
  const std::size_t n = std::min(text.size(), kNoteMax);
  std::memcpy(note.text, text.data(), n);
  note.size = n;
}

void write_note(int fd, const Note& note) {
  std::size_t done = 0;
  const std::size_t n = note.size.load();
  while (done < n) {
    const ssize_t k = ::write(fd, note.text + done, n - done);
    if (k <= 0) return;
    done += static_cast<std::size_t>(k);
  }
}

extern "C" void on_interrupt(int) {
  if (g_graceful.load() && !g_stop.exchange(true)) return;  // the loops see it and stop cleanly
  remove_pending_temporaries();
  write_note(STDERR_FILENO, g_err_note);
  write_note(STDOUT_FILENO, g_out_note);
  ::_exit(kExitInterrupted);
}

}  // namespace

void install_interrupt_handlers() {
  if (g_installed.exchange(true)) return;
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_interrupt;
  sigemptyset(&sa.sa_mask);
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
}

void set_graceful_stop(bool on) { g_graceful = on; }
bool stop_requested() { return g_stop.load(std::memory_order_relaxed); }
void clear_stop_request() { g_stop = false; }

void set_interrupt_stderr_note(const std::string& text) { set_note(g_err_note, text); }
void set_interrupt_stdout_note(const std::string& text) { set_note(g_out_note, text); }

void stdout_written() { g_out_note.size = 0; }

void remove_pending_temporaries() {
  for (int i = 0; i < kSlots; ++i)
    if (g_slot_state[i].load() == 2) ::unlink(g_slot_path[i]);
  for (int i = 0; i < kSlots; ++i)
    if (g_slot_state[i].load() == 3) ::rmdir(g_slot_path[i]);
}

namespace detail {

namespace {
int register_path(const char* path, int state) {
  if (std::strlen(path) >= kPathMax) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = 0;
    if (!g_slot_state[i].compare_exchange_strong(expected, 1)) continue;
    std::strcpy(g_slot_path[i], path);
    g_slot_state[i] = state;
    return i;
  }
  return -1;
}
}  // namespace

int register_temporary(const char* path) { return register_path(path, 2); }
int register_temporary_directory(const char* path) { return register_path(path, 3); }

void unregister_temporary(int slot) {
  if (slot >= 0) g_slot_state[slot] = 0;
}

}  // namespace detail
}  // namespace btforge::io
