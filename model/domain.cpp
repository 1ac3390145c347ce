#include "model/domain.hpp"

#include "bt/genome.hpp"
#include "bt/vocabulary.hpp"
#include "model/literal_syntax.hpp"
#include "model/names.hpp"
#include "model/yaml_location.hpp"
#include "model/yaml_section.hpp"
#include "io/input_file.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <sstream>
#include <tuple>
#include <unordered_map>
#include <unordered_set>
#include <utility>

namespace btforge::model {

// ---------------------------------------------------------------------------------------------
// Domain queries
// ---------------------------------------------------------------------------------------------

std::optional<ObjectId> Domain::find_object(const std::string& n) const {
  for (std::size_t i = 0; i < objects.size(); ++i)
    if (objects[i].name == n) return static_cast<ObjectId>(i);
  return std::nullopt;
}

std::optional<TypeId> Domain::find_type(const std::string& n) const {
  for (std::size_t i = 0; i < types.size(); ++i)
    if (types[i].name == n) return static_cast<TypeId>(i);
  return std::nullopt;
}

std::optional<PredicateId> Domain::find_predicate(const std::string& n) const {
  for (std::size_t i = 0; i < predicates.size(); ++i)
    if (predicates[i].name == n) return static_cast<PredicateId>(i);
  return std::nullopt;
}

std::optional<int> Domain::find_action(const std::string& n) const {
  for (std::size_t i = 0; i < actions.size(); ++i)
    if (actions[i].name == n) return static_cast<int>(i);
  return std::nullopt;
}

bool Domain::is_of_type(ObjectId object, TypeId type) const {
  if (type < 0 || static_cast<std::size_t>(type) >= types.size()) return false;
  const auto& objs = types[static_cast<std::size_t>(type)].objects;
  return std::find(objs.begin(), objs.end(), object) != objs.end();
}

std::string Domain::atom_name(const Atom& atom) const {
  std::string out = atom.negated ? std::string(1, bt::kNegationPrefix) : std::string();
  if (atom.predicate >= 0 && static_cast<std::size_t>(atom.predicate) < predicates.size())
    out += predicates[static_cast<std::size_t>(atom.predicate)].name;
  else
    out += "?";
  if (atom.args.empty()) return out;
  out += '(';
  for (std::size_t i = 0; i < atom.args.size(); ++i) {
    if (i) out += ',';
    const ObjectId o = atom.args[i];
    if (o >= 0 && static_cast<std::size_t>(o) < objects.size())
      out += objects[static_cast<std::size_t>(o)].name;
    else
      out += '?';
  }
  out += ')';
  return out;
}

// ---------------------------------------------------------------------------------------------
// Loader
// ---------------------------------------------------------------------------------------------

namespace {

const std::vector<std::string>& known_sections() {
  static const std::vector<std::string> names = {"domain",  "types", "predicates",         "actions",
                                                 "init",    "goal",  "disturbances",       "cost",
                                                 "physics", "ga",    "distinct_parameters"};
  return names;
}
const std::vector<std::string>& required_sections() {
  static const std::vector<std::string> names = {"domain", "types", "predicates", "actions", "init", "goal"};
  return names;
}
const std::vector<std::string>& action_keys() {
  static const std::vector<std::string> names = {"params", "pre", "add", "del", "duration", "distinct"};
  return names;
}
const std::vector<std::string>& disturbance_keys() {
  static const std::vector<std::string> names = {"drop_probability", "knock_probability", "action_failure_probability"};
  return names;
}
const std::vector<std::string>& cost_keys() {
  static const std::vector<std::string> names = {"per_millimetre", "per_node", "per_unmet_goal",
                                                 "failure",        "timeout",  "per_tick"};
  return names;
}

std::string kind_name(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Scalar: return "a scalar '" + n.Scalar() + "'";
    case YAML::NodeType::Null: return "nothing";
    default: return "an undefined node";
  }
}

std::string join(const std::vector<std::string>& parts, const std::string& sep) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (i) out += sep;
    out += parts[i];
  }
  return out;
}

class Loader {
 public:
  Loader(const std::string& text, const std::string& file) : text_(text), file_(file) {}

  LoadResult run() {
    domain_.file = file_;
    try {
      parse();
    } catch (const YAML::Exception& e) {
      // Defensive: every yaml-cpp access above is guarded, but a throw must never escape.
      error(SourceLoc{file_, e.mark.line >= 0 ? e.mark.line + 1 : 0, e.mark.column >= 0 ? e.mark.column + 1 : 0},
            std::string("cannot read the domain: ") + e.msg);
    } catch (const std::exception& e) {
      error(SourceLoc{file_, 0, 0}, std::string("cannot read the domain: ") + e.what());
    }
    std::stable_sort(diags_.begin(), diags_.end(), [](const Diagnostic& a, const Diagnostic& b) {
      return std::tie(a.loc.line, a.loc.column) < std::tie(b.loc.line, b.loc.column);
    });
    LoadResult result;
    if (!has_errors(diags_)) result.domain = std::move(domain_);
    result.diagnostics = std::move(diags_);
    return result;
  }

