#include "btforge/io/text.hpp"

#include <charconv>
#include <cmath>

namespace btforge::io {

bool decimal_whole(std::string_view text, std::uint64_t& value) {
  if (text.empty() || text.front() < '0' || text.front() > '9') return false;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);  // base 10, unsigned: digits only
  return ptr == end && ec == std::errc();
}

bool decimal_number(std::string_view text, double& value) {
  if (text.empty()) return false;
  const char c = text.front();
  if (!((c >= '0' && c <= '9') || c == '.' || c == '-')) return false;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value, std::chars_format::general);
  return ptr == end && ec == std::errc() && std::isfinite(value);
}

std::size_t utf8_length(std::string_view s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  std::size_t n = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k)
    if ((b(i + k) >> 6) != 2) return 0;
  // Overlong forms and surrogates are not UTF-8 either.
  if (n == 2 && c < 0xc2) return 0;
  if (n == 3 && ((c == 0xe0 && b(i + 1) < 0xa0) || (c == 0xed && b(i + 1) >= 0xa0))) return 0;
  if (n == 4 && ((c == 0xf0 && b(i + 1) < 0x90) || c > 0xf4 || (c == 0xf4 && b(i + 1) >= 0x90))) return 0;
  return n;
}

std::size_t escape_bytes(std::string_view text, bool controls, std::size_t max_bytes, std::string& out) {
  static const char kHex[] = "0123456789abcdef";
  const std::size_t start = out.size();
  std::size_t i = 0;
  while (i < text.size()) {
    const auto u = static_cast<unsigned char>(text[i]);
    const std::size_t n = utf8_length(text, i);
    const bool hex = n == 0 || (controls && ((u < 0x20 && u != '\n') || u == 0x7f));
    if (out.size() - start + (hex ? 4 : n) > max_bytes) break;
    if (hex) {
      out += "\\x";
      out += kHex[u >> 4];
      out += kHex[u & 15];
      ++i;
    } else {
      out.append(text, i, n);
      i += n;
    }
  }
  return i;
}

std::string with_article(const std::string& word, bool quoted) {
  const bool vowel = !word.empty() && std::string_view("aeiouAEIOU").find(word[0]) != std::string_view::npos;
  return (vowel ? "an " : "a ") + (quoted ? "'" + word + "'" : word);
}

std::string binary_kind(std::string_view text) {
  struct Signature {
    std::string_view magic;
    const char* kind;
  };
  using namespace std::string_view_literals;
  static const Signature kSignatures[] = {
      {"\x89PNG\r\n\x1a\n"sv, "a PNG image"},
      {"\x1f\x8b"sv, "gzip data"},
      {"PK\x03\x04"sv, "a zip archive"},
      {"\x7f"
       "ELF"sv,
       "an ELF executable"},
      {"\xff\xd8\xff"sv, "a JPEG image"},
      {"GIF8"sv, "a GIF image"},
      {"%PDF-"sv, "a PDF document"},
      {"\xfd"
       "7zXZ\x00"sv,
       "xz data"},
      {"\x28\xb5\x2f\xfd"sv, "zstd data"},
  };
  for (const Signature& s : kSignatures)
    if (text.substr(0, s.magic.size()) == s.magic) return s.kind;
  // A text file with one stray NUL is still text; a binary file of no known kind has NULs among
  // many other bytes no text holds (git's heuristic looks at the same first few kilobytes).
  constexpr std::size_t kSample = 8192;
  const std::string_view head = text.substr(0, kSample);
  if (head.find('\0') == std::string_view::npos) return "";
  std::size_t odd = 0;
  for (std::size_t i = 0; i < head.size();) {
    const auto u = static_cast<unsigned char>(head[i]);
    const std::size_t n = utf8_length(head, i);
    if (n == 0 || (u < 0x20 && u != '\n' && u != '\r' && u != '\t')) ++odd;
    i += n == 0 ? 1 : n;
  }
  return odd * 10 > head.size() ? "binary data" : "";
}

namespace {

std::string valid_utf8(const std::string& s) {
  std::string out;
  escape_bytes(s, false, std::string::npos, out);
  return out;
}

template <class Json>
Json with_valid_strings(const Json& j) {
  if (j.is_string()) return valid_utf8(j.template get_ref<const std::string&>());
  if (j.is_array()) {
    Json out = Json::array();
    for (const auto& item : j) out.push_back(with_valid_strings(item));
    return out;
  }
  if (j.is_object()) {
    Json out = Json::object();
    for (auto it = j.begin(); it != j.end(); ++it) out[valid_utf8(it.key())] = with_valid_strings(it.value());
    return out;
  }
  return j;
}

// Nearly every document is valid UTF-8 already: the copy is made only for the rare one that is not.
template <class Json>
std::string dump_valid(const Json& j, int indent) {
  try {
    return j.dump(indent);
  } catch (const typename Json::type_error&) {
    return with_valid_strings(j).dump(indent);
  }
}

}  // namespace

std::string dump_json(const nlohmann::json& j, int indent) { return dump_valid(j, indent); }
std::string dump_json(const nlohmann::ordered_json& j, int indent) { return dump_valid(j, indent); }

}  // namespace btforge::io
