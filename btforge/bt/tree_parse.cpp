#include "btforge/bt/tree_parse.hpp"

#include <algorithm>

namespace btforge::bt {

std::string shown_token(std::string_view token, bool quoted) {
  static const char kHex[] = "0123456789abcdef";
  std::string out = quoted ? "'" : "";
  const std::size_t n = std::min(token.size(), kMaxShownToken);
  for (std::size_t i = 0; i < n; ++i) {
    const auto u = static_cast<unsigned char>(token[i]);
    if (u < 0x20 || u == 0x7f) {
      out += "\\x";
      out += kHex[u >> 4];
      out += kHex[u & 15];
    } else {
      out += token[i];
    }
  }
  if (token.size() > n) out += "...";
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
