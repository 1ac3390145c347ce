#pragma once
// The one progress line of long commands (run, evolve, compare), always on stderr so that stdout
// (a summary, --json) is the same with or without it. On a terminal the line is redrawn in place;
// otherwise (a log file, a pipe, CI) a plain line is written every few seconds, so a long run is
// never silent. The clock is injected: tests drive it, and reading it changes no result.
#include <cstdint>
#include <functional>
#include <mutex>
#include <ostream>
#include <string>

namespace CLI {
class App;
}

namespace btforge::cli {

// --quiet on a command that reports progress.
void add_quiet_flag(CLI::App& sub, bool& quiet);

// Seconds on a monotonic clock.
using ProgressClock = std::function<double()>;
double steady_seconds();

struct ProgressStyle {
  bool enabled = true;
  bool terminal = false;        // redraw one line in place instead of writing lines
  double line_seconds = 5.0;    // not a terminal: at most one line this often, the first after it
  double redraw_seconds = 0.2;  // a terminal: redraw at most this often
};

// Enabled unless `quiet`; redrawn when stderr is a terminal.
ProgressStyle progress_style(bool quiet);

// "0 s", "42 s", "3 min 05 s", "2 h 07 min".
std::string duration_text(double seconds);

class ProgressReporter {
 public:
  // `label` starts every line ("run: episode"); `total` units of work, `done_before` of them
  // complete when this process started (a resumed run), so the time left is estimated from the
  // rate of this process alone. A total of 0: unknown, the count is shown alone.
  ProgressReporter(std::ostream& out, ProgressStyle style, std::string label, std::uint64_t total,
                   std::uint64_t done_before = 0, ProgressClock clock = steady_seconds);
  ~ProgressReporter();
  ProgressReporter(const ProgressReporter&) = delete;
  ProgressReporter& operator=(const ProgressReporter&) = delete;

  // `done` units complete; `detail()` (called only when a line is due) follows the counts.
  // Thread-safe: a call that finds another one writing returns at once.
  void update(std::uint64_t done, const std::function<std::string()>& detail = nullptr);
  // Ends a redrawn line, so what follows starts on a line of its own. Idempotent.
  void finish();

  // The line as it would be written at `now`.
  std::string line(std::uint64_t done, const std::string& detail, double now) const;

 private:
  std::ostream& out_;
  ProgressStyle style_;
  std::string label_;
  std::uint64_t total_, done_before_;
  ProgressClock clock_;
  double start_ = 0.0, last_ = 0.0;
  bool drawn_ = false;  // a terminal line is on screen
  std::mutex mutex_;
};

}  // namespace btforge::cli
