// Types of a PDDL domain (model/pddl_reader/reader.hpp): the :types hierarchy with cycles
// reported, (either ...) types, subtyping, the constants and objects declared with a type, and
// every object's type memberships once all are known.
#include "model/pddl_reader/reader.hpp"

#include <algorithm>
#include <set>

#include "model/names.hpp"

namespace btforge::model::pddl_reader {

TypeId Reader::declare_type(const std::string& name, const SourceLoc& loc) {
  auto it = type_ids_.find(name);
  if (it != type_ids_.end()) return it->second;
  const auto id = static_cast<TypeId>(domain_.types.size());
  type_ids_.emplace(name, id);
  domain_.types.push_back(Type{name, {}, loc});
  parents_.emplace_back();
  either_of_.emplace_back();
  return id;
}

void Reader::read_types(const SExpr& section) {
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
TypeId Reader::resolve_type(const std::vector<std::string>& names, const SourceLoc& loc) {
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
bool Reader::subtype(TypeId sub, TypeId super) const {
  if (sub < 0 || super < 0 || sub == super || super == object_type_) return true;
  const auto& members = either_of_[static_cast<std::size_t>(sub)];
  if (!members.empty()) return std::all_of(members.begin(), members.end(), [&](TypeId m) { return subtype(m, super); });
  const auto& options = either_of_[static_cast<std::size_t>(super)];
  if (!options.empty()) return std::any_of(options.begin(), options.end(), [&](TypeId o) { return subtype(sub, o); });
  for (TypeId p : parents_[static_cast<std::size_t>(sub)])
    if (subtype(p, super)) return true;
  return false;
}

std::string Reader::type_name(TypeId t) const { return t >= 0 ? domain_.types[static_cast<std::size_t>(t)].name : "?"; }

// Objects get their types' (and the ancestors') memberships once every object is known.
void Reader::finish_types() {
  for (std::size_t o = 0; o < domain_.objects.size(); ++o)
    for (std::size_t t = 0; t < domain_.types.size(); ++t)
      if (subtype(object_type_of_[o], static_cast<TypeId>(t)))
        domain_.types[t].objects.push_back(static_cast<ObjectId>(o));
}

void Reader::declare_objects(const std::vector<Typed>& list, const char* what) {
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

}  // namespace btforge::model::pddl_reader
