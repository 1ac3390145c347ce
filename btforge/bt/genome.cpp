#include "btforge/bt/genome.hpp"

#include <algorithm>

#include <cctype>

#include "btforge/bt/tree_parse.hpp"
#include "btforge/io/text.hpp"

namespace btforge::bt {
namespace {

bool is_name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'; }

}  // namespace

namespace {

// One token at a time from `i` (skipping whitespace), so that the parser stops at the first bad
// token of a huge input instead of tokenising all of it first. false at the end of the text.
bool next_genome_token(std::string_view text, std::size_t& i, std::string& tok, std::size_t& at) {
  const std::size_t n = text.size();
  while (i < n && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
  if (i >= n) return false;
  const char c = text[i];
  const std::size_t start = i;
  at = start;
  // "!locked(door)": a negated condition's name starts with the negation prefix.
  const bool negated = c == kNegationPrefix && i + 1 < n && is_name_char(text[i + 1]);
  if (!negated && (c == ')' || !is_name_char(c))) {
    // A whole character, so that a message quotes a typographic quote as it was typed, not the
    // first byte of it (a stray byte stays one byte, shown as \xNN).
    const std::size_t length = std::max<std::size_t>(1, io::utf8_length(text, i));
    tok.assign(text.substr(i, length));
    i += length;
    return true;
  }
  if (negated) ++i;
  while (i < n && is_name_char(text[i])) ++i;
  std::string word(text.substr(start, i - start));
  NodeKind kind;
  std::int32_t threshold;
  if (i < n && text[i] == '(' && control_word(word, kind, threshold)) {
    tok = word + "(";
    ++i;
    return true;
  }
  // A leaf with arguments: the name, optional spaces, then a parenthesised argument list.
  std::size_t j = i;
  while (j < n && std::isspace(static_cast<unsigned char>(text[j]))) ++j;
  if (j < n && text[j] == '(') {
    std::size_t close = j + 1;
    while (close < n && text[close] != ')' && text[close] != '(') ++close;
    if (close < n && text[close] == ')') {
      tok = canonical_leaf_name(text.substr(start, close + 1 - start));
      i = close + 1;
      return true;
    }
    // Unbalanced: let the parser report the leaf with its opening parenthesis.
    tok = canonical_leaf_name(text.substr(start, j + 1 - start));
    i = j + 1;
    return true;
  }
  tok = std::move(word);
  return true;
}

}  // namespace

std::vector<std::string> genome_tokens(std::string_view text, std::vector<std::size_t>* offsets) {
  std::vector<std::string> tokens;
  std::size_t i = 0, at = 0;
  std::string tok;
  while (next_genome_token(text, i, tok, at)) {
    tokens.push_back(tok);
    if (offsets) offsets->push_back(at);
  }
  return tokens;
}

std::string control_token(const Node& node) {
  switch (node.kind) {
    case NodeKind::Sequence: return "s(";
    case NodeKind::Fallback: return "f(";
    case NodeKind::SequenceMemory: return "sm(";
    case NodeKind::FallbackMemory: return "fm(";
    case NodeKind::Parallel: return node.threshold == 0 ? "p(" : "p" + std::to_string(node.threshold) + "(";
    default: return "";
  }
}

GenomeParse parse_genome(std::string_view text, const Vocabulary& vocabulary) {
  GenomeParse out;
  std::size_t cursor = 0, offset = text.size();
  std::string tok;
  std::size_t t = 0;  // index of the current token
  auto fail = [&](std::size_t token, std::string message) {
    out.errors.push_back({token, offset, std::move(message)});
    out.tree = Tree{};
    return out;
  };

  std::vector<Node> nodes;
  std::vector<std::int32_t> child_counts;
  std::vector<std::int32_t> open;  // indices (into nodes) of unclosed control nodes
  for (; next_genome_token(text, cursor, tok, offset); ++t) {
    if (!open.empty() || nodes.empty()) {
      // fine: inside the root, or the root itself
    } else {
      return fail(t, "token " + shown_token(tok) + " after the root was closed");
    }
    if (tok == ")") {
      if (open.empty()) return fail(t, "')' without an open control node");
      if (child_counts[open.back()] == 0)
        return fail(t, "control node '" + control_token(nodes[open.back()]) + "' has no children");
      const Node& closing = nodes[open.back()];
      if (closing.kind == NodeKind::Parallel && closing.threshold > child_counts[open.back()])
        return fail(t, "'" + control_token(closing) + "' needs at least " + std::to_string(closing.threshold) +
                           " children, has " + std::to_string(child_counts[open.back()]));
      open.pop_back();
      continue;
    }
    if (!open.empty()) ++child_counts[open.back()];
    if (tok.size() >= 2 && tok.back() == '(') {
      NodeKind kind;
      std::int32_t threshold;
      if (control_word(std::string_view(tok).substr(0, tok.size() - 1), kind, threshold)) {
        // A control node's children sit one level deeper: it may not itself be at the limit.
        if (open.size() + 1 >= kMaxTreeDepth)
          return fail(t, "tree nested deeper than " + std::to_string(kMaxTreeDepth) + " levels");
        open.push_back(static_cast<std::int32_t>(nodes.size()));
        nodes.push_back(Node::control(kind, threshold));
        child_counts.push_back(0);
        continue;
      }
      const std::string head = tok.substr(0, tok.find('('));
      return fail(t, "no ')' closes the arguments of " + shown_token(tok) + ", and '" + shown_token(head, false) +
                         "' is not a control node (s f sm fm p pN)");
    }
    if (!is_name_char(tok[0]) && std::max<std::size_t>(1, io::utf8_length(tok, 0)) == tok.size())
      return fail(t, "unexpected character " + shown_token(tok));
    auto leaf = vocabulary.find(tok);
    if (!leaf) {
      // "p0( x )" reads as a leaf p0(x), since p0 is no control word; the user meant a Parallel.
      if (const std::size_t paren = tok.find('(');
          paren != std::string::npos && paren >= 2 && tok[0] == 'p' && tok[1] == '0' &&
          std::all_of(tok.begin() + 1, tok.begin() + static_cast<std::ptrdiff_t>(paren),
                      [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
        return fail(t, "'" + tok.substr(0, paren + 1) +
                           "' is no control node: a Parallel pM( needs M >= 1 (it succeeds when M children succeed; "
                           "p( when all do)");
      fail(t, unknown_leaf_message(tok, vocabulary));
      out.errors.back().unknown_leaf = tok;
      return out;
    }
    nodes.push_back(*leaf);
    child_counts.push_back(0);
  }
  offset = text.size();
  if (nodes.empty()) return fail(0, "empty genome");
  if (!open.empty()) return fail(t, std::to_string(open.size()) + " control node(s) not closed: missing ')'");
  out.tree = Tree::from_preorder(std::move(nodes), child_counts);
  return out;
}

std::string to_genome(const Tree& tree, const Vocabulary& vocabulary) {
  std::string out;
  std::vector<std::int32_t> ends;
  const auto& nodes = tree.nodes();
  for (std::int32_t i = 0; i < static_cast<std::int32_t>(nodes.size()); ++i) {
    while (!ends.empty() && ends.back() <= i) {
      out += ") ";
      ends.pop_back();
    }
    const Node& node = nodes[i];
    if (is_control(node.kind)) {
      out += control_token(node);
      out += ' ';
      ends.push_back(i + node.size);
    } else {
      out += vocabulary.name(node);
      out += ' ';
    }
  }
  while (!ends.empty()) {
    out += ") ";
    ends.pop_back();
  }
  if (!out.empty()) out.pop_back();
  return out;
}

bool control_word(std::string_view word, NodeKind& kind, std::int32_t& threshold) {
  threshold = 0;
  if (word == "s") {
    kind = NodeKind::Sequence;
    return true;
  }
  if (word == "f") {
    kind = NodeKind::Fallback;
    return true;
  }
  if (word == "sm") {
    kind = NodeKind::SequenceMemory;
    return true;
  }
  if (word == "fm") {
    kind = NodeKind::FallbackMemory;
    return true;
  }
  if (!word.empty() && word[0] == 'p') {
    if (word.size() == 1) {
      kind = NodeKind::Parallel;
      return true;
    }
    if (word.size() > 7) return false;
    std::int32_t m = 0;
    for (std::size_t k = 1; k < word.size(); ++k) {
      if (!std::isdigit(static_cast<unsigned char>(word[k]))) return false;
      m = m * 10 + (word[k] - '0');
    }
    if (word[1] == '0') return false;  // p0( / p01( are not tokens
    kind = NodeKind::Parallel;
    threshold = m;
    return true;
  }
  return false;
}

bool is_reserved_genome_word(std::string_view name) {
  if (is_control_word(name)) return true;
  return name.size() >= 2 && name[0] == 'p' && std::all_of(name.begin() + 1, name.end(), [](char c) {
           return std::isdigit(static_cast<unsigned char>(c)) != 0;
         });
}

}  // namespace btforge::bt