 private:
  // ----- diagnostics and locations ----------------------------------------------------------
  void error(SourceLoc loc, std::string msg) {
    diags_.push_back(Diagnostic{Severity::Error, std::move(loc), std::move(msg)});
  }
  void warning(SourceLoc loc, std::string msg) {
    diags_.push_back(Diagnostic{Severity::Warning, std::move(loc), std::move(msg)});
  }
  SourceLoc loc_of(const YAML::Node& n) const { return location_of(n, file_); }
  // Where a scalar's text starts, past an opening quote when the source shows one.
  Fragment fragment_of(const YAML::Node& n) const {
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
  SourceLoc loc_in(const Fragment& f, std::size_t offset) const { return location_in(f, offset, file_); }

  // ----- top level --------------------------------------------------------------------------
  void parse() {
    YAML::Node root;
    try {
      root = YAML::Load(text_);
    } catch (const YAML::ParserException& e) {
      error(SourceLoc{file_, e.mark.line >= 0 ? e.mark.line + 1 : 1, e.mark.column >= 0 ? e.mark.column + 1 : 1},
            "YAML syntax error: " + e.msg);
      return;
    }
    if (root.IsNull() || !root.IsDefined()) {
      error(SourceLoc{file_, 1, 1}, "empty domain file; expected the sections " + join(required_sections(), ", "));
      return;
    }
    if (!root.IsMap()) {
      error(loc_of(root), "a domain file must be a map of sections (domain, types, ...), not " + kind_name(root));
      return;
    }
    root_loc_ = loc_of(root);

    // Which known sections the file names, so a typo is only taken for a section it lacks.
    std::unordered_set<std::string> present;
    for (auto it = root.begin(); it != root.end(); ++it)
      if (it->first.IsScalar()) present.insert(it->first.Scalar());

    for (auto it = root.begin(); it != root.end(); ++it) {
      const YAML::Node key = it->first;
      if (!key.IsScalar()) {
        error(loc_of(key), "a section name must be a plain name, not " + kind_name(key));
        continue;
      }
      std::string name = key.Scalar();
      const auto& known = known_sections();
      if (std::find(known.begin(), known.end(), name) == known.end()) {
        const std::string best = closest_name(name, known);
        if (best.empty()) {
          error(loc_of(key), "unknown section '" + name + "' (known sections: " + join(known, ", ") + ")");
          continue;
        }
        error(loc_of(key), "unknown section '" + name + "'" + suggestion(best));
        if (present.count(best)) continue;
        // Read it as the section it was meant to be: its content still gets checked, and the
        // typo does not also surface as "missing section" and a cascade of unknown names.
        present.insert(best);
        name = best;
      }
      if (sections_.count(name)) {
        error(loc_of(key), "duplicate section '" + name + "'");
        continue;
      }
      sections_.emplace(name, std::make_pair(key, it->second));
    }
    for (const auto& req : required_sections())
      if (!sections_.count(req)) error(root_loc_, "missing required section '" + req + "'");

    // Without a usable types or predicates section every name that refers to them would be
    // "unknown": report the section once and keep quiet about the cascade.
    types_usable_ = section("types") && (section("types")->second.IsMap() || section("types")->second.IsNull());
    predicates_usable_ =
        section("predicates") && (section("predicates")->second.IsMap() || section("predicates")->second.IsNull());
    if (auto s = section("domain")) parse_name(s->first, s->second);
    if (auto s = section("types")) parse_types(s->first, s->second);
    build_membership();
    if (auto s = section("predicates")) parse_predicates(s->first, s->second);
    if (auto s = section("distinct_parameters")) {
      bool b = true;
      if (!parse_bool(s->second, b))
        error(value_loc(s->first, s->second),
              "distinct_parameters must be true (every action's parameters bind different objects, the " +
                  std::string("default) or false (they may coincide unless an action says distinct: true)"));
      else
        distinct_default_ = b;
    }
    // Action names first, so a literal can tell "that is an action" from "unknown".
    if (auto s = section("actions")) collect_action_names(s->second);
    if (auto s = section("actions")) parse_actions(s->first, s->second);
    if (auto s = section("init")) parse_ground_list(s->first, s->second, "init", domain_.init);
    if (auto s = section("goal")) parse_ground_list(s->first, s->second, "goal", domain_.goal);
    if (auto s = section("disturbances")) parse_disturbances(s->first, s->second);
    if (auto s = section("cost")) parse_cost(s->first, s->second);
    if (auto s = section("physics")) domain_.physics = Section(s->second);
    if (auto s = section("ga")) domain_.ga = Section(s->second);
    warn_unused_predicates();
  }

  const std::pair<YAML::Node, YAML::Node>* section(const std::string& name) const {
    auto it = sections_.find(name);
    return it == sections_.end() ? nullptr : &it->second;
  }

  // The location for a problem with a section or key's value: the value itself, or the key
  // when the value is empty (yaml-cpp marks an empty value at the start of the next line).
  SourceLoc value_loc(const YAML::Node& key, const YAML::Node& value) const {
    return value.IsNull() ? loc_of(key) : loc_of(value);
  }

  void parse_name(const YAML::Node& key, const YAML::Node& value) {
    if (!value.IsScalar() || value.Scalar().empty()) {
      error(value_loc(key, value), "'domain' must be the domain's name, not " + kind_name(value));
      return;
    }
    domain_.name = value.Scalar();
  }

  // ----- types ------------------------------------------------------------------------------
  struct Member {
    bool is_type = false;
    int id = 0;
    SourceLoc loc;
  };

  void parse_types(const YAML::Node& key, const YAML::Node& value) {
    if (value.IsNull()) return;
    if (!value.IsMap()) {
      error(value_loc(key, value), "'types' must be a map from type name to its objects, not " + kind_name(value));
      return;
    }
    std::vector<YAML::Node> bodies;
    for (auto it = value.begin(); it != value.end(); ++it) {
      const YAML::Node k = it->first;
      if (!k.IsScalar()) {
        error(loc_of(k), "a type name must be a plain name, not " + kind_name(k));
        continue;
      }
      const std::string& name = k.Scalar();
      if (!check_identifier(name, loc_of(k), "type")) continue;
      if (type_ids_.count(name)) {
        error(loc_of(k), "duplicate type '" + name + "'");
        continue;
      }
      type_ids_.emplace(name, static_cast<TypeId>(domain_.types.size()));
      domain_.types.push_back(Type{name, {}, loc_of(k)});
      bodies.push_back(it->second);
    }
    members_.assign(domain_.types.size(), {});
    for (std::size_t t = 0; t < bodies.size(); ++t) {
      const YAML::Node& body = bodies[t];
      const std::string& tname = domain_.types[t].name;
      if (body.IsNull()) {
        warning(domain_.types[t].loc, "type '" + tname + "' has no objects");
        continue;
      }
      if (!body.IsSequence()) {
        error(loc_of(body),
              "type '" + tname + "' must list its objects and member types, e.g. [a, b], not " + kind_name(body));
        continue;
      }
      std::unordered_set<std::string> seen;
      for (const auto& item : body) {
        if (!item.IsScalar()) {
          error(value_loc(body, item),
                "an entry of type '" + tname + "' must be an object or type name, not " + kind_name(item));
          continue;
        }
        const std::string& name = item.Scalar();
        const SourceLoc loc = loc_of(item);
        if (!check_identifier(name, loc, "object")) continue;
        if (!seen.insert(name).second) {
          error(loc, "'" + name + "' is listed twice in type '" + tname + "'");
          continue;
        }
        auto ti = type_ids_.find(name);
        if (ti != type_ids_.end()) {
          members_[t].push_back(Member{true, ti->second, loc});
          continue;
        }
        auto oi = object_ids_.find(name);
        ObjectId oid;
        if (oi == object_ids_.end()) {
          oid = static_cast<ObjectId>(domain_.objects.size());
          object_ids_.emplace(name, oid);
          domain_.objects.push_back(Object{name, loc});
        } else {
          oid = oi->second;
        }
        members_[t].push_back(Member{false, oid, loc});
      }
      if (body.size() == 0) warning(domain_.types[t].loc, "type '" + tname + "' has no objects");
    }
    flatten_types();
  }

  // Unions are flattened depth-first in file order; a type reached again while it is being
  // flattened closes a cycle.
  void flatten_types() {
    const std::size_t n = domain_.types.size();
    std::vector<int> state(n, 0);  // 0 new, 1 on the stack, 2 done
    std::vector<int> stack;
    std::function<void(std::size_t)> visit = [&](std::size_t t) {
      state[t] = 1;
      stack.push_back(static_cast<int>(t));
      std::vector<ObjectId> flat;
      std::vector<char> in_flat(domain_.objects.size(), 0);
      auto add = [&](ObjectId o) {
        if (!in_flat[static_cast<std::size_t>(o)]) {
          in_flat[static_cast<std::size_t>(o)] = 1;
          flat.push_back(o);
        }
      };
      for (const Member& m : members_[t]) {
        if (!m.is_type) {
          add(m.id);
          continue;
        }
        const auto sub = static_cast<std::size_t>(m.id);
        if (state[sub] == 1) {
          std::string path;
          auto from = std::find(stack.begin(), stack.end(), m.id);
          for (auto it = from; it != stack.end(); ++it)
            path += domain_.types[static_cast<std::size_t>(*it)].name + " -> ";
          path += domain_.types[sub].name;
          error(m.loc, "type '" + domain_.types[sub].name + "' is part of a cycle: " + path);
          continue;
        }
        if (state[sub] == 0) visit(sub);
        for (ObjectId o : domain_.types[sub].objects) add(o);
      }
      domain_.types[t].objects = std::move(flat);
      stack.pop_back();
      state[t] = 2;
    };
    for (std::size_t t = 0; t < n; ++t)
      if (state[t] == 0) visit(t);
  }

  void build_membership() {
    member_of_.assign(domain_.types.size(), std::vector<char>(domain_.objects.size(), 0));
    for (std::size_t t = 0; t < domain_.types.size(); ++t)
      for (ObjectId o : domain_.types[t].objects) member_of_[t][static_cast<std::size_t>(o)] = 1;
  }
  bool member(ObjectId o, TypeId t) const {
    return t >= 0 && o >= 0 && member_of_[static_cast<std::size_t>(t)][static_cast<std::size_t>(o)];
  }
  // Every object of `sub` is also of `super`.
  bool subtype(TypeId sub, TypeId super) const {
    if (sub == super) return true;
    for (ObjectId o : domain_.types[static_cast<std::size_t>(sub)].objects)
      if (!member(o, super)) return false;
    return true;
  }

  bool check_identifier(const std::string& name, const SourceLoc& loc, const char* what) {
    if (is_identifier(name)) return true;
    error(loc, std::string("invalid ") + what + " name '" + name +
                   "': names are letters, digits, '_' and '-', starting with a letter or '_'");
    return false;
  }

  // A type reference by name; -1 (after an error) when unknown.
  TypeId resolve_type(const YAML::Node& node, const YAML::Node& holder) {
    if (!node.IsScalar()) {
      error(value_loc(holder, node), "expected a type name, not " + kind_name(node));
      return -1;
    }
    const std::string& name = node.Scalar();
    auto it = type_ids_.find(name);
    if (it != type_ids_.end()) return it->second;
    if (object_ids_.count(name)) {
      error(loc_of(node), "'" + name + "' is an object, not a type");
      return -1;
    }
    if (!types_usable_) return -1;
    std::vector<std::string> names;
    for (const auto& t : domain_.types) names.push_back(t.name);
    error(loc_of(node), "unknown type '" + name + "'" + suggestion(closest_name(name, names)));
    return -1;
  }

  // ----- predicates -------------------------------------------------------------------------
  void parse_predicates(const YAML::Node& key, const YAML::Node& value) {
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
      if (bt::is_reserved_genome_word(name)) {
        error(loc,
              "'" + name + "' is reserved by the genome syntax (s, f, p, pN, sm, fm) and " + "cannot name a predicate");
        continue;
      }
      if (predicate_ids_.count(name)) {
        error(loc, "duplicate predicate '" + name + "'");
        continue;
      }
      Predicate p{name, {}, loc};
      if (!body.IsNull()) {
        if (!body.IsSequence()) {
          error(loc_of(body), "predicate '" + name + "' must list its parameter types, e.g. [block, support], not " +
                                  kind_name(body));
        } else {
          for (const auto& t : body) p.params.push_back(resolve_type(t, body));
        }
      }
      predicate_ids_.emplace(name, static_cast<PredicateId>(domain_.predicates.size()));
      domain_.predicates.push_back(std::move(p));
    }
    predicate_used_.assign(domain_.predicates.size(), 0);
  }

