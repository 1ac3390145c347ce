#include "model/pddl_reader.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <set>
#include <unordered_map>

#include "bt/genome.hpp"
#include "model/names.hpp"
#include "model/pddl_lexer.hpp"

namespace btforge::model {
namespace {

using pddl::SExpr;

// Requirements btforge reads, and the ones it refuses with the feature's name.
const std::set<std::string>& supported_requirements() {
  static const std::set<std::string> r = {":strips", ":typing", ":negative-preconditions", ":equality"};
  return r;
}
const std::map<std::string, std::string>& unsupported_requirements() {
  static const std::map<std::string, std::string> r = {
      {":conditional-effects", "conditional effects"},
      {":numeric-fluents", "numeric fluents"},
      {":fluents", "numeric fluents"},
      {":object-fluents", "object fluents"},
      {":durative-actions", "durative actions"},
      {":duration-inequalities", "durative actions"},
      {":continuous-effects", "continuous effects"},
      {":derived-predicates", "derived predicates"},
      {":disjunctive-preconditions", "disjunctive preconditions"},
      {":existential-preconditions", "existential preconditions"},
      {":universal-preconditions", "universal preconditions"},
      {":quantified-preconditions", "quantified preconditions"},
      {":adl", "ADL"},
      {":action-costs", "action costs"},
      {":timed-initial-literals", "timed initial literals"},
      {":preferences", "preferences"},
      {":constraints", "state trajectory constraints"},
  };
  return r;
}

std::string unsupported(const std::string& feature, const std::string& requirement) {
  return feature + " (" + requirement + ") are not supported; btforge reads STRIPS with :typing, " +
         ":negative-preconditions and :equality";
}
std::string unsupported_singular(const std::string& feature, const std::string& requirement) {
  return feature + " (" + requirement + ") is not supported; btforge reads STRIPS with :typing, " +
         ":negative-preconditions and :equality";
}

// A name with the type it was declared with, from a typed list "a b - t c - (either u v)".
struct Typed {
  std::string name;
  SourceLoc loc;
  std::vector<std::string> type;  // empty: object; one name; or the members of an either
  SourceLoc type_loc;
};

class PddlReader {
 public:
  LoadResult run(const std::string& domain_text, const std::string& domain_file, const std::string& problem_text,
                 const std::string& problem_file) {
    domain_.file = domain_file;
    domain_.problem_file = problem_file;
    SExpr d, p;
    if (pddl::parse_sexpr(domain_text, domain_file, d, diags_)) read_domain(d);
    if (!has_errors(diags_) && pddl::parse_sexpr(problem_text, problem_file, p, diags_)) read_problem(p);
    if (!has_errors(diags_)) finish_types();
    LoadResult result;
    if (!has_errors(diags_)) result.domain = std::move(domain_);
    result.diagnostics = std::move(diags_);
    return result;
  }

 private:
  // ----- diagnostics ------------------------------------------------------------------------
  void error(const SourceLoc& loc, std::string msg) {
    diags_.push_back(Diagnostic{Severity::Error, loc, std::move(msg)});
  }
  void warning(const SourceLoc& loc, std::string msg) {
    diags_.push_back(Diagnostic{Severity::Warning, loc, std::move(msg)});
  }
  static std::string shown(const SExpr& e) { return e.is_list ? "a list" : "'" + e.atom + "'"; }

  bool check_name(const SExpr& e, const char* what) {
    if (e.is_list) {
      error(e.loc, std::string("expected a ") + what + " name, found a list");
      return false;
    }
    if (!is_identifier(e.atom)) {
      error(e.loc, std::string("invalid ") + what + " name '" + e.atom +
                       "': names are letters, digits, '_' and '-', starting with a letter");
      return false;
    }
    return true;
  }

  // "(define (KIND NAME) ...)": the name, or "" after an error.
  std::string read_header(const SExpr& root, const char* kind) {
    if (!root.has_head("define")) {
      error(root.loc, std::string("expected (define (") + kind + " NAME) ...)");
      return "";
    }
    if (root.items.size() < 2 || !root.items[1].has_head(kind) || root.items[1].items.size() != 2) {
      const SourceLoc& at = root.items.size() < 2 ? root.loc : root.items[1].loc;
      if (root.items.size() >= 2 && root.items[1].has_head(kind == std::string("domain") ? "problem" : "domain"))
        error(at, std::string("expected a ") + kind + " file here, found a " +
                      (kind == std::string("domain") ? "problem" : "domain") +
                      " (btforge takes the domain file first, then the problem file)");
      else
        error(at, std::string("expected (") + kind + " NAME) after define");
      return "";
    }
    const SExpr& name = root.items[1].items[1];
    if (!check_name(name, kind)) return "";
    return name.atom;
  }

