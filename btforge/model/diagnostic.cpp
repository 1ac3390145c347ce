#include "btforge/model/diagnostic.hpp"

#include <cstring>
#include <mutex>
#include <string_view>
#include <unordered_set>

#include "btforge/io/text.hpp"
#include "btforge/model/diagnostic_list.hpp"

namespace btforge::model {

const std::string* FileName::intern(const std::string& path) {
  // Node-based: a stored name never moves, so the pointers stay valid.
  static std::mutex mutex;
  static std::unordered_set<std::string> names;
  const std::lock_guard<std::mutex> lock(mutex);
  return &*names.insert(path).first;
}

const std::string& FileName::empty_name() {
  static const std::string empty;
  return empty;
}

namespace {

// escape_bytes keeps line breaks, which a message may hold; in a file name one would split
// FILE:LINE:COL over two lines for the tools that read it.
void append_file_name(std::string_view name, std::string& out) {
  std::size_t from = 0;
  for (std::size_t nl = name.find('\n'); nl != std::string_view::npos; from = nl + 1, nl = name.find('\n', from)) {
    io::escape_bytes(name.substr(from, nl - from), true, std::string::npos, out);
    out += "\\x0a";
  }
  io::escape_bytes(name.substr(from), true, std::string::npos, out);
}

}  // namespace

std::string Diagnostic::str() const {
  std::string out;
  append_file_name(loc.file.str(), out);
  if (loc.line > 0) {
    out += ':' + std::to_string(loc.line);
    if (loc.column > 0) out += ':' + std::to_string(loc.column);
  }
  if (!out.empty()) out += ": ";
  out += severity == Severity::Error ? "error: " : "warning: ";
  io::escape_bytes(message, true, std::string::npos, out);
  return out;
}

bool has_errors(const std::vector<Diagnostic>& diagnostics) {
  for (const auto& d : diagnostics)
    if (d.severity == Severity::Error) return true;
  return false;
}

void cap_diagnostics(std::vector<Diagnostic>& diagnostics, const FileName& file) {
  std::size_t errors = 0, warnings = 0, errors_left_out = 0, warnings_left_out = 0;
  std::vector<Diagnostic> kept;
  for (Diagnostic& d : diagnostics) {
    const bool error = d.severity == Severity::Error;
    std::size_t& listed = error ? errors : warnings;
    if (listed >= kMaxDiagnostics) {
      ++(error ? errors_left_out : warnings_left_out);
      continue;
    }
    ++listed;
    kept.push_back(std::move(d));
  }
  if (errors_left_out > 0) kept.push_back(left_out_line(errors_left_out, Severity::Error, SourceLoc{file, 0, 0}));
  if (warnings_left_out > 0) kept.push_back(left_out_line(warnings_left_out, Severity::Warning, SourceLoc{file, 0, 0}));
  diagnostics = std::move(kept);
}

namespace {
constexpr char kLeftOutPrefix[] = "... and ";
}  // namespace

Diagnostic left_out_line(std::size_t k, Severity severity, const SourceLoc& at) {
  const std::string what = severity == Severity::Error ? "error" : "warning";
  return Diagnostic{severity, at, kLeftOutPrefix + std::to_string(k) + " more " + what + (k == 1 ? "" : "s")};
}

std::optional<Diagnostic> binary_content(const std::string& text, const FileName& file, const std::string& expected) {
  const std::string kind = io::binary_kind(text);
  if (kind.empty()) return std::nullopt;
  return Diagnostic{Severity::Error, SourceLoc{file, 0, 0},
                    "binary content (" + kind + "), not a text file: " + expected};
}

std::size_t counted(const std::vector<Diagnostic>& diagnostics, Severity severity) {
  const std::size_t prefix = std::strlen(kLeftOutPrefix);
  const std::string tail = std::string(" more ") + (severity == Severity::Error ? "error" : "warning");
  std::size_t total = 0;
  for (const Diagnostic& d : diagnostics) {
    if (d.severity != severity) continue;
    // Only a left_out_line has this shape: it has no line of its own.
    const std::string& m = d.message;
    std::size_t k = 0, i = prefix;
    if (d.loc.line == 0 && m.compare(0, prefix, kLeftOutPrefix) == 0)
      while (i < m.size() && m[i] >= '0' && m[i] <= '9') k = k * 10 + static_cast<std::size_t>(m[i++] - '0');
    total += i > prefix && m.compare(i, tail.size(), tail) == 0 ? k : 1;
  }
  return total;
}

}  // namespace btforge::model
