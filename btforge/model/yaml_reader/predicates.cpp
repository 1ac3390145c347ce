// `predicates:` of a YAML domain (btforge/model/yaml_reader/reader.hpp): names and parameter types, the
// predicate a literal names (checked for existence and arity, wherever the literal is), and the
// warning for a predicate nothing uses.
#include "btforge/model/yaml_reader/reader.hpp"

#include "btforge/bt/genome.hpp"
#include "btforge/bt/tree_parse.hpp"
#include "btforge/model/names.hpp"
#include "btforge/model/yaml_reader/shapes.hpp"

namespace btforge::model::yaml_reader {

void Reader::parse_predicates(const YAML::Node& key, const YAML::Node& value) {
  if (value.IsNull()) return;
  if (!value.IsMap()) {
    error(value_loc(key, value),
          "'predicates' must be a map from predicate name to its parameter types, not " + kind_name(value));
    return;
  }
  for (auto it = value.begin(); it != value.end(); ++it) {
    const YAML::Node k = it->first;
    const YAML::Node body = it->second;
    if (!k.IsScalar()) {
      error(loc_of(k), "a predicate name must be a plain name, not " + kind_name(k));
      continue;
    }
    const std::string& name = k.Scalar();
    const SourceLoc loc = loc_of(k);
    if (!check_identifier(name, loc, "predicate")) continue;
    // Declared all the same (the load fails anyway), so its uses raise no "unknown predicate".
    if (bt::is_reserved_genome_word(name))
      error(loc, bt::shown_token(name) + " is reserved by the genome syntax (s, f, p, pN, sm, fm) and " +
                     "cannot name a predicate");
    if (predicate_ids_.count(name)) {
      error(loc, "duplicate predicate " + bt::shown_token(name));
      continue;
    }
    Predicate p{name, {}, loc};
    if (!body.IsNull()) {
      if (!body.IsSequence()) {
        error(loc_of(body), "predicate " + bt::shown_token(name) +
                                " must list its parameter types, e.g. [block, support], not " + kind_name(body));
      } else {
        for (const auto& t : body) p.params.push_back(resolve_type(t, body));
      }
    }
    predicate_ids_.emplace(name, static_cast<PredicateId>(domain_.predicates.size()));
    domain_.predicates.push_back(std::move(p));
  }
  predicate_used_.assign(domain_.predicates.size(), 0);
}

void Reader::warn_unused_predicates() {
  for (Diagnostic& d : unused_predicate_warnings(domain_.predicates, predicate_used_))
    warning(d.loc, std::move(d.message));
}

// The predicate a literal names, after checking it exists and the arity matches.
std::optional<PredicateId> Reader::resolve_head(const ParsedLiteral& lit) {
  auto it = predicate_ids_.find(lit.head);
  if (it == predicate_ids_.end()) {
    if (!predicates_usable_) return std::nullopt;
    if (action_names_.count(lit.head)) {
      error(lit.head_loc, bt::shown_token(lit.head) + " is an action, not a predicate");
    } else {
      std::vector<std::string> names;
      for (const auto& p : domain_.predicates) names.push_back(p.name);
      error(lit.head_loc, "unknown predicate " + bt::shown_token(lit.head) + suggestion(closest_name(lit.head, names)));
    }
    return std::nullopt;
  }
  const PredicateId pid = it->second;
  predicate_used_[bt::to_index(pid)] = 1;
  const Predicate& p = domain_.predicate(pid);
  if (lit.args.size() != p.params.size()) {
    const std::string msg = "wrong arity: " + bt::shown_token(p.name) + " takes " + std::to_string(p.params.size()) +
                            " argument" + (p.params.size() == 1 ? "" : "s") + ", got " +
                            std::to_string(lit.args.size());
    // Too many: the first extra argument is the offending token; too few: the name.
    if (lit.args.size() > p.params.size())
      error(lit.arg_locs[p.params.size()], msg);
    else
      error(lit.head_loc, msg);
    return std::nullopt;
  }
  return pid;
}

}  // namespace btforge::model::yaml_reader