  // ----- typed lists ------------------------------------------------------------------------
  std::vector<Typed> typed_list(const SExpr& list, std::size_t from, const char* what, bool variables) {
    std::vector<Typed> out;
    std::size_t pending = 0;  // entries of `out` still waiting for a type
    for (std::size_t i = from; i < list.items.size(); ++i) {
      const SExpr& e = list.items[i];
      if (e.is_atom("-")) {
        if (i + 1 >= list.items.size()) {
          error(e.loc, std::string("'-' without a type after it in the ") + what);
          return out;
        }
        const SExpr& t = list.items[++i];
        std::vector<std::string> type;
        if (t.has_head("either")) {
          for (std::size_t k = 1; k < t.items.size(); ++k)
            if (check_name(t.items[k], "type")) type.push_back(t.items[k].atom);
          if (type.empty()) error(t.loc, "(either) names no type");
        } else if (check_name(t, "type")) {
          type.push_back(t.atom);
        }
        if (pending == 0) error(e.loc, std::string("'-' with no name before it in the ") + what);
        for (std::size_t k = out.size() - pending; k < out.size(); ++k) {
          out[k].type = type;
          out[k].type_loc = t.loc;
        }
        pending = 0;
        continue;
      }
      if (e.is_list) {
        error(e.loc, std::string("expected a name in the ") + what + ", found a list");
        continue;
      }
      std::string name = e.atom;
      if (variables) {
        if (name.size() < 2 || name[0] != '?') {
          error(e.loc, "expected a variable (?name) in the " + std::string(what) + ", found '" + name + "'");
          continue;
        }
        name = name.substr(1);
        if (!is_identifier(name)) {
          error(e.loc, "invalid variable name '" + e.atom + "'");
          continue;
        }
      } else if (!check_name(e, what)) {
        continue;
      }
      out.push_back(Typed{name, e.loc, {}, e.loc});
      ++pending;
    }
    return out;
  }

  // ----- types ------------------------------------------------------------------------------
  TypeId declare_type(const std::string& name, const SourceLoc& loc) {
    auto it = type_ids_.find(name);
    if (it != type_ids_.end()) return it->second;
    const auto id = static_cast<TypeId>(domain_.types.size());
    type_ids_.emplace(name, id);
    domain_.types.push_back(Type{name, {}, loc});
    parents_.emplace_back();
    either_of_.emplace_back();
    return id;
  }

  void read_types(const SExpr& section) {
    for (const Typed& t : typed_list(section, 1, ":types", false)) {
      if (t.name == "object") {
        if (!t.type.empty()) error(t.loc, "the type 'object' is the root and has no parent type");
        continue;
      }
      if (declared_types_.count(t.name)) {
        error(t.loc, "duplicate type '" + t.name + "'");
        continue;
      }
      declared_types_.insert(t.name);
      const TypeId id = declare_type(t.name, t.loc);
      if (t.type.size() > 1) {
        error(t.type_loc, "a type's parent must be one type, not (either ...)");
        continue;
      }
      const std::string parent = t.type.empty() ? "object" : t.type[0];
      const TypeId pid = declare_type(parent, t.type_loc);
      parents_[static_cast<std::size_t>(id)].push_back(pid);
    }
    // A type that is its own ancestor has no objects of its own to give: report the cycle.
    for (std::size_t t = 0; t < domain_.types.size(); ++t) {
      std::set<TypeId> seen;
      TypeId cur = static_cast<TypeId>(t);
      while (!parents_[static_cast<std::size_t>(cur)].empty()) {
        cur = parents_[static_cast<std::size_t>(cur)][0];
        if (cur == static_cast<TypeId>(t)) {
          error(domain_.types[t].loc, "type '" + domain_.types[t].name + "' is its own ancestor");
          parents_[t].clear();
          break;
        }
        if (!seen.insert(cur).second) break;
      }
    }
  }

