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

std::string term_text(const Domain& d, const ActionTemplate& a, const Term& t) {
  return t.is_param ? a.param_names[bt::to_index(t.index)] : d.object(t.index).name;
}

std::string literal_text(const Domain& d, const ActionTemplate& a, const LiteralTemplate& l) {
  std::string out = l.negated ? "not " : "";
  out += d.predicate(l.predicate).name;
  if (l.args.empty()) return out;
  out += '(';
  for (std::size_t i = 0; i < l.args.size(); ++i) out += (i ? ", " : "") + term_text(d, a, l.args[i]);
  return out + ')';
}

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
    const std::string what = a.auxiliary                    ? "a goal that is no conjunction of literals"
                             : a.axiom                      ? "derived predicates ('" + a.name + "')"
                             : !a.conditional.empty()       ? "conditional effects (action '" + a.name + "')"
                             : a.shown_params >= 0          ? "existential preconditions (action '" + a.name + "')"
                             : !names.insert(a.name).second ? "disjunctive preconditions (action '" + a.name + "')"
                                                            : "";
    if (!what.empty()) return where(a.loc) + "the YAML writer does not write " + what + " yet";
    // YAML's cost: is a number: writing 1 (or any one value) would plan another task.
    if (d.action_costs && a.cost.function >= 0)
      return where(a.loc) + "action '" + a.name + "' costs " + d.function(a.cost.function).name +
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

std::string to_yaml(const Domain& d, const std::string& header) {
  std::ostringstream out;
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
    out << "  " << name_text(p.name) << ": [";
    for (std::size_t i = 0; i < p.params.size(); ++i)
      out << (i ? ", " : "") << name_text(type_names[bt::to_index(p.params[i])]);
    out << "]\n";
  }
  out << "actions:\n";
  for (const ActionTemplate& a : d.actions) {
    out << "  " << name_text(a.name) << ":\n";
    if (!a.param_names.empty()) {
      out << "    params: {";
      for (std::size_t i = 0; i < a.param_names.size(); ++i)
        out << (i ? ", " : "") << name_text(a.param_names[i]) << ": "
            << name_text(type_names[bt::to_index(a.param_types[i])]);
      out << "}\n";
    }
    if (!all_distinct && a.distinct_params) out << "    distinct: true\n";
    std::vector<std::string> pre;
    for (const auto& l : a.pre) pre.push_back(literal_text(d, a, l));
    for (const auto& c : a.constraints)
      pre.push_back(term_text(d, a, c.left) + (c.equal ? " == " : " != ") + term_text(d, a, c.right));
    std::vector<std::string> add, del;
    for (const auto& l : a.add) add.push_back(literal_text(d, a, l));
    for (const auto& l : a.del) del.push_back(literal_text(d, a, l));
    out << "    pre:";
    write_list(out, "      ", pre);
    out << "    add:";
    write_list(out, "      ", add);
    out << "    del:";
    write_list(out, "      ", del);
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
  out << "goal:";
  write_list(out, "  ", goal);
  return out.str();
}

}  // namespace btforge::model
