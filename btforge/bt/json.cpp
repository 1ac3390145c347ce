#include "btforge/bt/json.hpp"

#include <optional>
#include <vector>

#include "btforge/io/text.hpp"

namespace btforge::bt {
namespace {

using nlohmann::json;

std::optional<NodeKind> kind_from_type(std::string_view type) {
  if (type == "sequence") return NodeKind::Sequence;
  if (type == "fallback") return NodeKind::Fallback;
  if (type == "parallel") return NodeKind::Parallel;
  if (type == "sequence_memory") return NodeKind::SequenceMemory;
  if (type == "fallback_memory") return NodeKind::FallbackMemory;
  if (type == "condition") return NodeKind::Condition;
  if (type == "action") return NodeKind::Action;
  return std::nullopt;
}

json node_to_json(const Tree& tree, const Vocabulary& vocabulary, std::int32_t i) {
  const Node& node = tree.node(i);
  json out = json::object();
  out["type"] = std::string(json_type_name(node.kind));
  if (is_leaf(node.kind)) {
    out["name"] = vocabulary.name(node);
    return out;
  }
  if (node.kind == NodeKind::Parallel && node.threshold != 0) out["threshold"] = node.threshold;
  json children = json::array();
  const std::int32_t end = i + node.size;
  for (std::int32_t c = i + 1; c < end; c += tree.node(c).size) children.push_back(node_to_json(tree, vocabulary, c));
  out["children"] = std::move(children);
  return out;
}

// Iterative, with the JSON pointer of a node rebuilt from the stack only for an error message: a
// recursive reader that carried each node's pointer string overflowed the stack on deep input
// under ASan (fuzz/fuzz_json) and used memory quadratic in the depth.
class JsonReader {
 public:
  explicit JsonReader(const Vocabulary& vocabulary) : vocabulary_(vocabulary) {}
  bool read(const json& root);
  std::vector<Node> nodes;
  std::vector<std::int32_t> child_counts;
  std::string error;
  std::string unknown_leaf;  // the leaf name of an "unknown leaf" error
  // The failing node as the child indices from the root, the member the error is about, and the
  // error without its JSON pointer: parse_json_tree finds that place in the text.
  std::vector<std::size_t> path;
  std::string path_key;
  bool path_at_key = false;
  std::string bare_error;

