// `types:` of a YAML domain (btforge/model/yaml_reader/reader.hpp): type names, their objects (an object
// is declared by being listed), unions of types flattened in file order with cycles reported,
// the membership table, and a type named by a predicate or a parameter.
#include "btforge/model/yaml_reader/reader.hpp"

#include <algorithm>
#include <functional>
#include <unordered_set>

#include "btforge/bt/tree_parse.hpp"
#include "btforge/model/names.hpp"
#include "btforge/model/yaml_reader/shapes.hpp"

namespace btforge::model::yaml_reader {

void Reader::parse_types(const YAML::Node& key, const YAML::Node& value) {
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
      error(loc_of(k), "duplicate type " + bt::shown_token(name));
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
      warning(domain_.types[t].loc, "type " + bt::shown_token(tname) + " has no objects");
      continue;
    }
    if (!body.IsSequence()) {
      error(loc_of(body), "type " + bt::shown_token(tname) +
                              " must list its objects and member types, e.g. [a, b], not " + kind_name(body));
      continue;
    }
    std::unordered_set<std::string> seen;
    for (const auto& item : body) {
      if (!item.IsScalar()) {
        error(value_loc(body, item),
              "an entry of type " + bt::shown_token(tname) + " must be an object or type name, not " + kind_name(item));
        continue;
      }
      const std::string& name = item.Scalar();
      const SourceLoc loc = loc_of(item);
      if (!check_identifier(name, loc, "object")) continue;
      if (!seen.insert(name).second) {
        error(loc, bt::shown_token(name) + " is listed twice in type " + bt::shown_token(tname));
        continue;
      }
      auto ti = type_ids_.find(name);
      if (ti != type_ids_.end() && bt::to_index(ti->second) == t) {
        // Most often an object meant to be called like its type: a cycle of one says neither.
        error(loc, "type " + bt::shown_token(tname) +
                       " lists itself: a type cannot contain itself, and an object cannot take the " +
                       "name of a type");
        continue;
      }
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
    if (body.size() == 0) warning(domain_.types[t].loc, "type " + bt::shown_token(tname) + " has no objects");
  }
  flatten_types();
}

// Unions are flattened depth-first in file order; a type reached again while it is being
// flattened closes a cycle.
void Reader::flatten_types() {
  const std::size_t n = domain_.types.size();
  std::vector<int> state(n, 0);  // 0 new, 1 on the stack, 2 done
  std::vector<int> stack;
  std::function<void(std::size_t)> visit = [&](std::size_t t) {
    state[t] = 1;
    stack.push_back(static_cast<int>(t));
    std::vector<ObjectId> flat;
    std::vector<char> in_flat(domain_.objects.size(), 0);
    auto add = [&](ObjectId o) {
      if (!in_flat[bt::to_index(o)]) {
        in_flat[bt::to_index(o)] = 1;
        flat.push_back(o);
      }
    };
    for (const Member& m : members_[t]) {
      if (!m.is_type) {
        add(m.id);
        continue;
      }
      const auto sub = bt::to_index(m.id);
      if (state[sub] == 1) {
        std::string path;
        auto from = std::find(stack.begin(), stack.end(), m.id);
        for (auto it = from; it != stack.end(); ++it) path += domain_.type(*it).name + " -> ";
        path += domain_.types[sub].name;
        error(m.loc, "type " + bt::shown_token(domain_.types[sub].name) + " is part of a cycle: " + path);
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

void Reader::build_membership() {
  member_of_.assign(domain_.types.size(), std::vector<char>(domain_.objects.size(), 0));
  for (std::size_t t = 0; t < domain_.types.size(); ++t)
    for (ObjectId o : domain_.types[t].objects) member_of_[t][bt::to_index(o)] = 1;
}

bool Reader::member(ObjectId o, TypeId t) const {
  return t >= 0 && o >= 0 && member_of_[bt::to_index(t)][bt::to_index(o)];
}

// Every object of `sub` is also of `super`.
bool Reader::subtype(TypeId sub, TypeId super) const {
  if (sub == super) return true;
  for (ObjectId o : domain_.type(sub).objects)
    if (!member(o, super)) return false;
  return true;
}

// A type reference by name; -1 (after an error) when unknown.
TypeId Reader::resolve_type(const YAML::Node& node, const YAML::Node& holder) {
  if (!node.IsScalar()) {
    error(value_loc(holder, node), "expected a type name, not " + kind_name(node));
    return -1;
  }
  const std::string& name = node.Scalar();
  auto it = type_ids_.find(name);
  if (it != type_ids_.end()) return it->second;
  if (object_ids_.count(name)) {
    error(loc_of(node), bt::shown_token(name) + " is an object, not a type");
    return -1;
  }
  if (!types_usable_) return -1;
  std::vector<std::string> names;
  for (const auto& t : domain_.types) names.push_back(t.name);
  error(loc_of(node), "unknown type " + bt::shown_token(name) + suggestion(closest_name(name, names)));
  return -1;
}

std::string Reader::type_name(TypeId t) const { return t >= 0 ? domain_.type(t).name : std::string("?"); }

}  // namespace btforge::model::yaml_reader
