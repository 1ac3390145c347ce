// A YAML list of literals (pre, add, del, init, goal; btforge/model/yaml_reader/reader.hpp): the list's
// entries joined back into literal texts where YAML split them at commas, each with its source
// position, then handed to btforge/model/literal_syntax.hpp for the literal's own syntax.
#include "btforge/model/yaml_reader/reader.hpp"

#include "btforge/bt/tree_parse.hpp"
#include "btforge/model/yaml_reader/shapes.hpp"

namespace btforge::model::yaml_reader {

// Where a scalar's text starts, past an opening quote when the source shows one.
Fragment Reader::fragment_of(const YAML::Node& n) const {
  Fragment f;
  f.text = n.Scalar();
  const SourceLoc loc = loc_of(n);
  f.line = loc.line;
  f.column = loc.column;
  const YAML::Mark m = n.Mark();
  if (m.pos < 0 || f.text.find('\n') != std::string::npos) return f;
  const auto pos = static_cast<std::size_t>(m.pos);
  const std::size_t len = f.text.size();
  if (pos + len <= text_.size() && text_.compare(pos, len, f.text) == 0) {
    f.exact = true;
  } else if (pos < text_.size() && (text_[pos] == '"' || text_[pos] == '\'') && pos + 1 + len <= text_.size() &&
             text_.compare(pos + 1, len, f.text) == 0) {
    f.exact = true;
    f.column += 1;
  }
  return f;
}

// A YAML list of literals. In a flow list `[on(x, s)]` YAML splits at the comma inside the
// parentheses ("on(x" and "s)"), so an entry whose parentheses are still open is joined with
// the entries that follow it until they close.
std::vector<std::vector<Fragment>> Reader::literal_groups(const YAML::Node& key, const YAML::Node& list,
                                                          const std::string& what) {
  std::vector<std::vector<Fragment>> groups;
  if (list.IsNull()) return groups;
  if (!list.IsSequence()) {
    error(value_loc(key, list), what + " must be a list of literals, e.g. [on(a, b)], not " + kind_name(list));
    return groups;
  }
  const bool flow = list.Style() == YAML::EmitterStyle::Flow;
  int depth = 0;
  bool open = false;
  for (const auto& item : list) {
    if (!item.IsScalar()) {
      // A quantifier where YAML has none is refused by name, not as a map (docs/file-formats.md).
      const YAML::Node head = item.IsMap() && item.size() > 0 ? item.begin()->first : YAML::Node();
      const std::string q = head.IsScalar() ? head.Scalar() : "";
      if ((q == "forall" || q == "exists") && what == "'goal'")
        error(loc_of(head), "quantified goals are not supported in YAML goals ('" + q +
                                "' here); list the literals, or write the task in PDDL, whose goals have them");
      else if ((q == "forall" || q == "exists") && what.rfind("'if'", 0) == 0)
        error(loc_of(head), "'" + q +
                                "' is not supported in the 'if' of a conditional effect; the item's own forall: " +
                                "binds variables for all of it (a PDDL (when ...) condition has quantifiers)");
      else
        error(value_loc(list, item),
              "an entry of " + what + " must be a literal such as " + "on(a, b), not " + kind_name(item));
      open = false;
      depth = 0;
      continue;
    }
    const std::string& tag = item.Tag();
    if (tag.size() > 1 && tag[0] == '!' && tag != "!!str") {
      // `- !locked(d)`: YAML takes a leading '!' for a tag, and the literal would vanish.
      error(loc_of(item), "YAML reads " + bt::shown_token(tag) + " as a tag, not a literal; write a negated " +
                              "literal as 'not " + tag.substr(1) + "' (or quote it: \"" + tag + "\")");
      open = false;
      depth = 0;
      continue;
    }
    Fragment f = fragment_of(item);
    int d = 0;
    for (char c : f.text) d += c == '(' ? 1 : c == ')' ? -1 : 0;
    // A piece that opens parentheses of its own starts a new literal (arguments never nest),
    // so a forgotten ')' is reported on its own literal instead of swallowing the next one.
    const bool opens = f.text.find('(') != std::string::npos;
    if (open && flow && !opens) {
      groups.back().push_back(std::move(f));
      depth += d;
    } else {
      groups.push_back({std::move(f)});
      depth = d;
    }
    open = depth > 0;
  }
  return groups;
}

std::optional<ParsedLiteral> Reader::parse_literal(const std::vector<Fragment>& frags, const std::string& what) {
  return model::parse_literal(frags, what, file_, diags_);
}

}  // namespace btforge::model::yaml_reader