  void warn_unused_predicates() {
    for (std::size_t i = 0; i < domain_.predicates.size(); ++i)
      if (!predicate_used_[i])
        warning(domain_.predicates[i].loc,
                "predicate '" + domain_.predicates[i].name + "' is never used by any action, init or goal");
  }

  // ----- literals ---------------------------------------------------------------------------
  // A YAML list of literals. In a flow list `[on(x, s)]` YAML splits at the comma inside the
  // parentheses ("on(x" and "s)"), so an entry whose parentheses are still open is joined with
  // the entries that follow it until they close.
  std::vector<std::vector<Fragment>> literal_groups(const YAML::Node& key, const YAML::Node& list,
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
        error(value_loc(list, item),
              "an entry of " + what + " must be a literal such as " + "on(a, b), not " + kind_name(item));
        open = false;
        depth = 0;
        continue;
      }
      const std::string& tag = item.Tag();
      if (tag.size() > 1 && tag[0] == '!' && tag != "!!str") {
        // `- !locked(d)`: YAML takes a leading '!' for a tag, and the literal would vanish.
        error(loc_of(item), "YAML reads '" + tag + "' as a tag, not a literal; write a negated " + "literal as 'not " +
                                tag.substr(1) + "' (or quote it: \"" + tag + "\")");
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

  std::optional<ParsedLiteral> parse_literal(const std::vector<Fragment>& frags, const std::string& what) {
    return model::parse_literal(frags, what, file_, diags_);
  }

  // The predicate a literal names, after checking it exists and the arity matches.
  std::optional<PredicateId> resolve_head(const ParsedLiteral& lit) {
    auto it = predicate_ids_.find(lit.head);
    if (it == predicate_ids_.end()) {
      if (!predicates_usable_) return std::nullopt;
      if (action_names_.count(lit.head)) {
        error(lit.head_loc, "'" + lit.head + "' is an action, not a predicate");
      } else {
        std::vector<std::string> names;
        for (const auto& p : domain_.predicates) names.push_back(p.name);
        error(lit.head_loc, "unknown predicate '" + lit.head + "'" + suggestion(closest_name(lit.head, names)));
      }
      return std::nullopt;
    }
    const PredicateId pid = it->second;
    predicate_used_[static_cast<std::size_t>(pid)] = 1;
    const Predicate& p = domain_.predicates[static_cast<std::size_t>(pid)];
    if (lit.args.size() != p.params.size()) {
      const std::string msg = "wrong arity: '" + p.name + "' takes " + std::to_string(p.params.size()) + " argument" +
                              (p.params.size() == 1 ? "" : "s") + ", got " + std::to_string(lit.args.size());
      // Too many: the first extra argument is the offending token; too few: the name.
      if (lit.args.size() > p.params.size())
        error(lit.arg_locs[p.params.size()], msg);
      else
        error(lit.head_loc, msg);
      return std::nullopt;
    }
    return pid;
  }

  std::string type_name(TypeId t) const {
    return t >= 0 ? domain_.types[static_cast<std::size_t>(t)].name : std::string("?");
  }

  // ----- actions ----------------------------------------------------------------------------
  void collect_action_names(const YAML::Node& value) {
    if (!value.IsMap()) return;
    for (auto it = value.begin(); it != value.end(); ++it)
      if (it->first.IsScalar()) action_names_.insert(it->first.Scalar());
  }

  void parse_actions(const YAML::Node& key, const YAML::Node& value) {
    if (value.IsNull()) return;
    if (!value.IsMap()) {
      error(value_loc(key, value),
            "'actions' must be a map from action name to its params, pre, add and del, not " + kind_name(value));
      return;
    }
    std::unordered_set<std::string> seen;
    for (auto it = value.begin(); it != value.end(); ++it) {
      const YAML::Node k = it->first;
      if (!k.IsScalar()) {
        error(loc_of(k), "an action name must be a plain name, not " + kind_name(k));
        continue;
      }
      const std::string& name = k.Scalar();
      const SourceLoc loc = loc_of(k);
      bool name_ok = check_identifier(name, loc, "action");
      if (name_ok && bt::is_reserved_genome_word(name)) {
        error(loc,
              "'" + name + "' is reserved by the genome syntax (s, f, p, pN, sm, fm) and " + "cannot name an action");
        name_ok = false;
      }
      if (name_ok && predicate_ids_.count(name)) {
        error(loc, "'" + name + "' names both a predicate and an action; leaf names must say " + "which they are");
        name_ok = false;
      }
      if (name_ok && !seen.insert(name).second) {
        error(loc, "duplicate action '" + name + "'");
        name_ok = false;
      }
      ActionTemplate a = parse_action_body(name, k, it->second);
      a.name = name;
      a.loc = loc;
      if (name_ok) domain_.actions.push_back(std::move(a));
    }
  }

  ActionTemplate parse_action_body(const std::string& name, const YAML::Node& key, const YAML::Node& body) {
    ActionTemplate a;
    param_locs_.clear();
    if (body.IsNull()) {
      warning(loc_of(key), "action '" + name + "' has no params, pre, add or del");
      return a;
    }
    if (!body.IsMap()) {
      error(loc_of(body),
            "action '" + name + "' must be a map with params, pre, add, del (and duration), not " + kind_name(body));
      return a;
    }
    std::map<std::string, std::pair<YAML::Node, YAML::Node>> parts;
    for (auto it = body.begin(); it != body.end(); ++it) {
      const YAML::Node k = it->first;
      if (!k.IsScalar()) {
        error(loc_of(k), "a key of action '" + name + "' must be a plain name, not " + kind_name(k));
        continue;
      }
      const std::string& part = k.Scalar();
      const auto& keys = action_keys();
      if (std::find(keys.begin(), keys.end(), part) == keys.end()) {
        const std::string best = closest_name(part, keys);
        error(loc_of(k), "unknown key '" + part + "' in action '" + name + "'" +
                             (best.empty() ? " (expected params, pre, add, del, duration)" : suggestion(best)));
        continue;
      }
      if (parts.count(part)) {
        error(loc_of(k), "duplicate key '" + part + "' in action '" + name + "'");
        continue;
      }
      parts.emplace(part, std::make_pair(k, it->second));
    }
    if (auto p = parts.find("params"); p != parts.end()) parse_params(name, p->second, a);
    std::vector<char> used(a.param_names.size(), 0);
    for (const char* part : {"pre", "add", "del"}) {
      auto p = parts.find(part);
      if (p == parts.end()) continue;
      auto& out = part[0] == 'p' ? a.pre : part[0] == 'a' ? a.add : a.del;
      const std::string what = std::string("'") + part + "' of action '" + name + "'";
      for (const auto& group : literal_groups(p->second.first, p->second.second, what)) {
        auto lit = parse_literal(group, what);
        if (!lit) continue;
        if (part[0] != 'p' && (lit->negated || lit->kind != ParsedLiteral::Atom)) {
          error(lit->negated ? loc_in(group.front(), 0) : lit->head_loc,
                "'" + lit->text + "' cannot be an effect: " + what + " lists atoms" +
                    (lit->negated ? "; to make an atom false, list it in del" : ""));
          continue;
        }
        if (lit->kind != ParsedLiteral::Atom) {
          if (auto c = resolve_constraint(*lit, a, name, used)) a.constraints.push_back(*c);
          continue;
        }
        auto tmpl = resolve_template_literal(*lit, a, name, used);
        if (tmpl) out.push_back(std::move(*tmpl));
      }
    }
    for (std::size_t i = 0; i < a.param_names.size(); ++i)
      if (!used[i])
        warning(param_locs_[i], "parameter '" + a.param_names[i] + "' of action '" + name + "' is never used");
    if (auto p = parts.find("distinct"); p != parts.end()) {
      const YAML::Node& v = p->second.second;
      bool b = true;
      if (!parse_bool(v, b))
        error(value_loc(p->second.first, v),
              "distinct of action '" + name + "' must be true (parameters bind different objects) or " +
                  "false (they may coincide), not " + (v.IsScalar() ? "'" + v.Scalar() + "'" : kind_name(v)));
      else
        a.distinct_params = b;
    } else {
      a.distinct_params = distinct_default_;
    }
    if (auto p = parts.find("duration"); p != parts.end()) {
      const YAML::Node& v = p->second.second;
      long ticks = 0;
      if (!parse_ticks(v, ticks)) {
        error(value_loc(p->second.first, v), "duration of action '" + name +
                                                 "' must be a whole number of ticks >= 1, not " +
                                                 (v.IsScalar() ? "'" + v.Scalar() + "'" : kind_name(v)));
      } else {
        a.duration_ticks = static_cast<int>(ticks);
      }
    }
    return a;
  }

  static bool parse_bool(const YAML::Node& v, bool& out) {
    if (!v.IsScalar()) return false;
    const std::string& s = v.Scalar();
    if (s == "true")
      out = true;
    else if (s == "false")
      out = false;
    else
      return false;
    return true;
  }

  // A term of a constraint: a parameter or an object.
  std::optional<Term> resolve_term(const std::string& name, const SourceLoc& loc, const ActionTemplate& a,
                                   const std::string& action, std::vector<char>& used) {
    auto pi = std::find(a.param_names.begin(), a.param_names.end(), name);
    if (pi != a.param_names.end()) {
      used[static_cast<std::size_t>(pi - a.param_names.begin())] = 1;
      return Term{true, static_cast<int>(pi - a.param_names.begin())};
    }
    auto oi = object_ids_.find(name);
    if (oi != object_ids_.end()) return Term{false, oi->second};
    std::vector<std::string> names = a.param_names;
    for (const auto& o : domain_.objects) names.push_back(o.name);
    error(loc, "unknown parameter or object '" + name + "' in action '" + action + "'" +
                   suggestion(closest_name(name, names)));
    return std::nullopt;
  }

  std::optional<TermConstraint> resolve_constraint(const ParsedLiteral& lit, const ActionTemplate& a,
                                                   const std::string& action, std::vector<char>& used) {
    const auto l = resolve_term(lit.head, lit.head_loc, a, action, used);
    const auto r = resolve_term(lit.args[0], lit.arg_locs[0], a, action, used);
    if (!l || !r) return std::nullopt;
    return TermConstraint{*l, *r, lit.kind == ParsedLiteral::Equal, lit.head_loc};
  }

  static bool parse_ticks(const YAML::Node& v, long& out) {
    if (!v.IsScalar()) return false;
    const std::string& s = v.Scalar();
    if (s.empty() || s.size() > 9) return false;
    if (!std::all_of(s.begin(), s.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }))
      return false;
    out = std::stol(s);
    return out >= 1;
  }

