#pragma once
// The thesis's genome text: one token per gene, `s(` `f(` `p(` `pM(` `sm(` `fm(` open a control
// node, `)` closes the innermost one, leaves are ground names. Tree <-> text is a bijection on
// valid trees.
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "bt/tree.hpp"
#include "bt/vocabulary.hpp"

namespace btforge::bt {

struct GenomeError {
  std::size_t token = 0;   // 0-based token index
  std::size_t offset = 0;  // 0-based character offset in the text
  std::string message;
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

}  // namespace btforge::bt