  // The type a declaration names; either types get a union type of their own. -1 when unknown.
  TypeId resolve_type(const std::vector<std::string>& names, const SourceLoc& loc) {
    if (names.empty()) return object_type_;
    std::vector<TypeId> ids;
    for (const std::string& n : names) {
      auto it = type_ids_.find(n);
      if (it == type_ids_.end()) {
        std::vector<std::string> known;
        for (const auto& t : domain_.types) known.push_back(t.name);
        error(loc, "unknown type '" + n + "'" + suggestion(closest_name(n, known)));
        return -1;
      }
      ids.push_back(it->second);
    }
    if (ids.size() == 1) return ids[0];
    std::string name = "either";
    for (const std::string& n : names) name += "-" + n;
    const bool fresh = !type_ids_.count(name);
    const TypeId id = declare_type(name, loc);
    if (fresh) either_of_[static_cast<std::size_t>(id)] = ids;
    return id;
  }

  // Whether every object of type `sub` is also of type `super`.
  bool subtype(TypeId sub, TypeId super) const {
    if (sub < 0 || super < 0 || sub == super || super == object_type_) return true;
    const auto& members = either_of_[static_cast<std::size_t>(sub)];
    if (!members.empty())
      return std::all_of(members.begin(), members.end(), [&](TypeId m) { return subtype(m, super); });
    const auto& options = either_of_[static_cast<std::size_t>(super)];
    if (!options.empty()) return std::any_of(options.begin(), options.end(), [&](TypeId o) { return subtype(sub, o); });
    for (TypeId p : parents_[static_cast<std::size_t>(sub)])
      if (subtype(p, super)) return true;
    return false;
  }

  std::string type_name(TypeId t) const { return t >= 0 ? domain_.types[static_cast<std::size_t>(t)].name : "?"; }

  // Objects get their types' (and the ancestors') memberships once every object is known.
  void finish_types() {
    for (std::size_t o = 0; o < domain_.objects.size(); ++o)
      for (std::size_t t = 0; t < domain_.types.size(); ++t)
        if (subtype(object_type_of_[o], static_cast<TypeId>(t)))
          domain_.types[t].objects.push_back(static_cast<ObjectId>(o));
  }

  void declare_objects(const std::vector<Typed>& list, const char* what) {
    for (const Typed& t : list) {
      if (object_ids_.count(t.name)) {
        const SourceLoc& first = domain_.objects[static_cast<std::size_t>(object_ids_[t.name])].loc;
        error(t.loc, std::string(what) + " '" + t.name + "' is already declared at " + first.file + ":" +
                         std::to_string(first.line) + ":" + std::to_string(first.column));
        continue;
      }
      if (type_ids_.count(t.name)) {
        error(t.loc, std::string(what) + " '" + t.name + "' has the name of a type");
        continue;
      }
      const TypeId type = resolve_type(t.type, t.type_loc);
      if (type < 0) continue;
      object_ids_.emplace(t.name, static_cast<ObjectId>(domain_.objects.size()));
      domain_.objects.push_back(Object{t.name, t.loc});
      object_type_of_.push_back(type);
    }
  }

  // ----- domain -----------------------------------------------------------------------------
  void read_requirements(const SExpr& section) {
    for (std::size_t i = 1; i < section.items.size(); ++i) {
      const SExpr& r = section.items[i];
      if (r.is_list) {
        error(r.loc, "expected a requirement such as :strips, found a list");
        continue;
      }
      if (supported_requirements().count(r.atom)) continue;
      auto it = unsupported_requirements().find(r.atom);
      if (it != unsupported_requirements().end()) {
        error(r.loc, r.atom == ":adl" ? unsupported_singular(it->second, r.atom) : unsupported(it->second, r.atom));
        continue;
      }
      std::vector<std::string> known(supported_requirements().begin(), supported_requirements().end());
      for (const auto& u : unsupported_requirements()) known.push_back(u.first);
      error(r.loc, "unknown requirement '" + r.atom + "'" + suggestion(closest_name(r.atom, known)));
    }
  }