  void parse_params(const std::string& action, const std::pair<YAML::Node, YAML::Node>& kv, ActionTemplate& a) {
    param_locs_.clear();
    const YAML::Node& params = kv.second;
    if (params.IsNull()) return;
    if (!params.IsMap()) {
      error(loc_of(params), "params of action '" + action +
                                "' must map parameter names to types, e.g. {x: block}, not " + kind_name(params));
      return;
    }
    for (auto it = params.begin(); it != params.end(); ++it) {
      const YAML::Node k = it->first;
      if (!k.IsScalar()) {
        error(loc_of(k), "a parameter name must be a plain name, not " + kind_name(k));
        continue;
      }
      const std::string& pname = k.Scalar();
      const SourceLoc loc = loc_of(k);
      if (!check_identifier(pname, loc, "parameter")) continue;
      if (std::find(a.param_names.begin(), a.param_names.end(), pname) != a.param_names.end()) {
        error(loc, "duplicate parameter '" + pname + "' in action '" + action + "'");
        continue;
      }
      const TypeId t = resolve_type(it->second, k);
      a.param_names.push_back(pname);
      a.param_types.push_back(t);
      param_locs_.push_back(loc);
      all_param_names_.insert(pname);
    }
  }

  std::optional<LiteralTemplate> resolve_template_literal(const ParsedLiteral& lit, const ActionTemplate& a,
                                                          const std::string& action, std::vector<char>& used) {
    // A parameter named in a literal counts as used even when the literal has an error, so an
    // error does not also surface as an "unused parameter" warning.
    for (const auto& arg : lit.args) {
      auto pi = std::find(a.param_names.begin(), a.param_names.end(), arg);
      if (pi != a.param_names.end()) used[static_cast<std::size_t>(pi - a.param_names.begin())] = 1;
    }
    const auto pid = resolve_head(lit);
    if (!pid) return std::nullopt;
    const Predicate& p = domain_.predicates[static_cast<std::size_t>(*pid)];
    LiteralTemplate out;
    out.predicate = *pid;
    out.loc = lit.head_loc;
    out.negated = lit.negated;
    bool ok = true;
    for (std::size_t i = 0; i < lit.args.size(); ++i) {
      const std::string& arg = lit.args[i];
      const SourceLoc& loc = lit.arg_locs[i];
      const TypeId slot = p.params[i];
      auto pi = std::find(a.param_names.begin(), a.param_names.end(), arg);
      if (pi != a.param_names.end()) {
        const auto index = static_cast<std::size_t>(pi - a.param_names.begin());
        used[index] = 1;
        const TypeId pt = a.param_types[index];
        if (pt >= 0 && slot >= 0 && !subtype(pt, slot)) {
          error(loc, "type mismatch: parameter '" + arg + "' is a '" + type_name(pt) + "' but " + "argument " +
                         std::to_string(i + 1) + " of '" + p.name + "' must be a '" + type_name(slot) + "'");
          ok = false;
        }
        out.args.push_back(Term{true, static_cast<int>(index)});
        continue;
      }
      auto oi = object_ids_.find(arg);
      if (oi != object_ids_.end()) {
        if (slot >= 0 && !member(oi->second, slot)) {
          error(loc, "type mismatch: object '" + arg + "' is not a '" + type_name(slot) + "' (argument " +
                         std::to_string(i + 1) + " of '" + p.name + "')");
          ok = false;
        }
        out.args.push_back(Term{false, oi->second});
        continue;
      }
      ok = false;
      if (!types_usable_) continue;
      if (type_ids_.count(arg)) {
        error(loc,
              "'" + arg + "' is a type; declare a parameter of that type in params of " + "action '" + action + "'");
        continue;
      }
      std::vector<std::string> names = a.param_names;
      for (const auto& o : domain_.objects) names.push_back(o.name);
      error(loc, "unknown parameter or object '" + arg + "' in action '" + action + "'" +
                     suggestion(closest_name(arg, names)));
    }
    if (!ok) return std::nullopt;
    return out;
  }

