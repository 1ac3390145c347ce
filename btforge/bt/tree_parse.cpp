#include "btforge/bt/tree_parse.hpp"

#include <algorithm>

#include "btforge/io/text.hpp"

namespace btforge::bt {

std::string shown_token(std::string_view token, bool quoted) {
  std::string out = quoted ? "'" : "";
  if (io::escape_bytes(token, true, kMaxShownToken, out) < token.size()) out += "...";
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
