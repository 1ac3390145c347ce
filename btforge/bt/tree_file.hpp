#pragma once
// Reading and writing a tree in any of its formats. Content tells the input formats apart:
// after leading whitespace (and a UTF-8 byte-order mark), '<' is BT.CPP XML, '{' is JSON,
// anything else is genome text.
#include <optional>
#include <string>
#include <string_view>

#include "btforge/bt/tree.hpp"
#include "btforge/bt/tree_parse.hpp"
#include "btforge/bt/vocabulary.hpp"

namespace btforge::bt {

enum class TreeFormat { Text, Genome, Json, Dot, Xml };

// "text", "genome", "json", "dot", "xml"; nullopt for anything else.
std::optional<TreeFormat> tree_format_from_name(std::string_view name);
std::string_view tree_format_name(TreeFormat format);

// Genome, Xml or Json, by content.
TreeFormat detect_tree_format(std::string_view content);

// The tree, or an error with a 1-based line and column where the format gives them (genome
// text and JSON syntax: line and column; XML: line; JSON schema errors: a JSON pointer in the
// message).
TreeParse load_tree_text(std::string_view content, const Vocabulary& vocabulary);

std::string format_tree(const Tree& tree, const Vocabulary& vocabulary, TreeFormat format);
// nullopt when `format` is not one of the names above, or when the format could not read the tree
// back (write_problem); then `problem`, when given, says why.
std::optional<std::string> format_tree(const Tree& tree, const Vocabulary& vocabulary, std::string_view format,
                                       std::string* problem = nullptr);

// Why `tree` must not be written as `format`, or an empty string: every format btforge writes
// must read back, so a tree deeper than the format's reader accepts (kMaxTreeDepth; for XML
// kMaxXmlTreeDepth, tinyxml2's nesting limit) is refused rather than written.
std::string write_problem(const Tree& tree, TreeFormat format);

}  // namespace btforge::bt
