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

// Length of the valid UTF-8 sequence at text[i], 0 if none starts there.
std::size_t utf8_length(const std::string& text, std::size_t i) {
  const auto u = static_cast<unsigned char>(text[i]);
  const std::size_t n = u >= 0xf0 && u <= 0xf4 ? 4 : u >= 0xe0 && u < 0xf0 ? 3 : u >= 0xc2 && u < 0xe0 ? 2 : 0;
  if (n == 0 || i + n > text.size()) return 0;
  for (std::size_t k = 1; k < n; ++k)
    if ((static_cast<unsigned char>(text[i + k]) & 0xc0) != 0x80) return 0;
  return n;
}

// Control bytes (but line breaks) and bytes of no valid UTF-8 character as \xNN
// (docs/commands.md): a message may quote a raw byte of the input, such as half a character.
std::string inert(const std::string& text) {
  static const char kHex[] = "0123456789abcdef";
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    const auto u = static_cast<unsigned char>(text[i]);
    const std::size_t n = u >= 0x80 ? utf8_length(text, i) : 1;
    if ((u < 0x20 && u != '\n') || u == 0x7f || n == 0) {
      out += "\\x";
      out += kHex[u >> 4];
      out += kHex[u & 15];
      ++i;
    } else {
      out.append(text, i, n);
      i += n;
    }
  }
  return out;
}

}  // namespace

std::string Diagnostic::str() const {
  std::string out = loc.file.str();
  if (loc.line > 0) {
    out += ':' + std::to_string(loc.line);
    if (loc.column > 0) out += ':' + std::to_string(loc.column);
  }
  if (!out.empty()) out += ": ";
  out += severity == Severity::Error ? "error: " : "warning: ";
  out += inert(message);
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