  void read_domain(const SExpr& root) {
    domain_.name = read_header(root, "domain");
    if (domain_.name.empty()) return;
    object_type_ = declare_type("object", root.loc);
    bool seen_actions = false;
    std::set<std::string> seen_sections;
    for (std::size_t i = 2; i < root.items.size(); ++i) {
      const SExpr& s = root.items[i];
      const std::string head = s.head();
      if (!s.is_list || head.empty() || head[0] != ':') {
        error(s.loc, "expected a section such as (:predicates ...) or (:action ...), found " + shown(s));
        continue;
      }
      if (head != ":action" && !seen_sections.insert(head).second) {
        error(s.items[0].loc, "duplicate section " + head);
        continue;
      }
      const bool declares =
          head == ":requirements" || head == ":types" || head == ":constants" || head == ":predicates";
      if (declares && seen_actions) {
        error(s.items[0].loc, head + " must come before the actions");
        continue;
      }
      if (head == ":requirements") {
        read_requirements(s);
      } else if (head == ":types") {
        read_types(s);
      } else if (head == ":constants") {
        declare_objects(typed_list(s, 1, ":constants", false), "constant");
      } else if (head == ":predicates") {
        read_predicates(s);
      } else if (head == ":action") {
        seen_actions = true;
        read_action(s);
      } else if (head == ":functions") {
        error(s.items[0].loc, unsupported("numeric fluents", ":numeric-fluents"));
      } else if (head == ":durative-action") {
        seen_actions = true;
        error(s.items[0].loc, unsupported("durative actions", ":durative-actions"));
      } else if (head == ":derived") {
        error(s.items[0].loc, unsupported("derived predicates", ":derived-predicates"));
      } else if (head == ":constraints") {
        error(s.items[0].loc, unsupported("state trajectory constraints", ":constraints"));
      } else {
        error(s.items[0].loc,
              "unknown domain section " + head + " (expected :requirements, :types, :constants, :predicates, :action)");
      }
    }
  }

  void read_predicates(const SExpr& section) {
    for (std::size_t i = 1; i < section.items.size(); ++i) {
      const SExpr& p = section.items[i];
      if (!p.is_list || p.items.empty() || p.items[0].is_list) {
        error(p.loc, "expected a predicate such as (on ?x ?y), found " + shown(p));
        continue;
      }
      const SExpr& name = p.items[0];
      if (!check_name(name, "predicate")) continue;
      if (bt::is_reserved_genome_word(name.atom)) {
        error(name.loc, "'" + name.atom + "' is reserved by the genome syntax (s, f, p, pN, sm, fm) " +
                            "and cannot name a predicate");
        continue;
      }
      if (predicate_ids_.count(name.atom)) {
        error(name.loc, "duplicate predicate '" + name.atom + "'");
        continue;
      }
      Predicate pred{name.atom, {}, name.loc};
      for (const Typed& v : typed_list(p, 1, "predicate's parameters", true))
        pred.params.push_back(resolve_type(v.type, v.type_loc));
      if (std::find(pred.params.begin(), pred.params.end(), -1) != pred.params.end()) continue;
      predicate_ids_.emplace(name.atom, static_cast<PredicateId>(domain_.predicates.size()));
      domain_.predicates.push_back(std::move(pred));
    }
  }

  // ----- actions ----------------------------------------------------------------------------
  struct Scope {
    const ActionTemplate* action = nullptr;  // null in the problem (no variables)
    const char* where = "";                  // "precondition", "effect", "goal"
  };

  std::optional<Term> resolve_term(const SExpr& e, const Scope& scope) {
    if (e.is_list) {
      if (scope.action == nullptr || e.items.empty())
        error(e.loc, "expected an object name, found a list");
      else
        error(e.loc, unsupported("functions as arguments", ":object-fluents"));
      return std::nullopt;
    }
    if (!e.atom.empty() && e.atom[0] == '?') {
      if (scope.action == nullptr) {
        error(e.loc, "variable '" + e.atom + "' in the " + scope.where +
                         ": quantified goals (:existential-preconditions) are not supported");
        return std::nullopt;
      }
      const auto& names = scope.action->param_names;
      const std::string v = e.atom.substr(1);
      auto it = std::find(names.begin(), names.end(), v);
      if (it == names.end()) {
        std::vector<std::string> known;
        for (const auto& n : names) known.push_back("?" + n);
        error(e.loc, "unknown variable '" + e.atom + "' in action '" + scope.action->name + "'" +
                         suggestion(closest_name(e.atom, known)));
        return std::nullopt;
      }
      return Term{true, static_cast<int>(it - names.begin())};
    }
    auto it = object_ids_.find(e.atom);
    if (it == object_ids_.end()) {
      std::vector<std::string> known;
      for (const auto& o : domain_.objects) known.push_back(o.name);
      error(e.loc, std::string("unknown ") + (scope.action ? "constant" : "object") + " '" + e.atom + "'" +
                       suggestion(closest_name(e.atom, known)));
      return std::nullopt;
    }
    return Term{false, it->second};
  }

