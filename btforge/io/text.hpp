#pragma once
// Text that comes from outside (file names are bytes on Linux, a genome pasted from a web page,
// an XML attribute) may hold bytes of no UTF-8 character. Messages quote such bytes as \xNN, and
// every JSON document btforge writes goes through dump_json, which never throws on them.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace btforge::io {

// Length of the valid UTF-8 sequence starting at s[i] (0 when none starts there: a lone or cut
// byte, an overlong form, a surrogate).
std::size_t utf8_length(std::string_view s, std::size_t i);

// Appends `text` to `out` with bytes of no valid UTF-8 character as \xNN, and with `controls`
// control bytes too (but line breaks). Stops before what would take `out` past `max_bytes` more
// bytes, never inside a character or an escape; returns how many bytes of `text` it took.
std::size_t escape_bytes(std::string_view text, bool controls, std::size_t max_bytes, std::string& out);

// "an action", "a sequence"; with `quoted`, the word in single quotes: "an 'object'". The
// article goes by the word's first letter (a vowel: "an"), which the names of btforge's node kinds
// and of most types follow.
std::string with_article(const std::string& word, bool quoted = false);

// What a reader of a text format is handed when the user named a binary file (an image, an
// archive): "a PNG image", "gzip data", ... for a known signature, "binary data" when the first
// bytes hold a NUL among mostly non-text bytes, "" for text (which may still hold a stray NUL:
// the caller reports that one at its place). Decided before a parser sees the bytes, whose own
// messages about them would be about escapes the user never wrote.
std::string binary_kind(std::string_view text);

// A whole number written in decimal digits only: no sign, no blank, and no prefix read as
// another base, so "010" is ten and "0x10" is refused (std::stoull and yaml-cpp's as<int> read
// those as eight and sixteen). False when `text` is not such a number or does not fit in 64 bits.
// Every reader of a count or a seed (flags, a domain's sections) goes through this one.
bool decimal_whole(std::string_view text, std::uint64_t& value);
// A finite number in decimal notation ("-0.5", "2e-3", ".5"): no leading blank or '+', no
// hexadecimal float ("0x1p-1"), no inf or nan, and no underflow to 0 ("1e-400"), all of which
// strtod and yaml-cpp's as<double> take. The readers of flags and of domain sections share it.
bool decimal_number(std::string_view text, double& value);

// j.dump(indent), with every string (and key) that is not valid UTF-8 written with its stray
// bytes as the text \xNN (escape_bytes) instead of throwing nlohmann's type_error 316.
std::string dump_json(const nlohmann::json& j, int indent = -1);
// Same for a document that keeps its keys in insertion order (trace lines).
std::string dump_json(const nlohmann::ordered_json& j, int indent = -1);

}  // namespace btforge::io
