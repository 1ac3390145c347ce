#pragma once
// Tree <-> JSON. The schema (stable; version 1):
//
//   node      := control | leaf
//   control   := {"type": "sequence" | "fallback" | "sequence_memory" | "fallback_memory",
//                 "children": [node, ...]}                       (at least one child)
//              | {"type": "parallel", "threshold": M, "children": [node, ...]}
//                                     M in 1..N; "threshold" absent means all N children (`p(`)
//   leaf      := {"type": "condition" | "action", "name": "on(a,b)"}   a ground name
//
// The document is the root node. No other keys are allowed; a leaf's type must agree with the
// vocabulary (predicate and action names are disjoint). Import errors are values: from text
// (parse_json_tree) every error gives the line and column of the offending value; from a parsed
// document (tree_from_json) a schema error names the node by its JSON pointer ("/children/1/type").
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "btforge/bt/tree.hpp"
#include "btforge/bt/tree_parse.hpp"
#include "btforge/bt/vocabulary.hpp"

namespace btforge::bt {

nlohmann::json to_json(const Tree& tree, const Vocabulary& vocabulary);
// Pretty-printed with two-space indents, ending in a newline.
std::string to_json_text(const Tree& tree, const Vocabulary& vocabulary);

TreeParse tree_from_json(const nlohmann::json& document, const Vocabulary& vocabulary);
TreeParse parse_json_tree(std::string_view text, const Vocabulary& vocabulary);

// "sequence", "fallback", ... as in the schema.
std::string_view json_type_name(NodeKind kind);

}  // namespace btforge::bt
