#include "cli/json_errors.hpp"

#include <cctype>
#include <iostream>
#include <mutex>
#include <streambuf>
#include <string_view>
#include <vector>

#include "cli/exit_codes.hpp"
#include "btforge/io/interrupt.hpp"
#include "btforge/io/text.hpp"

namespace btforge::cli {

namespace {

// A failing command prints a few lines; a run that lists failures may print many. The record
// keeps the first ones, enough for a program to see why (the whole text is still on stderr).
constexpr std::size_t kMaxRecordedLines = 1000;

// Copies what is written to the stream it replaces, keeping the finished lines. A carriage
// return starts the line afresh (a progress line rewrites itself).
class RecordingBuf : public std::streambuf {
 public:
  explicit RecordingBuf(std::streambuf* target) : target_(target) {}
  std::vector<std::string> lines() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    std::vector<std::string> out = lines_;
    if (!current_.empty() && out.size() < kMaxRecordedLines) out.push_back(current_);
    return out;
  }

 protected:
  // Progress lines may come from worker threads (cli/progress.hpp): the record is guarded.
  int overflow(int c) override {
    if (c == traits_type::eof()) return traits_type::not_eof(c);
    const std::lock_guard<std::mutex> lock(mutex_);
    take(static_cast<char>(c));
    return target_->sputc(static_cast<char>(c));
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    const std::lock_guard<std::mutex> lock(mutex_);
    for (std::streamsize i = 0; i < n; ++i) take(s[i]);
    return target_->sputn(s, n);
  }
  int sync() override { return target_->pubsync(); }

 private:
  void take(char c) {
    if (c == '\n') {
      if (lines_.size() < kMaxRecordedLines) lines_.push_back(current_);
      current_.clear();
    } else if (c == '\r') {
      current_.clear();
    } else if (current_.size() < 4096) {
      current_ += c;
    }
  }
  std::streambuf* target_;
  mutable std::mutex mutex_;
  std::vector<std::string> lines_;
  std::string current_;
};

// Passes everything on and notes whether anything was written.
class WatchingBuf : public std::streambuf {
 public:
  explicit WatchingBuf(std::streambuf* target) : target_(target) {}
  bool written() const { return written_; }

 protected:
  int overflow(int c) override {
    if (c == traits_type::eof()) return traits_type::not_eof(c);
    note_written();
    return target_->sputc(static_cast<char>(c));
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    if (n > 0) note_written();
    return target_->sputn(s, n);
  }
  int sync() override { return target_->pubsync(); }

 private:
  // An answer has begun: a signal must not add the interrupted object after it.
  void note_written() {
    if (!written_) io::stdout_written();
    written_ = true;
  }
  std::streambuf* target_;
  bool written_ = false;
};

// Takes a trailing ":DIGITS" off `s` into `number`; false (s unchanged) when there is none.
bool take_number(std::string_view& s, int& number) {
  std::size_t digits = 0;
  while (digits < s.size() && std::isdigit(static_cast<unsigned char>(s[s.size() - 1 - digits]))) ++digits;
  if (digits == 0 || digits > 9 || digits == s.size() || s[s.size() - 1 - digits] != ':') return false;
  number = std::stoi(std::string(s.substr(s.size() - digits)));
  s.remove_suffix(digits + 1);
  return true;
}

const char* status_name(int exit_code) {
  switch (exit_code) {
    case kExitInvalid: return "invalid";
    case kExitNoPlan: return "no_plan";
    case kExitInterrupted: return "interrupted";
    default: return "error";
  }
}

}  // namespace

nlohmann::json diagnostic_json(const model::Diagnostic& d) {
  return {{"file", d.loc.file.str()},
          {"line", d.loc.line},
          {"column", d.loc.column},
          {"severity", d.severity == model::Severity::Error ? "error" : "warning"},
          {"message", d.message}};
}