  TypeId term_type(const Term& t, const Scope& scope) const {
    if (t.is_param) return scope.action->param_types[static_cast<std::size_t>(t.index)];
    return object_type_of_[static_cast<std::size_t>(t.index)];
  }

  // (pred t1 ... tn) as a literal template; nullopt after an error.
  std::optional<LiteralTemplate> read_atom(const SExpr& e, const Scope& scope) {
    const SExpr& head = e.items[0];
    auto it = predicate_ids_.find(head.atom);
    if (it == predicate_ids_.end()) {
      std::vector<std::string> known;
      for (const auto& p : domain_.predicates) known.push_back(p.name);
      error(head.loc, "unknown predicate '" + head.atom + "'" + suggestion(closest_name(head.atom, known)));
      return std::nullopt;
    }
    const Predicate& p = domain_.predicates[static_cast<std::size_t>(it->second)];
    const std::size_t n = e.items.size() - 1;
    if (n != p.params.size()) {
      error(n > p.params.size() ? e.items[p.params.size() + 1].loc : head.loc,
            "wrong arity: '" + p.name + "' takes " + std::to_string(p.params.size()) + " argument" +
                (p.params.size() == 1 ? "" : "s") + ", got " + std::to_string(n));
      return std::nullopt;
    }
    LiteralTemplate lit;
    lit.predicate = it->second;
    lit.loc = head.loc;
    bool ok = true;
    for (std::size_t i = 0; i < n; ++i) {
      const auto term = resolve_term(e.items[i + 1], scope);
      if (!term) {
        ok = false;
        continue;
      }
      const TypeId have = term_type(*term, scope);
      if (!subtype(have, p.params[i])) {
        error(e.items[i + 1].loc, "type mismatch: '" + e.items[i + 1].atom + "' is a '" + type_name(have) +
                                      "' but argument " + std::to_string(i + 1) + " of '" + p.name + "' must be a '" +
                                      type_name(p.params[i]) + "'");
        ok = false;
        continue;
      }
      lit.args.push_back(*term);
    }
    if (!ok) return std::nullopt;
    return lit;
  }

  // Refuses a construct outside STRIPS by name; true when `e` was one.
  bool refuse_construct(const SExpr& e, const std::string& head, bool effect, bool goal) {
    const SourceLoc& at = e.items[0].loc;
    if (head == "or" || head == "imply") {
      error(at, goal ? unsupported("disjunctive goals", ":disjunctive-preconditions")
                     : unsupported("disjunctive preconditions", ":disjunctive-preconditions"));
    } else if (head == "exists") {
      error(at, unsupported("existential preconditions", ":existential-preconditions"));
    } else if (head == "forall") {
      error(at, effect ? unsupported("universally quantified effects", ":conditional-effects")
                       : unsupported("universal preconditions", ":universal-preconditions"));
    } else if (head == "when") {
      error(at, unsupported("conditional effects", ":conditional-effects"));
    } else if (head == "<" || head == ">" || head == "<=" || head == ">=") {
      error(at, unsupported("numeric fluents", ":numeric-fluents"));
    } else if (head == "increase" || head == "decrease" || head == "assign" || head == "scale-up" ||
               head == "scale-down") {
      const bool cost = e.items.size() >= 2 && e.items[1].has_head("total-cost");
      error(at,
            cost ? unsupported("action costs", ":action-costs") : unsupported("numeric fluents", ":numeric-fluents"));
    } else if (head == "preference") {
      error(at, unsupported("preferences", ":preferences"));
    } else if (head == "at" && e.items.size() == 3 && !e.items[1].is_list &&
               std::isdigit(static_cast<unsigned char>(e.items[1].atom[0])) && !predicate_ids_.count("at")) {
      error(at, unsupported("timed initial literals", ":timed-initial-literals"));
    } else {
      return false;
    }
    return true;
  }

