#pragma once
// The bounded list of diagnostics a reader returns (btforge/model/diagnostic.hpp).
#include <cstddef>
#include <vector>

#include "btforge/model/diagnostic.hpp"

namespace btforge::model {

// A reader lists at most this many errors (and as many warnings), then one "... and K more"
// line: a file that is no domain at all, or a million bad atoms, gives a short report.
constexpr std::size_t kMaxDiagnostics = 100;

// Keeps the first kMaxDiagnostics errors and warnings of `diagnostics` (in their order) and
// appends "... and K more errors" / "... and K more warnings" for the rest, at `file`.
void cap_diagnostics(std::vector<Diagnostic>& diagnostics, const FileName& file);

}  // namespace btforge::model