std::optional<model::Diagnostic> parse_diagnostic_line(const std::string& line) {
  for (const auto& [marker, severity] :
       {std::pair{": error: ", model::Severity::Error}, std::pair{": warning: ", model::Severity::Warning}}) {
    const std::size_t at = line.find(marker);
    if (at == std::string::npos || at == 0) continue;
    model::Diagnostic d;
    d.severity = severity;
    d.message = line.substr(at + std::string_view(marker).size());
    std::string_view where(line.data(), at);
    // "btforge: error:" and "btforge run: error:" name the program, not a file.
    if (where == "btforge" || (where.rfind("btforge ", 0) == 0 && where.find(':') == std::string_view::npos)) {
      return d;
    }
    int first = 0, second = 0;
    if (take_number(where, second)) {
      if (take_number(where, first)) {
        d.loc.line = first;
        d.loc.column = second;
      } else {
        d.loc.line = second;
      }
    }
    d.loc.file = std::string(where);
    return d;
  }
  return std::nullopt;
}

struct JsonErrorReport::Buffers {
  std::streambuf* cerr_before = nullptr;
  std::streambuf* cout_before = nullptr;
  std::unique_ptr<RecordingBuf> err;
  std::unique_ptr<WatchingBuf> out;
};

JsonErrorReport::JsonErrorReport(std::string command, bool active) : command_(std::move(command)) {
  if (!active) return;
  buffers_ = std::make_unique<Buffers>();
  buffers_->cerr_before = std::cerr.rdbuf();
  buffers_->cout_before = std::cout.rdbuf();
  buffers_->err = std::make_unique<RecordingBuf>(buffers_->cerr_before);
  buffers_->out = std::make_unique<WatchingBuf>(buffers_->cout_before);
  std::cerr.rdbuf(buffers_->err.get());
  std::cout.rdbuf(buffers_->out.get());
  // A signal where the command polls no stop flag (the planner) ends the process at once: the
  // object it then leaves on stdout is written now (btforge/io/interrupt.hpp).
  nlohmann::json interrupted = error_object(io::kExitInterrupted);
  interrupted["errors"].push_back(diagnostic_json({model::Severity::Error, {}, "interrupted"}));
  io::set_interrupt_stdout_note(io::dump_json(interrupted, 2) + "\n");
}

JsonErrorReport::~JsonErrorReport() {
  if (!buffers_) return;
  std::cerr.flush();
  std::cout.flush();
  std::cerr.rdbuf(buffers_->cerr_before);
  std::cout.rdbuf(buffers_->cout_before);
}

nlohmann::json JsonErrorReport::error_object(int exit_code) const {
  nlohmann::json errors = nlohmann::json::array(), warnings = nlohmann::json::array();
  nlohmann::json* last = nullptr;
  for (const std::string& line : buffers_ ? buffers_->err->lines() : std::vector<std::string>{}) {
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    if (const auto d = parse_diagnostic_line(line)) {
      nlohmann::json& list = d->severity == model::Severity::Error ? errors : warnings;
      list.push_back(diagnostic_json(*d));
      last = &list.back();
    } else if (last != nullptr) {
      (*last)["notes"].push_back(line);  // a hint or a continuation of the message above
    } else {
      errors.push_back(diagnostic_json({model::Severity::Error, {}, line}));
      last = &errors.back();
    }
  }
  return {{"command", command_},    {"valid", exit_code != kExitInvalid}, {"status", status_name(exit_code)},
          {"exit_code", exit_code}, {"errors", std::move(errors)},        {"warnings", std::move(warnings)}};
}

void JsonErrorReport::finish(int exit_code) {
  if (!buffers_ || exit_code == kExitOk || buffers_->out->written()) return;
  std::cerr.flush();
  const nlohmann::json object = error_object(exit_code);
  std::cout << io::dump_json(object, 2) << '\n' << std::flush;
}

bool wants_json(int argc, char** argv) {
  bool json_format = false, output = false;
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (a == "--") break;
    if (a == "--json") return true;
    if (a == "--format=json" || (a == "--format" && i + 1 < argc && std::string_view(argv[i + 1]) == "json"))
      json_format = true;
    if (a == "-o" || a == "--output" || a.rfind("--output=", 0) == 0 || (a.rfind("-o", 0) == 0 && a.size() > 2))
      output = true;
  }
  // `--format json` on stdout (show and plan have no --json of their own for a tree).
  return json_format && !output;
}

}  // namespace btforge::cli
