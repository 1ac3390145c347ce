#pragma once
// The result of reading a tree from text in any format: the tree, or an error with a location.
#include <cstddef>
#include <optional>
#include <string_view>
#include <string>

#include "btforge/bt/tree.hpp"

namespace btforge::bt {

// Importers (genome text, XML, JSON) refuse trees deeper than this (a single leaf has depth 1):
// ticking and the JSON export recurse once per level, and a hostile file nested a hundred
// thousand levels deep would exhaust the stack (found by fuzz/fuzz_json under ASan at ~2000).
constexpr std::size_t kMaxTreeDepth = 1000;
// BT.CPP XML nests the tree in <root><BehaviorTree>, and tinyxml2 refuses documents nested
// deeper than TINYXML2_MAX_ELEMENT_DEPTH (100 in Debian's 9.0): the XML reader and writer both
// stop here, so every XML file btforge writes reads back (tests/bt/format_limits_test.cpp).
constexpr std::size_t kMaxXmlTreeDepth = 97;
// JSON and XML are indented by depth, so a deep tree's text grows with depth times nodes (the
// planner's tree of IPC driverlog p20, 46,176 nodes 192 levels deep, was 37 MB of JSON, past the
// 16 MiB that `run --tree` reads by default: btforge/io/input_file.hpp). Past this size they are
// written without indentation, which their readers take alike.
constexpr std::size_t kMaxIndentedTreeBytes = 4u << 20;

struct ParseError {
  std::size_t line = 0;    // 1-based; 0 when the format gives no line
  std::size_t column = 0;  // 1-based; 0 when the format gives no column
  std::string message;
  // When the error is a leaf name the vocabulary lacks: that name, for a "did you mean" hint
  // (cli/tree_input.cpp; the hint is model's, which bt cannot link).
  std::string unknown_leaf = {};
};

struct TreeParse {
  Tree tree;  // empty when error is set
  std::optional<ParseError> error;
  bool ok() const { return !error.has_value(); }
};

// A token of the input as an error message echoes it: in single quotes (unless `quoted` is
// false), control bytes and bytes of no UTF-8 character written as \xNN (io::escape_bytes), cut
// to kMaxShownToken bytes, never inside a character, with "..." after, so that a hostile file
// cannot flood the terminal or move its cursor, and a message stays valid UTF-8.
constexpr std::size_t kMaxShownToken = 80;
std::string shown_token(std::string_view token, bool quoted = true);

// 1-based line and column of a 0-based byte offset in text (an offset past the end points just
// after the last character).
ParseError error_at_offset(std::string_view text, std::size_t offset, std::string message);

}  // namespace btforge::bt
