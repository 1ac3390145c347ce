#pragma once
// The thesis's genome text: one token per gene, `s(` `f(` `p(` `pM(` `sm(` `fm(` open a control
// node, `)` closes the innermost one, leaves are ground names. Tree <-> text is a bijection on
// valid trees.
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "btforge/bt/tree.hpp"
#include "btforge/bt/vocabulary.hpp"

namespace btforge::bt {

struct GenomeError {
  std::size_t token = 0;   // 0-based token index
  std::size_t offset = 0;  // 0-based character offset in the text
  std::string message;
  std::string unknown_leaf = {};  // as ParseError::unknown_leaf
};

struct GenomeParse {
  Tree tree;
  std::vector<GenomeError> errors;  // empty on success
  bool ok() const { return errors.empty(); }
};

// Splits genome text into tokens; a leaf token keeps its parentheses ("on(a,b)") and loses its
// whitespace.
std::vector<std::string> genome_tokens(std::string_view text, std::vector<std::size_t>* offsets = nullptr);

GenomeParse parse_genome(std::string_view text, const Vocabulary& vocabulary);
std::string to_genome(const Tree& tree, const Vocabulary& vocabulary);

// Control-node token, e.g. "s(", "p2(".
std::string control_token(const Node& node);

// The one rule for control words (the token without its '('): "s", "f", "sm", "fm", "p" and
// "pM" for M = 1..999999 without a leading zero. Sets the node's kind and threshold (0 for
// "p"). The genome reader, the GA's control-node lists and the domain readers all use it.
bool control_word(std::string_view word, NodeKind& kind, std::int32_t& threshold);
inline bool is_control_word(std::string_view word) {
  NodeKind kind;
  std::int32_t threshold;
  return control_word(word, kind, threshold);
}
// A name a domain may not give a predicate, action or object: a control word, or "p" and digits
// ("p0", "p01": not control nodes, but a reader of the genome would take them for one).
bool is_reserved_genome_word(std::string_view name);

}  // namespace btforge::bt