  // ----- init and goal ----------------------------------------------------------------------
  void parse_ground_list(const YAML::Node& key, const YAML::Node& value, const std::string& what,
                         std::vector<Atom>& out) {
    std::vector<std::string> object_names;
    for (const auto& o : domain_.objects) object_names.push_back(o.name);
    for (const auto& group : literal_groups(key, value, "'" + what + "'")) {
      auto lit = parse_literal(group, "'" + what + "'");
      if (!lit) continue;
      if (lit->kind != ParsedLiteral::Atom) {
        error(lit->head_loc, "'" + lit->text + "' compares objects; (in)equalities belong in an action's pre");
        continue;
      }
      if (lit->negated && what == "init") {
        error(loc_in(group.front(), 0),
              "'" + lit->text + "' in init: init lists the atoms that hold; " + "every other atom is false already");
        continue;
      }
      const auto pid = resolve_head(*lit);
      if (!pid) continue;
      const Predicate& p = domain_.predicates[static_cast<std::size_t>(*pid)];
      Atom atom;
      atom.predicate = *pid;
      atom.loc = lit->head_loc;
      atom.negated = lit->negated;
      bool ok = true;
      for (std::size_t i = 0; i < lit->args.size(); ++i) {
        const std::string& arg = lit->args[i];
        const SourceLoc& loc = lit->arg_locs[i];
        auto oi = object_ids_.find(arg);
        if (oi == object_ids_.end()) {
          ok = false;
          if (!types_usable_) continue;
          if (all_param_names_.count(arg))
            error(loc, what + " literal '" + lit->text + "' is not ground: '" + arg +
                           "' is a parameter name, not an object");
          else if (type_ids_.count(arg))
            error(loc, what + " literal '" + lit->text + "' is not ground: '" + arg + "' is a type, not an object");
          else
            error(loc, "unknown object '" + arg + "' in " + what + suggestion(closest_name(arg, object_names)));
          continue;
        }
        const TypeId slot = p.params[i];
        if (slot >= 0 && !member(oi->second, slot)) {
          error(loc, "type mismatch: object '" + arg + "' is not a '" + type_name(slot) + "' (argument " +
                         std::to_string(i + 1) + " of '" + p.name + "')");
          ok = false;
          continue;
        }
        atom.args.push_back(oi->second);
      }
      if (!ok) continue;
      if (std::find(out.begin(), out.end(), atom) != out.end()) {
        warning(atom.loc, "'" + lit->text + "' is listed twice in " + what);
        continue;
      }
      out.push_back(std::move(atom));
    }
  }

