#pragma once
// Text from outside (a domain's name, a file name, a planner's reason) written into a place that
// would read some of its bytes as commands: one escaping function per place, used by every writer
// of that place. Each leaves ordinary names as they are and turns everything else into inert,
// visible text.
#include <string>
#include <string_view>

namespace btforge::cli {

// For a terminal: control bytes (C0, DEL, and the C1 controls U+0080..U+009F, which some
// terminals obey as ESC sequences) written as \xNN; nothing is cut.
std::string terminal_text(std::string_view text);

// For one line of a terminal: `text` when it has at most `max_bytes` bytes, else its start (cut
// between UTF-8 characters) and "... (N more characters; WHERE_FULL)", WHERE_FULL saying where
// the whole text is (e.g. "--json has all of it").
std::string cut_text(std::string_view text, std::size_t max_bytes, std::string_view where_full);

// For markdown (report.md): terminal_text, then markdown's and HTML's active characters made
// literal (backslash escapes; '<', '>' and '&' as entities). No newline survives, so a name
// can start no heading or list; it can open no link, code span, emphasis, table cell or element.
std::string markdown_text(std::string_view text);

// A gnuplot string constant in single quotes (no backquote substitution, no backslash escapes
// there): a quote doubled, control bytes as the visible text \xNN, so a name can end neither the
// string nor the line.
std::string gnuplot_string(std::string_view text);

}  // namespace btforge::cli
