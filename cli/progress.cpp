#include "cli/progress.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include <CLI/CLI.hpp>

#include "cli/common.hpp"

namespace btforge::cli {

void add_quiet_flag(CLI::App& sub, bool& quiet) {
  sub.add_flag("-q,--quiet", quiet, "No progress line on stderr (stdout is the same either way)");
}

double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

ProgressStyle progress_style(bool quiet) {
  ProgressStyle style;
  style.enabled = !quiet;
  style.terminal = stderr_is_terminal();
  return style;
}

std::string duration_text(double seconds) {
  const auto s = static_cast<std::uint64_t>(std::llround(std::max(0.0, seconds)));
  char buffer[48];
  if (s < 60)
    std::snprintf(buffer, sizeof buffer, "%llu s", static_cast<unsigned long long>(s));
  else if (s < 3600)
    std::snprintf(buffer, sizeof buffer, "%llu min %02llu s", static_cast<unsigned long long>(s / 60),
                  static_cast<unsigned long long>(s % 60));
  else
    std::snprintf(buffer, sizeof buffer, "%llu h %02llu min", static_cast<unsigned long long>(s / 3600),
                  static_cast<unsigned long long>(s / 60 % 60));
  return buffer;
}

ProgressReporter::ProgressReporter(std::ostream& out, ProgressStyle style, std::string label, std::uint64_t total,
                                   std::uint64_t done_before, ProgressClock clock)
    : out_(out),
      style_(style),
      label_(std::move(label)),
      total_(total),
      done_before_(done_before),
      clock_(std::move(clock)) {
  if (style_.enabled) start_ = last_ = clock_();
}

ProgressReporter::~ProgressReporter() { finish(); }

std::string ProgressReporter::line(std::uint64_t done, const std::string& detail, double now) const {
  // A total of 0 is unknown (plan's work): the count alone, with no share and no time left.
  std::string text = label_ + ' ' + std::to_string(done);
  if (total_ > 0) text += '/' + std::to_string(total_) + " (" + std::to_string(done * 100 / total_) + "%)";
  if (!detail.empty()) text += ", " + detail;
  const double elapsed = now - start_;
  text += "; " + duration_text(elapsed) + " elapsed";
  // A rate from less than a second of work is mostly noise (the first unit's start-up).
  if (done > done_before_ && done < total_ && elapsed >= 1.0) {
    const double rate = static_cast<double>(done - done_before_) / elapsed;
    text += ", about " + duration_text(static_cast<double>(total_ - done) / rate) + " left";
  }
  return text;
}

void ProgressReporter::update(std::uint64_t done, const std::function<std::string()>& detail) {
  if (!style_.enabled) return;
  std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock()) return;  // another thread is writing the line: this count is soon stale
  const double now = clock_();
  const double interval = style_.terminal ? style_.redraw_seconds : style_.line_seconds;
  // On a terminal the first and the last count are drawn at once: the line left on screen says
  // how far the work went.
  if (now - last_ < interval && !(style_.terminal && (!drawn_ || done == total_))) return;
  last_ = now;
  const std::string text = line(done, detail ? detail() : std::string(), now);
  if (style_.terminal) {
    out_ << '\r' << text << "\x1b[K" << std::flush;  // clear what a longer line left
    drawn_ = true;
  } else {
    out_ << text << '\n' << std::flush;
  }
}

void ProgressReporter::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (drawn_) out_ << '\n' << std::flush;
  drawn_ = false;
}

}  // namespace btforge::cli
