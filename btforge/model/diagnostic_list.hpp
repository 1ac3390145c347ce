#pragma once
// The bounded list of diagnostics a reader returns (btforge/model/diagnostic.hpp).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "btforge/model/diagnostic.hpp"

namespace btforge::model {

// A reader lists at most this many errors (and as many warnings), then one "... and K more"
// line: a file that is no domain at all, or a million bad atoms, gives a short report.
constexpr std::size_t kMaxDiagnostics = 100;

// Keeps the first kMaxDiagnostics errors and warnings of `diagnostics` (in their order) and
// appends "... and K more errors" / "... and K more warnings" for the rest, at `file`.
void cap_diagnostics(std::vector<Diagnostic>& diagnostics, const FileName& file);

// The "... and K more errors" (or warnings) line that stands for `k` diagnostics left out; every
// reader that caps its list writes it, so that `counted` knows it.
Diagnostic left_out_line(std::size_t k, Severity severity, const SourceLoc& at);

// How many diagnostics of `severity` the list stands for: a left_out_line counts as its K (check's
// summary counts every warning, not the 100 listed and one line for the rest).
std::size_t counted(const std::vector<Diagnostic>& diagnostics, Severity severity);

// The error for a binary file (io::binary_kind) handed to a reader of text, before its parser
// reports the bytes as tokens or escapes the user never wrote: "binary content (a PNG image), not
// a text file: " + `expected` ("a domain is a YAML text file"). nullopt for text.
std::optional<Diagnostic> binary_content(const std::string& text, const FileName& file, const std::string& expected);

}  // namespace btforge::model
