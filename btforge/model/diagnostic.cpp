#include "btforge/model/diagnostic.hpp"

#include <mutex>
#include <unordered_set>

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

std::string Diagnostic::str() const {
  std::string out = loc.file.str();
  if (loc.line > 0) {
    out += ':' + std::to_string(loc.line);
    if (loc.column > 0) out += ':' + std::to_string(loc.column);
  }
  if (!out.empty()) out += ": ";
  out += severity == Severity::Error ? "error: " : "warning: ";
  out += message;
  return out;
}

bool has_errors(const std::vector<Diagnostic>& diagnostics) {
  for (const auto& d : diagnostics)
    if (d.severity == Severity::Error) return true;
  return false;
}

}  // namespace btforge::model