 private:
  struct Frame {
    const json* children;  // the control node's "children" array
    std::size_t next;      // index of the next child to read
    std::size_t index;     // the control node's index in `nodes`
  };
  // Validates one node and appends it; a control node's children array goes to `children`.
  bool read_node(const json& value, const json*& children);
  // The JSON pointer of the node being read.
  std::string pointer() const {
    std::string out;
    for (const Frame& f : stack_) out += "/children/" + std::to_string(f.next - 1);
    return out;
  }
  // `key`: the member of the node the error is about ("" for the node itself); its value is
  // where the error points, or the key itself when the key is what is wrong.
  bool fail(const std::string& key, const std::string& message, bool at_key = false) {
    const std::string where = pointer() + (key.empty() ? "" : "/" + (at_key ? shown_token(key, false) : key));
    error = (where.empty() ? std::string("/") : where) + ": " + message;
    bare_error = message;
    for (const Frame& f : stack_) path.push_back(f.next - 1);
    path_key = key;
    path_at_key = at_key;
    return false;
  }
  const Vocabulary& vocabulary_;
  std::vector<Frame> stack_;
};

bool JsonReader::read(const json& root) {
  const json* value = &root;
  for (;;) {
    if (stack_.size() + 1 > kMaxTreeDepth)
      return fail("", "tree nested deeper than " + std::to_string(kMaxTreeDepth) + " levels");
    const json* children = nullptr;
    if (!read_node(*value, children)) return false;
    if (children) stack_.push_back(Frame{children, 0, nodes.size() - 1});
    while (!stack_.empty() && stack_.back().next == stack_.back().children->size()) stack_.pop_back();
    if (stack_.empty()) return true;
    Frame& parent = stack_.back();
    ++child_counts[parent.index];
    value = &(*parent.children)[parent.next++];
  }
}

bool JsonReader::read_node(const json& value, const json*& children_out) {
  if (!value.is_object()) return fail("", std::string("a node must be an object, found ") + value.type_name());
  auto type_it = value.find("type");
  if (type_it == value.end()) return fail("", "missing \"type\"");
  if (!type_it->is_string()) return fail("type", "\"type\" must be a string");
  const std::string type = type_it->get<std::string>();
  const auto kind = kind_from_type(type);
  if (!kind)
    return fail("type", "unknown type " + shown_token(type) +
                            " (sequence, fallback, parallel, sequence_memory, fallback_memory, condition, action)");
  for (auto it = value.begin(); it != value.end(); ++it) {
    const std::string& key = it.key();
    const bool allowed = key == "type" || (is_leaf(*kind) ? key == "name" : key == "children") ||
                         (*kind == NodeKind::Parallel && key == "threshold");
    if (!allowed)
      return fail(key, "unexpected key " + shown_token(key) + " in " + io::with_article(type) + " node", true);
  }

  if (is_leaf(*kind)) {
    auto name_it = value.find("name");
    if (name_it == value.end()) return fail("", io::with_article(type) + " needs a \"name\"");
    if (!name_it->is_string()) return fail("name", "\"name\" must be a string");
    const std::string name = name_it->get<std::string>();
    auto leaf = vocabulary_.find(name);
    if (!leaf) {
      unknown_leaf = name;
      return fail("name", unknown_leaf_message(name, vocabulary_));
    }
    if (leaf->kind != *kind)
      return fail("type", "'" + name + "' is " + (leaf->kind == NodeKind::Action ? "an action" : "a condition") +
                              ", not " + (*kind == NodeKind::Action ? "an action" : "a condition"));
    nodes.push_back(*leaf);
    child_counts.push_back(0);
    return true;
  }

  auto children_it = value.find("children");
  if (children_it == value.end()) return fail("", io::with_article(type) + " needs \"children\"");
  if (!children_it->is_array()) return fail("children", "\"children\" must be an array");
  const json& children = *children_it;
  if (children.empty()) return fail("children", io::with_article(type) + " needs at least one child");
  Node node = Node::control(*kind);
  if (*kind == NodeKind::Parallel) {
    auto threshold_it = value.find("threshold");
    if (threshold_it != value.end()) {
      if (!threshold_it->is_number_integer()) return fail("threshold", "\"threshold\" must be an integer");
      const auto m = threshold_it->get<std::int64_t>();
      if (m < 1 || m > static_cast<std::int64_t>(children.size()))
        return fail("threshold", "threshold " + std::to_string(m) + " not in 1.." + std::to_string(children.size()));
      node.threshold = static_cast<std::int32_t>(m);
    }
  }
  nodes.push_back(node);
  child_counts.push_back(0);
  children_out = &children;
  return true;
}

// The place of a reader's error in the JSON text it read: the text walked along the failing
// node's path (valid JSON, since it parsed), without recursion, so a deep tree costs no stack.
std::size_t skip_space(std::string_view t, std::size_t i) {
  while (i < t.size() && (t[i] == ' ' || t[i] == '\t' || t[i] == '\n' || t[i] == '\r')) ++i;
  return i;
}

std::size_t skip_string(std::string_view t, std::size_t i) {
  for (++i; i < t.size(); ++i) {
    if (t[i] == '\\')
      ++i;
    else if (t[i] == '"')
      return i + 1;
  }
  return t.size();
}

std::size_t skip_value(std::string_view t, std::size_t i) {
  if (i >= t.size()) return i;
  if (t[i] == '"') return skip_string(t, i);
  if (t[i] != '{' && t[i] != '[') {
    while (i < t.size() && std::string_view(",]} \t\r\n").find(t[i]) == std::string_view::npos) ++i;
    return i;
  }
  std::size_t depth = 0;
  while (i < t.size()) {
    if (t[i] == '"') {
      i = skip_string(t, i);
      continue;
    }
    if (t[i] == '{' || t[i] == '[') ++depth;
    if ((t[i] == '}' || t[i] == ']') && --depth == 0) return i + 1;
    ++i;
  }
  return i;
}

// At an object: where member `key`'s value starts (its key with `at_key`); the last of equal
// keys, as the parser keeps it.
std::optional<std::size_t> member_at(std::string_view t, std::size_t i, const std::string& key, bool at_key) {
  if (i >= t.size() || t[i] != '{') return std::nullopt;
  std::optional<std::size_t> found;
  for (i = skip_space(t, i + 1); i < t.size() && t[i] == '"';) {
    const std::size_t key_start = i;
    i = skip_string(t, i);
    const json name = json::parse(t.begin() + static_cast<std::ptrdiff_t>(key_start),
                                  t.begin() + static_cast<std::ptrdiff_t>(i), nullptr, false);
    i = skip_space(t, i);
    if (!name.is_string() || i >= t.size() || t[i] != ':') return std::nullopt;
    i = skip_space(t, i + 1);
    if (name.get_ref<const std::string&>() == key) found = at_key ? key_start : i;
    i = skip_space(t, skip_value(t, i));
    if (i >= t.size() || t[i] != ',') break;
    i = skip_space(t, i + 1);
  }
  return found;
}

// At an array: where element n starts.
std::optional<std::size_t> element_at(std::string_view t, std::size_t i, std::size_t n) {
  if (i >= t.size() || t[i] != '[') return std::nullopt;
  i = skip_space(t, i + 1);
  for (std::size_t k = 0; k < n; ++k) {
    i = skip_space(t, skip_value(t, i));
    if (i >= t.size() || t[i] != ',') return std::nullopt;
    i = skip_space(t, i + 1);
  }
  return i;
}

std::optional<std::size_t> error_offset(std::string_view text, const JsonReader& reader) {
  std::optional<std::size_t> at = skip_space(text, text.rfind("\xef\xbb\xbf", 0) == 0 ? 3 : 0);
  for (std::size_t child : reader.path) {
    if (at = member_at(text, *at, "children", false); !at) return at;
    if (at = element_at(text, *at, child); !at) return at;
  }
  if (!reader.path_key.empty()) at = member_at(text, *at, reader.path_key, reader.path_at_key);
  return at;
}

// With the text: the error at its line and column; without: at its JSON pointer.
TreeParse read_json_document(const json& document, const Vocabulary& vocabulary, const std::string_view* text) {
  TreeParse out;
  try {
    JsonReader reader(vocabulary);
    if (!reader.read(document)) {
      out.error = ParseError{0, 0, reader.error, reader.unknown_leaf};
      if (text)
        if (const auto offset = error_offset(*text, reader)) {
          out.error = error_at_offset(*text, *offset, reader.bare_error);
          out.error->unknown_leaf = reader.unknown_leaf;
        }
      return out;
    }
    out.tree = Tree::from_preorder(std::move(reader.nodes), reader.child_counts);
    if (std::string problem = out.tree.structure_error(); !problem.empty()) {
      out.tree = Tree{};
      out.error = ParseError{0, 0, "invalid tree: " + problem};
    }
  } catch (const std::exception& e) {
    out.tree = Tree{};
    out.error = ParseError{0, 0, std::string("cannot read the JSON tree: ") + e.what()};
  }
  return out;
}

}  // namespace

std::string_view json_type_name(NodeKind kind) {
  switch (kind) {
    case NodeKind::Sequence: return "sequence";
    case NodeKind::Fallback: return "fallback";
    case NodeKind::Parallel: return "parallel";
    case NodeKind::SequenceMemory: return "sequence_memory";
    case NodeKind::FallbackMemory: return "fallback_memory";
    case NodeKind::Condition: return "condition";
    case NodeKind::Action: return "action";
  }
  return "";
}

json to_json(const Tree& tree, const Vocabulary& vocabulary) {
  if (tree.empty()) return json(nullptr);
  return node_to_json(tree, vocabulary, 0);
}

std::string to_json_text(const Tree& tree, const Vocabulary& vocabulary) {
  const json document = to_json(tree, vocabulary);
  std::string text = io::dump_json(document, 2);
  if (text.size() > kMaxIndentedTreeBytes) text = io::dump_json(document);
  return text + "\n";
}

TreeParse tree_from_json(const json& document, const Vocabulary& vocabulary) {
  return read_json_document(document, vocabulary, nullptr);
}

TreeParse parse_json_tree(std::string_view text, const Vocabulary& vocabulary) {
  json document;
  try {
    document = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    // e.byte is 1-based and points just past the offending character.
    TreeParse out;
    const std::size_t offset = e.byte > 0 ? e.byte - 1 : 0;
    std::string message = e.what();
    // nlohmann prefixes "[json.exception.parse_error.101] parse error at line L, column C: ".
    if (auto colon = message.find(": "); colon != std::string::npos) message = message.substr(colon + 2);
    out.error = error_at_offset(text, offset, "JSON syntax: " + message);
    return out;
  } catch (const std::exception& e) {
    TreeParse out;
    out.error = ParseError{0, 0, std::string("cannot read the JSON: ") + e.what()};
    return out;
  }
  return read_json_document(document, vocabulary, &text);
}

}  // namespace btforge::bt