  // A term equality "(= a b)" as a constraint; only inside actions.
  void read_equality(const SExpr& e, bool equal, const Scope& scope, ActionTemplate* action) {
    if (e.items.size() != 3) {
      error(e.items[0].loc, "'=' takes two arguments, got " + std::to_string(e.items.size() - 1));
      return;
    }
    if (e.items[1].is_list || e.items[2].is_list) {
      error(e.items[0].loc, unsupported("numeric fluents", ":numeric-fluents"));
      return;
    }
    if (action == nullptr) {
      error(e.items[0].loc, std::string("equality in the ") + scope.where +
                                " is not supported (it is only meaningful between action parameters)");
      return;
    }
    const auto l = resolve_term(e.items[1], scope), r = resolve_term(e.items[2], scope);
    if (!l || !r) return;
    action->constraints.push_back(TermConstraint{*l, *r, equal, e.items[0].loc});
  }

  // The list inside (not LIST); null after an error.
  const SExpr* not_operand(const SExpr& e) {
    if (e.items.size() != 2 || !e.items[1].is_list || e.items[1].items.empty()) {
      error(e.items[0].loc, "'not' takes one literal, e.g. (not (locked ?d))");
      return nullptr;
    }
    return &e.items[1];
  }

  // A conjunction of literals (preconditions and goals); `action` is null in the goal.
  void read_condition(const SExpr& e, const Scope& scope, ActionTemplate* action, std::vector<LiteralTemplate>& out) {
    if (!e.is_list) {
      error(e.loc,
            std::string("expected a condition in parentheses in the ") + scope.where + ", found '" + e.atom + "'");
      return;
    }
    if (e.items.empty()) return;  // "()": no condition
    const std::string head = e.head();
    if (head.empty()) {
      error(e.loc, std::string("expected a predicate or 'and' in the ") + scope.where);
      return;
    }
    const bool goal = action == nullptr;
    if (head == "and") {
      for (std::size_t i = 1; i < e.items.size(); ++i) read_condition(e.items[i], scope, action, out);
      return;
    }
    if (head == "not") {
      const SExpr* negated = not_operand(e);
      if (!negated) return;
      const SExpr& inner = *negated;
      const std::string ih = inner.head();
      if (ih == "=") return read_equality(inner, false, scope, action);
      if (ih == "and" || ih == "or" || ih == "not" || ih == "imply" || ih == "exists" || ih == "forall") {
        error(inner.items[0].loc, goal ? unsupported("disjunctive goals", ":disjunctive-preconditions")
                                       : unsupported("negated compound conditions", ":disjunctive-preconditions"));
        return;
      }
      if (refuse_construct(inner, ih, false, goal)) return;
      if (auto lit = read_atom(inner, scope)) {
        lit->negated = true;
        out.push_back(std::move(*lit));
      }
      return;
    }
    if (head == "=") return read_equality(e, true, scope, action);
    if (refuse_construct(e, head, false, goal)) return;
    if (auto lit = read_atom(e, scope)) out.push_back(std::move(*lit));
  }

  void read_effect(const SExpr& e, const Scope& scope, ActionTemplate& a) {
    if (!e.is_list) {
      error(e.loc, "expected an effect in parentheses, found '" + e.atom + "'");
      return;
    }
    if (e.items.empty()) return;
    const std::string head = e.head();
    if (head.empty()) {
      error(e.loc, "expected a predicate, 'not' or 'and' in the effect");
      return;
    }
    if (head == "and") {
      for (std::size_t i = 1; i < e.items.size(); ++i) read_effect(e.items[i], scope, a);
      return;
    }
    if (head == "not") {
      const SExpr* negated = not_operand(e);
      if (!negated) return;
      const SExpr& inner = *negated;
      if (refuse_construct(inner, inner.head(), true, false)) return;
      if (auto lit = read_atom(inner, scope)) a.del.push_back(std::move(*lit));
      return;
    }
    if (head == "=") {
      error(e.items[0].loc, unsupported("numeric fluents", ":numeric-fluents"));
      return;
    }
    if (refuse_construct(e, head, true, false)) return;
    if (auto lit = read_atom(e, scope)) a.add.push_back(std::move(*lit));
  }