  // ----- numbers ----------------------------------------------------------------------------
  static bool parse_number(const YAML::Node& v, double& out) {
    if (!v.IsScalar()) return false;
    const std::string& s = v.Scalar();
    if (s.empty() || std::isspace(static_cast<unsigned char>(s[0]))) return false;
    char* end = nullptr;
    out = std::strtod(s.c_str(), &end);
    return end == s.c_str() + s.size() && std::isfinite(out);
  }

  template <class Assign>
  void parse_number_map(const YAML::Node& key, const YAML::Node& value, const std::string& section,
                        const std::vector<std::string>& keys, bool probability, Assign assign) {
    if (value.IsNull()) return;
    if (!value.IsMap()) {
      error(value_loc(key, value),
            "'" + section + "' must be a map of " + join(keys, ", ") + ", not " + kind_name(value));
      return;
    }
    std::unordered_set<std::string> seen;
    for (auto it = value.begin(); it != value.end(); ++it) {
      const YAML::Node k = it->first;
      const YAML::Node v = it->second;
      if (!k.IsScalar()) {
        error(loc_of(k), "a key of '" + section + "' must be a plain name, not " + kind_name(k));
        continue;
      }
      const std::string& name = k.Scalar();
      if (std::find(keys.begin(), keys.end(), name) == keys.end()) {
        const std::string best = closest_name(name, keys);
        error(loc_of(k), "unknown key '" + name + "' in '" + section + "'" +
                             (best.empty() ? " (expected " + join(keys, ", ") + ")" : suggestion(best)));
        continue;
      }
      if (!seen.insert(name).second) {
        error(loc_of(k), "duplicate key '" + name + "' in '" + section + "'");
        continue;
      }
      double x = 0;
      const std::string shown = v.IsScalar() ? "'" + v.Scalar() + "'" : kind_name(v);
      if (!parse_number(v, x)) {
        error(value_loc(k, v), name + " must be a number, not " + shown);
        continue;
      }
      if (probability && (x < 0.0 || x > 1.0)) {
        error(loc_of(v), name + " is a probability and must lie in [0, 1], not " + shown);
        continue;
      }
      if (!probability && x < 0.0) {
        error(loc_of(v), name + " is a cost weight and must not be negative, not " + shown);
        continue;
      }
      assign(name, x);
    }
  }

