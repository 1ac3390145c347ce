#include "btforge/bt/tree_parse.hpp"

#include <algorithm>

#include "btforge/io/text.hpp"

namespace btforge::bt {

std::string shown_token(std::string_view token, bool quoted) {
  std::string out = quoted ? "'" : "";
  const std::size_t start = out.size();
  std::size_t i = 0;
  // io::escape_bytes keeps line breaks; a quoted token shows them as \x0a, on one line.
  while (i < token.size()) {
    const std::size_t room = kMaxShownToken - (out.size() - start);
    const std::size_t line_end = std::min(token.find('\n', i), token.size());
    const std::size_t taken = io::escape_bytes(token.substr(i, line_end - i), true, room, out);
    i += taken;
    if (i < line_end || i == token.size()) break;
    if (out.size() - start + 4 > kMaxShownToken) break;
    out += "\\x0a";
    ++i;
  }
  if (i < token.size()) out += "...";
  if (quoted) out += "'";
  return out;
}

ParseError error_at_offset(std::string_view text, std::size_t offset, std::string message) {
  offset = std::min(offset, text.size());
  ParseError e;
  e.line = 1;
  e.column = 1;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++e.line;
      e.column = 1;
    } else {
      ++e.column;
    }
  }
  e.message = std::move(message);
  return e;
}

}  // namespace btforge::bt
