#pragma once
// A command given --json answers a program on stdout even when it fails: whatever it reported on
// stderr (located diagnostics, "btforge CMD: error: ..." lines, usage errors) is kept while it
// runs, and when it ends with a non-zero exit code and wrote nothing on stdout, one JSON object
// describes the failure there (docs/commands.md, "Errors as JSON"). The exit code is unchanged.
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "btforge/model/diagnostic.hpp"

namespace btforge::cli {

// {"file", "line", "column", "severity", "message"}: the one form every --json output gives a
// diagnostic in (line and column 0 when unknown; file "" for a message about no file).
nlohmann::json diagnostic_json(const model::Diagnostic& d);

// A stderr line as the commands print them ("FILE:LINE:COL: error: MSG", "FILE: warning: MSG",
// "btforge run: error: MSG") read back as a diagnostic; nullopt for any other line.
std::optional<model::Diagnostic> parse_diagnostic_line(const std::string& line);

// While alive (and only when `active`), stderr is copied into a record and stdout is watched.
class JsonErrorReport {
 public:
  JsonErrorReport(std::string command, bool active);
  ~JsonErrorReport();
  JsonErrorReport(const JsonErrorReport&) = delete;
  JsonErrorReport& operator=(const JsonErrorReport&) = delete;

  // The object a failed command leaves on stdout; exposed for the tests.
  nlohmann::json error_object(int exit_code) const;
  // Prints error_object(exit_code) on stdout when exit_code != 0 and stdout is still empty.
  void finish(int exit_code);

  struct Buffers;

 private:
  std::string command_;
  std::unique_ptr<Buffers> buffers_;
};

// Whether the command line asks for JSON on stdout: --json, or --format json without -o (before
// any "--"), as the report must know before the command line is parsed (a usage error is
// reported too).
bool wants_json(int argc, char** argv);

}  // namespace btforge::cli
