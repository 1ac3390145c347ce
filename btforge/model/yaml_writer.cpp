#include "btforge/model/yaml_writer.hpp"

#include <algorithm>
#include <cctype>
#include <set>
#include <sstream>

#include "btforge/bt/genome.hpp"
#include "btforge/model/names.hpp"

namespace btforge::model {
namespace {

// Plain words YAML reads as something other than a string (null, booleans): quoted.
std::string name_text(const std::string& name) {
  std::string lower(name);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  static const char* const special[] = {"null", "true", "false", "yes", "no", "on", "off", "y", "n", "~"};
  for (const char* s : special)
    if (lower == s) return "\"" + name + "\"";
  return name;
}

// An action's terms as YAML names them: its parameters, then its hidden ones (an exists's
// variables), renamed where PDDL let one shadow a name before it (YAML refuses that).
struct ActionText {
  const Domain& d;
  std::vector<std::string> params;

  ActionText(const Domain& domain, const ActionTemplate& a) : d(domain), params(a.param_names) {
    std::set<std::string> taken(params.begin(), params.begin() + static_cast<std::ptrdiff_t>(a.shown_count()));
    for (std::size_t i = a.shown_count(); i < params.size(); ++i) {
      const std::string base = params[i];
      for (int k = 2; taken.count(params[i]); ++k) params[i] = base + "_" + std::to_string(k);
      taken.insert(params[i]);
    }
  }
  std::string term(const Term& t) const { return t.is_param ? params[bt::to_index(t.index)] : d.object(t.index).name; }
  std::string literal(const LiteralTemplate& l) const {
    std::string out = l.negated ? "not " : "";
    out += d.predicate(l.predicate).name;
    if (l.args.empty()) return out;
    out += '(';
    for (std::size_t i = 0; i < l.args.size(); ++i) out += (i ? ", " : "") + term(l.args[i]);
    return out + ')';
  }
  std::string constraint(const TermConstraint& c) const {
    return term(c.left) + (c.equal ? " == " : " != ") + term(c.right);
  }
};

std::string atom_text(const Domain& d, const Atom& atom) {
  std::string out = atom.negated ? "not " : "";
  out += d.predicate(atom.predicate).name;
  if (atom.args.empty()) return out;
  out += '(';
  for (std::size_t i = 0; i < atom.args.size(); ++i) out += (i ? ", " : "") + d.object(atom.args[i]).name;
  return out + ')';
}

// A block list, one literal per line (long inits stay readable and diffable).
void write_list(std::ostringstream& out, const std::string& indent, const std::vector<std::string>& items) {
  if (items.empty()) {
    out << " []\n";
    return;
  }
  out << '\n';
  for (const std::string& item : items) out << indent << "- " << item << '\n';
}

// "FILE:LINE:COL: " of a declaration, or nothing when it has no place.
std::string where(const SourceLoc& l) {
  if (l.file.empty()) return {};
  return l.file + ":" + std::to_string(l.line) + ":" + std::to_string(l.column) + ": ";
}

// The types' names as YAML writes them: a PDDL union "(either a b)" is no name YAML reads, so
// it becomes a_or_b (numbered while a type or object has that name); its objects are listed.
std::vector<std::string> yaml_type_names(const Domain& d) {
  std::set<std::string> taken;
  for (const Type& t : d.types) taken.insert(t.name);
  for (const Object& o : d.objects) taken.insert(o.name);
  std::vector<std::string> out;
  for (const Type& t : d.types) {
    if (!is_union_type_name(t.name)) {
      out.push_back(t.name);
      continue;
    }
    std::string joined;
    for (char c : t.name.substr(8, t.name.size() - 9))  // the members of "(either a b)"
      joined += c == ' ' ? std::string("_or_") : std::string(1, c);
    std::string name = joined;
    for (int k = 2; taken.count(name); ++k) name = joined + "_" + std::to_string(k);
    taken.insert(name);
    out.push_back(name);
  }
  return out;
}

}  // namespace

std::string yaml_unwritable(const Domain& d) {
  std::set<std::string> names;
  for (const ActionTemplate& a : d.actions) {
    // A goal formula's rules without variables are YAML's `goal: {or: [...]}` alternatives;
    // other rules (derived predicates) YAML has not, nor a disjunction (several actions of one
    // name, the variants of a disjunctive precondition).
    if (a.auxiliary) {
      if (!a.param_names.empty() || !a.constraints.empty())
        return where(a.loc) + "YAML cannot say this goal: an 'exists' in it needs variables, and YAML's goal " +
               "alternatives ({or: [[...], ...]}) list ground literals";
      continue;
    }
    if (a.axiom) return where(a.loc) + "YAML cannot say derived predicates ('" + a.name + "'): it has no rules";
    if (!names.insert(a.name).second) {
      const ActionTemplate& first = d.action(*d.find_action(a.name));
      const bool placed = !first.disjunction.empty() && !first.disjunction_loc.file.empty();
      return where(placed ? first.disjunction_loc : a.loc) + "YAML cannot say " +
             (first.disjunction.empty() ? std::string("a disjunctive precondition")
                                        : "the disjunctive precondition " + first.disjunction) +
             " of action '" + a.name + "' (it has no disjunction: write one action per case)";
    }
    // YAML's cost: is a number: writing 1 (or any one value) would plan another task.
    if (d.action_costs && a.cost.function >= 0)
      return where(a.cost.loc.file.empty() ? a.loc : a.cost.loc) + "action '" + a.name + "' costs " +
             d.function(a.cost.function).name +
             " of its terms, which YAML cannot say (its cost: is a constant): no YAML would plan the same task";
  }
  // YAML refuses these names (its literals are genome-like text); PDDL reads them (conditions
  // NAME.0, actions NAME.1: btforge/model/grounder/tables.cpp).
  for (const Predicate& p : d.predicates)
    if (bt::is_reserved_genome_word(p.name))
      return where(p.loc) + "predicate '" + p.name +
             "' is named like a genome control word, which YAML refuses: " + "rename it to convert";
  for (const ActionTemplate& a : d.actions)
    if (bt::is_reserved_genome_word(a.name))
      return where(a.loc) + "action '" + a.name +
             "' is named like a genome control word, which YAML refuses: " + "rename it to convert";
  // One name for an object and a type: YAML's types: section would read the object as the type.
  std::set<std::string> type_names;
  for (const Type& t : d.types) type_names.insert(t.name);
  for (const Object& o : d.objects)
    if (type_names.count(o.name))
      return where(o.loc) + "object '" + o.name + "' has the name of a type, which YAML cannot tell apart (its " +
             "types: section lists objects by name): rename one of them to convert";
  return {};
}

namespace {

// The derived atom a goal formula compiles into (the auxiliary rules' head), or -1.
PredicateId compiled_goal(const Domain& d) {
  for (const ActionTemplate& a : d.actions)
    if (a.auxiliary && !a.add.empty()) return a.add.front().predicate;
  return -1;
}

}  // namespace

std::string to_yaml(const Domain& d, const std::string& header) {
  std::ostringstream out;
  // Written as goal: {or: [...]}, which the reader compiles into the same atom and rules.
  const PredicateId goal_atom = compiled_goal(d);
  std::istringstream lines(header);
  for (std::string line; std::getline(lines, line);) out << "# " << line << '\n';
  out << "domain: " << name_text(d.name) << '\n';
  const bool all_distinct =
      std::all_of(d.actions.begin(), d.actions.end(), [](const ActionTemplate& a) { return a.distinct_params; });
  if (!all_distinct) out << "distinct_parameters: false\n";
  // A type without objects that nothing names (PDDL's implicit `object` of a task without
  // objects) is left out: in YAML it would only earn a "type has no objects" warning.
  std::vector<char> named(d.types.size(), 0);
  for (const Predicate& p : d.predicates)
    for (TypeId t : p.params) named[bt::to_index(t)] = 1;
  for (const ActionTemplate& a : d.actions)
    for (TypeId t : a.param_types) named[bt::to_index(t)] = 1;
  const std::vector<std::string> type_names = yaml_type_names(d);
  std::ostringstream types;
  for (std::size_t ti = 0; ti < d.types.size(); ++ti) {
    const Type& t = d.types[ti];
    if (t.objects.empty() && !named[ti]) continue;
    types << "  " << name_text(type_names[ti]) << ": [";
    for (std::size_t i = 0; i < t.objects.size(); ++i)
      types << (i ? ", " : "") << name_text(d.object(t.objects[i]).name);
    types << "]\n";
  }
  out << (types.str().empty() ? "types: {}\n" : "types:\n" + types.str());
  out << "predicates:\n";
  for (const Predicate& p : d.predicates) {
    if (goal_atom >= 0 && &p == &d.predicate(goal_atom)) continue;
    out << "  " << name_text(p.name) << ": [";
    for (std::size_t i = 0; i < p.params.size(); ++i)
      out << (i ? ", " : "") << name_text(type_names[bt::to_index(p.params[i])]);
    out << "]\n";
  }
  out << "actions:\n";
  for (const ActionTemplate& a : d.actions) {
    if (a.auxiliary) continue;
    out << "  " << name_text(a.name) << ":\n";
    // The hidden parameters are the exists item's variables (below).
    if (a.shown_count() > 0) {
      out << "    params: {";
      for (std::size_t i = 0; i < a.shown_count(); ++i)
        out << (i ? ", " : "") << name_text(a.param_names[i]) << ": "
            << name_text(type_names[bt::to_index(a.param_types[i])]);
      out << "}\n";
    }
    if (!all_distinct && a.distinct_params) out << "    distinct: true\n";
    const ActionText text(d, a);
    // An exists's variables (the hidden parameters) are known inside it only: the literals from
    // the first that names one on go into it, so that reading keeps their order.
    const auto hidden = [&](const std::vector<Term>& terms) {
      return std::any_of(terms.begin(), terms.end(), [&](const Term& t) {
        return t.is_param && static_cast<std::size_t>(t.index) >= a.shown_count();
      });
    };
    std::vector<std::string> pre, inner;
    bool inside = false;
    for (const auto& l : a.pre) {
      inside = inside || hidden(l.args);
      (inside ? inner : pre).push_back(text.literal(l));
    }
    std::vector<std::string> constraints;
    inside = false;
    for (const auto& c : a.constraints) {
      inside = inside || hidden({c.left, c.right});
      (inside ? inner : constraints).push_back(text.constraint(c));
    }
    pre.insert(pre.end(), constraints.begin(), constraints.end());
    std::vector<std::string> add, del;
    for (const auto& l : a.add) add.push_back(text.literal(l));
    for (const auto& l : a.del) del.push_back(text.literal(l));
    out << "    pre:";
    if (a.shown_count() < a.param_names.size()) {
      std::string vars;
      for (std::size_t i = a.shown_count(); i < a.param_names.size(); ++i)
        vars += (vars.empty() ? "" : ", ") + name_text(text.params[i]) + ": " +
                name_text(type_names[bt::to_index(a.param_types[i])]);
      out << '\n';
      for (const std::string& item : pre) out << "      - " << item << '\n';
      out << "      - exists: {" << vars << "}\n        pre:";
      write_list(out, "          ", inner);
    } else {
      write_list(out, "      ", pre);
    }
    out << "    add:";
    write_list(out, "      ", add);
    out << "    del:";
    write_list(out, "      ", del);
    if (!a.conditional.empty()) {
      out << "    when:\n";
      for (const ConditionalEffect& e : a.conditional) {
        std::vector<std::string> condition, effect_add, effect_del;
        for (const auto& l : e.condition) condition.push_back(text.literal(l));
        for (const auto& c : e.constraints) condition.push_back(text.constraint(c));
        for (const auto& l : e.add) effect_add.push_back(text.literal(l));
        for (const auto& l : e.del) effect_del.push_back(text.literal(l));
        out << "      - if:";
        write_list(out, "          ", condition);
        out << "        add:";
        write_list(out, "          ", effect_add);
        out << "        del:";
        write_list(out, "          ", effect_del);
      }
    }
    if (a.duration_declared || a.duration_ticks != 1) out << "    duration: " << a.duration_ticks << '\n';
    // Every action's cost, 1 included: one `cost:` is what tells the reader the task has costs.
    // (A cost from a function is refused by yaml_unwritable.)
    if (d.action_costs && a.cost.function < 0) out << "    cost: " << a.cost.constant << '\n';
  }
  std::vector<std::string> init, goal;
  for (const Atom& atom : d.init) init.push_back(atom_text(d, atom));
  for (const Atom& atom : d.goal) goal.push_back(atom_text(d, atom));
  out << "init:";
  write_list(out, "  ", init);
  if (goal_atom < 0) {
    out << "goal:";
    write_list(out, "  ", goal);
    return out.str();
  }
  out << "goal:\n  or:\n";
  for (const ActionTemplate& a : d.actions) {
    if (!a.auxiliary) continue;
    const ActionText text(d, a);
    for (std::size_t i = 0; i < a.pre.size(); ++i)
      out << (i ? "      - " : "    - - ") << text.literal(a.pre[i]) << '\n';
    if (a.pre.empty()) out << "    - []\n";
  }
  return out.str();
}

}  // namespace btforge::model
