#include "cli/text_escape.hpp"

#include <cstring>

namespace btforge::cli {
namespace {

void hex_byte(std::string& out, unsigned char u) {
  static const char kHex[] = "0123456789abcdef";
  out += "\\x";
  out += kHex[u >> 4];
  out += kHex[u & 15];
}

}  // namespace

std::string cut_text(std::string_view text, std::size_t max_bytes, std::string_view where_full) {
  if (text.size() <= max_bytes) return std::string(text);
  std::size_t end = max_bytes;
  while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xc0) == 0x80) --end;  // not inside a character
  return std::string(text.substr(0, end)) + "... (" + std::to_string(text.size() - end) + " more characters; " +
         std::string(where_full) + ")";
}

std::string terminal_text(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto u = static_cast<unsigned char>(text[i]);
    if (u < 0x20 || u == 0x7f) {
      hex_byte(out, u);
    } else if (u == 0xc2 && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) >= 0x80 &&
               static_cast<unsigned char>(text[i + 1]) <= 0x9f) {
      hex_byte(out, u);
      hex_byte(out, static_cast<unsigned char>(text[++i]));
    } else if (u >= 0x80 && u <= 0x9f && (i == 0 || static_cast<unsigned char>(text[i - 1]) < 0x80)) {
      hex_byte(out, u);  // a lone C1 byte (8-bit terminals read 0x9b as CSI)
    } else {
      out += text[i];
    }
  }
  return out;
}

std::string markdown_text(std::string_view text) {
  std::string out;
  for (char ch : terminal_text(text)) {
    if (ch == '<')
      out += "&lt;";
    else if (ch == '>')
      out += "&gt;";
    else if (ch == '&')
      out += "&amp;";
    else if (std::strchr("\\`*_[]|~", ch) != nullptr && ch != '\0') {
      out += '\\';
      out += ch;
    } else {
      out += ch;
    }
  }
  return out;
}

std::string gnuplot_string(std::string_view text) {
  std::string out = "'";
  for (char ch : terminal_text(text)) {
    if (ch == '\'') out += '\'';
    out += ch;
  }
  return out + "'";
}

}  // namespace btforge::cli