  void read_action(const SExpr& s) {
    if (s.items.size() < 2 || !check_name(s.items[1], "action")) {
      if (s.items.size() < 2) error(s.loc, "(:action NAME ...) needs a name");
      return;
    }
    const SExpr& name = s.items[1];
    if (bt::is_reserved_genome_word(name.atom)) {
      error(name.loc, "'" + name.atom + "' is reserved by the genome syntax (s, f, p, pN, sm, fm) and " +
                          "cannot name an action");
      return;
    }
    if (predicate_ids_.count(name.atom)) {
      error(name.loc, "'" + name.atom + "' names both a predicate and an action; btforge's leaf names " +
                          "must say which they are");
      return;
    }
    if (!action_names_.insert(name.atom).second) {
      error(name.loc, "duplicate action '" + name.atom + "'");
      return;
    }
    ActionTemplate a;
    a.name = name.atom;
    a.loc = name.loc;
    a.distinct_params = false;  // PDDL: parameters may coincide unless (not (= ?x ?y))
    const SExpr* pre = nullptr;
    const SExpr* eff = nullptr;
    std::set<std::string> keys;
    for (std::size_t i = 2; i < s.items.size(); ++i) {
      const SExpr& k = s.items[i];
      if (k.is_list || k.atom.empty() || k.atom[0] != ':') {
        error(k.loc, "expected :parameters, :precondition or :effect in action '" + a.name + "', found " + shown(k));
        continue;
      }
      if (i + 1 >= s.items.size()) {
        error(k.loc, k.atom + " of action '" + a.name + "' has no value");
        break;
      }
      const SExpr& v = s.items[++i];
      if (!keys.insert(k.atom).second) {
        error(k.loc, "duplicate " + k.atom + " in action '" + a.name + "'");
        continue;
      }
      if (k.atom == ":parameters") {
        if (!v.is_list) {
          error(v.loc, ":parameters must be a list such as (?x - block), found '" + v.atom + "'");
          continue;
        }
        for (const Typed& p : typed_list(v, 0, "action's parameters", true)) {
          if (std::find(a.param_names.begin(), a.param_names.end(), p.name) != a.param_names.end()) {
            error(p.loc, "duplicate parameter '?" + p.name + "' in action '" + a.name + "'");
            continue;
          }
          a.param_names.push_back(p.name);
          a.param_types.push_back(resolve_type(p.type, p.type_loc));
        }
      } else if (k.atom == ":precondition") {
        pre = &v;
      } else if (k.atom == ":effect") {
        eff = &v;
      } else if (k.atom == ":duration") {
        error(k.loc, unsupported("durative actions", ":durative-actions"));
      } else {
        error(k.loc,
              "unknown key " + k.atom + " in action '" + a.name + "' (expected :parameters, :precondition, :effect)");
      }
    }
    if (std::find(a.param_types.begin(), a.param_types.end(), -1) != a.param_types.end()) return;
    const Scope scope{&a, "precondition"};
    if (pre) read_condition(*pre, scope, &a, a.pre);
    if (eff) read_effect(*eff, Scope{&a, "effect"}, a);
    domain_.actions.push_back(std::move(a));
  }

  // ----- problem ----------------------------------------------------------------------------
  void read_problem(const SExpr& root) {
    domain_.problem_name = read_header(root, "problem");
    if (domain_.problem_name.empty()) return;
    std::set<std::string> seen;
    const SExpr* init = nullptr;
    const SExpr* goal = nullptr;
    for (std::size_t i = 2; i < root.items.size(); ++i) {
      const SExpr& s = root.items[i];
      const std::string head = s.head();
      if (!s.is_list || head.empty() || head[0] != ':') {
        error(s.loc, "expected a section such as (:objects ...) or (:init ...), found " + shown(s));
        continue;
      }
      if (!seen.insert(head).second) {
        error(s.items[0].loc, "duplicate section " + head);
        continue;
      }
      if (head == ":domain") {
        if (s.items.size() != 2 || s.items[1].is_list)
          error(s.loc, "expected (:domain NAME)");
        else if (s.items[1].atom != domain_.name)
          warning(s.items[1].loc, "the problem is for domain '" + s.items[1].atom + "', the domain file defines '" +
                                      domain_.name + "'");
      } else if (head == ":requirements") {
        read_requirements(s);
      } else if (head == ":objects") {
        declare_objects(typed_list(s, 1, ":objects", false), "object");
      } else if (head == ":init") {
        init = &s;
      } else if (head == ":goal") {
        goal = &s;
      } else if (head == ":metric") {
        error(s.items[0].loc, unsupported("plan metrics (:metric) with action costs", ":action-costs"));
      } else if (head == ":constraints") {
        error(s.items[0].loc, unsupported("state trajectory constraints", ":constraints"));
      } else {
        error(s.items[0].loc, "unknown problem section " + head + " (expected :domain, :objects, :init, :goal)");
      }
    }
    if (!seen.count(":domain")) error(root.loc, "the problem has no (:domain NAME)");
    if (init) read_init(*init);
    if (!goal) {
      error(root.end, "the problem has no (:goal ...)");
    } else if (goal->items.size() != 2) {
      error(goal->loc, "(:goal ...) takes one condition, e.g. (:goal (and (on a b) (on b c)))");
    } else {
      std::vector<LiteralTemplate> lits;
      read_condition(goal->items[1], Scope{nullptr, "goal"}, nullptr, lits);
      for (const LiteralTemplate& l : lits) {
        Atom atom = ground_atom(l);
        if (std::find(domain_.goal.begin(), domain_.goal.end(), atom) != domain_.goal.end()) continue;
        domain_.goal.push_back(std::move(atom));
      }
    }
  }

