#include "btforge/model/diagnostic.hpp"

#include <mutex>
#include <unordered_set>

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

// Length of the valid UTF-8 sequence starting at s[i] (0 when none starts there).
std::size_t utf8_length(std::string_view s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  std::size_t n = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k)
    if ((b(i + k) >> 6) != 2) return 0;
  // Overlong forms and surrogates are not UTF-8 either.
  if (n == 2 && c < 0xc2) return 0;
  if (n == 3 && ((c == 0xe0 && b(i + 1) < 0xa0) || (c == 0xed && b(i + 1) >= 0xa0))) return 0;
  if (n == 4 && ((c == 0xf0 && b(i + 1) < 0x90) || c > 0xf4 || (c == 0xf4 && b(i + 1) >= 0x90))) return 0;
  return n;
}

}  // namespace

std::size_t escape_bytes(std::string_view text, bool controls, std::size_t max_bytes, std::string& out) {
  static const char kHex[] = "0123456789abcdef";
  const std::size_t start = out.size();
  std::size_t i = 0;
  while (i < text.size()) {
    const auto u = static_cast<unsigned char>(text[i]);
    const std::size_t n = utf8_length(text, i);
    const bool hex = n == 0 || (controls && ((u < 0x20 && u != '\n') || u == 0x7f));
    if (out.size() - start + (hex ? 4 : n) > max_bytes) break;
    if (hex) {
      out += "\\x";
      out += kHex[u >> 4];
      out += kHex[u & 15];
      ++i;
    } else {
      out.append(text, i, n);
      i += n;
    }
  }
  return i;
}

std::string Diagnostic::str() const {
  std::string out = loc.file.str();
  if (loc.line > 0) {
    out += ':' + std::to_string(loc.line);
    if (loc.column > 0) out += ':' + std::to_string(loc.column);
  }
  if (!out.empty()) out += ": ";
  out += severity == Severity::Error ? "error: " : "warning: ";
  escape_bytes(message, true, std::string::npos, out);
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
  auto more = [&](std::size_t k, Severity severity, const char* what) {
    if (k > 0)
      kept.push_back(
          {severity, SourceLoc{file, 0, 0}, "... and " + std::to_string(k) + " more " + what + (k == 1 ? "" : "s")});
  };
  more(errors_left_out, Severity::Error, "error");
  more(warnings_left_out, Severity::Warning, "warning");
  diagnostics = std::move(kept);
}

}  // namespace btforge::model
