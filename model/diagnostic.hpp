#pragma once
// Errors and warnings with a source location: what the CLI prints as FILE:LINE:COL: error: MSG.
#include <string>
#include <vector>

namespace btforge::model {

struct SourceLoc {
  std::string file;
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
