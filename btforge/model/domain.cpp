// Domain's own queries (btforge/model/domain.hpp) and read_source_file, through which both readers read
// their files. The readers are btforge/model/yaml_reader/ and btforge/model/pddl_reader/ (entry points in each
// folder's load.cpp).
#include "btforge/model/domain.hpp"

#include <algorithm>

#include "btforge/bt/vocabulary.hpp"
#include "btforge/io/input_file.hpp"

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
  const auto& objs = types[bt::to_index(type)].objects;
  return std::find(objs.begin(), objs.end(), object) != objs.end();
}

std::string Domain::atom_name(const Atom& atom) const {
  std::string out = atom.negated ? std::string(1, bt::kNegationPrefix) : std::string();
  if (atom.predicate >= 0 && static_cast<std::size_t>(atom.predicate) < predicates.size())
    out += predicates[bt::to_index(atom.predicate)].name;
  else
    out += "?";
  if (atom.args.empty()) return out;
  out += '(';
  for (std::size_t i = 0; i < atom.args.size(); ++i) {
    if (i) out += ',';
    const ObjectId o = atom.args[i];
    if (o >= 0 && static_cast<std::size_t>(o) < objects.size())
      out += objects[bt::to_index(o)].name;
    else
      out += '?';
  }
  out += ')';
  return out;
}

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

}  // namespace btforge::model
