#pragma once
// Errors and warnings with a source location: what the CLI prints as FILE:LINE:COL: error: MSG.
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace btforge::model {

// A file's path as locations hold it: interned, so copying a location (a reader keeps one per
// token and per atom) copies a pointer, not the name. Reads as the std::string it holds. Each
// distinct path is stored once for the life of the process (programs read a handful of files).
class FileName {
 public:
  FileName() = default;
  FileName(const std::string& path)  // NOLINT(google-explicit-constructor): a path is a file name
      : path_(path.empty() ? nullptr : intern(path)) {}
  FileName(const char* path) : FileName(std::string(path)) {}  // NOLINT(google-explicit-constructor)
  const std::string& str() const { return path_ ? *path_ : empty_name(); }
  operator const std::string&() const { return str(); }  // NOLINT(google-explicit-constructor)
  bool empty() const { return path_ == nullptr; }
  std::size_t size() const { return str().size(); }
  const char* c_str() const { return str().c_str(); }
  // Whether both point at one stored copy of the name.
  bool shares(const FileName& o) const { return path_ == o.path_; }

  friend bool operator==(const FileName& a, const FileName& b) { return a.path_ == b.path_; }
  friend bool operator==(const FileName& a, const std::string& b) { return a.str() == b; }
  friend bool operator==(const std::string& a, const FileName& b) { return a == b.str(); }
  friend bool operator==(const FileName& a, const char* b) { return a.str() == b; }
  friend bool operator!=(const FileName& a, const FileName& b) { return !(a == b); }
  friend bool operator!=(const FileName& a, const std::string& b) { return !(a == b); }
  friend bool operator!=(const std::string& a, const FileName& b) { return !(a == b); }
  friend bool operator!=(const FileName& a, const char* b) { return !(a == b); }
  friend std::string operator+(const FileName& a, const std::string& b) { return a.str() + b; }
  friend std::string operator+(const FileName& a, const char* b) { return a.str() + b; }
  friend std::string operator+(const FileName& a, char b) { return a.str() + b; }
  friend std::string operator+(const std::string& a, const FileName& b) { return a + b.str(); }
  friend std::string operator+(const char* a, const FileName& b) { return a + b.str(); }
  friend std::ostream& operator<<(std::ostream& os, const FileName& f) { return os << f.str(); }

 private:
  static const std::string* intern(const std::string& path);  // btforge/model/diagnostic.cpp
  static const std::string& empty_name();
  const std::string* path_ = nullptr;
};

struct SourceLoc {
  FileName file;
  int line = 0;    // 1-based; 0 = unknown
  int column = 0;  // 1-based; 0 = unknown
};

enum class Severity { Error, Warning };

struct Diagnostic {
  Severity severity = Severity::Error;
  SourceLoc loc;
  std::string message;
  // "FILE:LINE:COL: error: MESSAGE" (LINE/COL left out when unknown).
  std::string str() const;
};

bool has_errors(const std::vector<Diagnostic>& diagnostics);

}  // namespace btforge::model
