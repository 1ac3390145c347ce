#pragma once
// The tower3 domain (domains/tower3.yaml), loaded and grounded once per fuzzing process: the
// tree-format targets parse against its vocabulary, as `btforge show domains/tower3.yaml --tree`
// does.
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <string_view>

#include "btforge/bt/tree_file.hpp"
#include "fuzz/require.hpp"
#include "btforge/model/domain.hpp"
#include "btforge/model/grounding.hpp"

namespace btforge::fuzz {

struct Tower3 {
  model::Domain domain;
  model::Grounded grounded;  // owns a copy of `domain`
};

inline const Tower3& tower3() {
  static const std::unique_ptr<Tower3> loaded = [] {
    auto t = std::make_unique<Tower3>();
    model::LoadResult result = model::load_domain_file(BTFORGE_SOURCE_DIR "/domains/tower3.yaml");
    if (!result.domain) {
      std::fprintf(stderr, "fuzz: cannot load domains/tower3.yaml\n");
      std::abort();
    }
    t->domain = std::move(*result.domain);
    model::GroundResult g = model::ground(t->domain);
    if (!g.grounded) {
      std::fprintf(stderr, "fuzz: cannot ground domains/tower3.yaml\n");
      std::abort();
    }
    t->grounded = std::move(*g.grounded);
    return t;
  }();
  return *loaded;
}

// Every export of an imported tree must work (text view, genome, JSON, DOT, XML): `btforge show`
// writes any of them for any tree it read.
inline void export_all_formats(const bt::Tree& tree, const bt::Vocabulary& vocabulary) {
  for (auto format :
       {bt::TreeFormat::Text, bt::TreeFormat::Genome, bt::TreeFormat::Json, bt::TreeFormat::Dot, bt::TreeFormat::Xml})
    require(!bt::format_tree(tree, vocabulary, format).empty(), "every export format writes something");
}

// One input through a tree format: its parse, its printing and the parse of that printing.
template <class Parse>
struct RoundTrip {
  Parse parsed;
  std::string printed;  // empty when the parse failed
  Parse reparsed;       // likewise
};

// What every tree-format target checks, for a format given by its parser and printer: a failed
// parse returns an empty tree; a parsed tree is structurally valid, within the import depth limit
// and exports in every format; printing it in its own format and parsing that gives it back.
// Returns the round trip, so that a target can check what is particular to its format.
template <class ParseFn, class PrintFn>
auto check_round_trip(std::string_view text, const bt::Vocabulary& vocabulary, ParseFn parse, PrintFn print) {
  RoundTrip<decltype(parse(text, vocabulary))> r{parse(text, vocabulary), {}, {}};
  if (!r.parsed.ok()) {
    require(r.parsed.tree.empty(), "a failed parse returns an empty tree");
    return r;
  }
  require(r.parsed.tree.structure_error().empty(), "parsed tree is structurally valid");
  require(static_cast<std::size_t>(r.parsed.tree.depth()) <= bt::kMaxTreeDepth, "depth within the import limit");
  export_all_formats(r.parsed.tree, vocabulary);
  r.printed = print(r.parsed.tree, vocabulary);
  r.reparsed = parse(r.printed, vocabulary);
  require(r.reparsed.ok(), "the printed tree parses again");
  require(r.reparsed.tree == r.parsed.tree, "the round trip gives the same tree");
  return r;
}

}  // namespace btforge::fuzz