  void parse_disturbances(const YAML::Node& key, const YAML::Node& value) {
    Disturbances& d = domain_.disturbances;
    parse_number_map(key, value, "disturbances", disturbance_keys(), true, [&d](const std::string& k, double x) {
      if (k == "drop_probability")
        d.drop_probability = x;
      else if (k == "knock_probability")
        d.knock_probability = x;
      else
        d.action_failure_probability = x;
    });
  }

  void parse_cost(const YAML::Node& key, const YAML::Node& value) {
    CostWeights& c = domain_.cost;
    parse_number_map(key, value, "cost", cost_keys(), false, [&c](const std::string& k, double x) {
      if (k == "per_millimetre")
        c.per_millimetre = x;
      else if (k == "per_node")
        c.per_node = x;
      else if (k == "per_unmet_goal")
        c.per_unmet_goal = x;
      else if (k == "failure")
        c.failure = x;
      else if (k == "timeout")
        c.timeout = x;
      else
        c.per_tick = x;
    });
  }

  const std::string& text_;
  std::string file_;
  Domain domain_;
  std::vector<Diagnostic> diags_;
  SourceLoc root_loc_;
  bool types_usable_ = true;
  bool predicates_usable_ = true;
  std::map<std::string, std::pair<YAML::Node, YAML::Node>> sections_;
  std::unordered_map<std::string, TypeId> type_ids_;
  std::unordered_map<std::string, ObjectId> object_ids_;
  std::unordered_map<std::string, PredicateId> predicate_ids_;
  std::unordered_set<std::string> action_names_;
  std::unordered_set<std::string> all_param_names_;
  std::vector<std::vector<Member>> members_;
  std::vector<std::vector<char>> member_of_;  // [type][object]
  std::vector<char> predicate_used_;
  std::vector<SourceLoc> param_locs_;  // of the action being parsed
  bool distinct_default_ = true;       // distinct_parameters
};

}  // namespace