  static Atom ground_atom(const LiteralTemplate& l) {
    Atom atom;
    atom.predicate = l.predicate;
    atom.loc = l.loc;
    atom.negated = l.negated;
    for (const Term& t : l.args) atom.args.push_back(t.index);
    return atom;
  }

  void read_init(const SExpr& s) {
    const Scope scope{nullptr, "init"};
    for (std::size_t i = 1; i < s.items.size(); ++i) {
      const SExpr& e = s.items[i];
      if (!e.is_list || e.items.empty() || e.head().empty()) {
        error(e.loc, "expected a ground atom such as (on a b) in :init, found " + shown(e));
        continue;
      }
      const std::string head = e.head();
      if (head == "=") {
        error(e.items[0].loc, unsupported("numeric fluents", ":numeric-fluents"));
        continue;
      }
      if (head == "not") {
        warning(e.items[0].loc, "(not ...) in :init says nothing: what :init does not list is false");
        continue;
      }
      if (head == "and" || refuse_construct(e, head, true, false)) {
        if (head == "and") error(e.items[0].loc, ":init lists atoms, without 'and'");
        continue;
      }
      auto lit = read_atom(e, scope);
      if (!lit) continue;
      Atom atom = ground_atom(*lit);
      if (std::find(domain_.init.begin(), domain_.init.end(), atom) != domain_.init.end()) {
        warning(atom.loc, "the atom is listed twice in :init");
        continue;
      }
      domain_.init.push_back(std::move(atom));
    }
  }

  Domain domain_;
  std::vector<Diagnostic> diags_;
  TypeId object_type_ = 0;
  std::unordered_map<std::string, TypeId> type_ids_;
  std::set<std::string> declared_types_;
  std::vector<std::vector<TypeId>> parents_;    // [TypeId] -> parent (at most one)
  std::vector<std::vector<TypeId>> either_of_;  // [TypeId] -> members of an either type
  std::unordered_map<std::string, ObjectId> object_ids_;
  std::vector<TypeId> object_type_of_;  // [ObjectId] -> declared type
  std::unordered_map<std::string, PredicateId> predicate_ids_;
  std::set<std::string> action_names_;
};

}  // namespace

LoadResult load_pddl_text(const std::string& domain_text, const std::string& domain_file,
                          const std::string& problem_text, const std::string& problem_file) {
  return PddlReader().run(domain_text, domain_file, problem_text, problem_file);
}

LoadResult load_pddl_files(const std::string& domain_path, const std::string& problem_path) {
  LoadResult r;
  const auto domain_text = read_source_file(domain_path, "domain", r.diagnostics);
  const auto problem_text = read_source_file(problem_path, "problem", r.diagnostics);
  if (!domain_text || !problem_text) return r;
  return load_pddl_text(*domain_text, domain_path, *problem_text, problem_path);
}

bool is_pddl_file(const std::string& path) {
  const std::string ext = ".pddl";
  if (path.size() >= ext.size()) {
    std::string tail = path.substr(path.size() - ext.size());
    std::transform(tail.begin(), tail.end(), tail.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (tail == ext) return true;
  }
  // Character by character and bounded: a getline on /dev/zero or a huge one-line file would read
  // for ever before the capped reader could refuse it.
  std::ifstream in(path, std::ios::binary);
  bool in_comment = false;
  char c = 0;
  for (int seen = 0; seen < 65536 && in.get(c); ++seen) {
    if (in_comment) {
      in_comment = c != '\n';
      continue;
    }
    if (c == ';') {
      in_comment = true;
      continue;
    }
    if (std::isspace(static_cast<unsigned char>(c))) continue;
    return c == '(';
  }
  return false;
}

}  // namespace btforge::model