LoadResult load_domain_text(const std::string& text, const std::string& file) { return Loader(text, file).run(); }

std::optional<std::string> read_source_file(const std::string& path, const std::string& what,
                                            std::vector<Diagnostic>& diagnostics) {
  // Capped (a device or a huge file is an error, not gigabytes), directories named as such.
  std::string text;
  if (std::string e = io::read_input_file(path, text); !e.empty()) {
    diagnostics.push_back(Diagnostic{Severity::Error, SourceLoc{path, 0, 0}, "cannot read " + what + " file: " + e});
    return std::nullopt;
  }
  return text;
}

LoadResult load_domain_file(const std::string& path) {
  LoadResult r;
  const std::optional<std::string> read = read_source_file(path, "domain", r.diagnostics);
  if (!read) return r;
  const std::string& text = *read;
  // A second YAML document would be ignored silently: name it instead.
  if (text.find("\n---") != std::string::npos || text.find("\n...") != std::string::npos) {
    try {
      const std::vector<YAML::Node> documents = YAML::LoadAll(text);
      if (documents.size() > 1) {
        const YAML::Mark m = documents[1].Mark();
        r.diagnostics.push_back(
            Diagnostic{Severity::Error, SourceLoc{path, m.line >= 0 ? m.line + 1 : 0, m.column >= 0 ? m.column + 1 : 0},
                       "a domain file holds one YAML document; this is document 2"});
        return r;
      }
    } catch (const YAML::Exception&) {
      // the loader reports the syntax error with its location
    }
  }
  return load_domain_text(text, path);
}

}  // namespace btforge::model
