// Types of a PDDL domain (btforge/model/pddl_reader/reader.hpp): the :types hierarchy with cycles
// reported, (either ...) types, subtyping, the constants and objects declared with a type, and
// every object's type memberships once all are known.
//
// Every step is linear in the declarations: a type declared twice gets both parents (as Fast
// Downward's translator does), so the hierarchy is a graph; cycles are found by one depth-first
// search; subtyping is an interval test on the forest of first parents (pre/post order numbers),
// with a search over the few types that have a second parent; memberships walk each declared
// type's ancestors once.
#include "btforge/model/pddl_reader/reader.hpp"

#include <algorithm>
#include <unordered_set>

#include "btforge/model/names.hpp"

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
      if (!t.type.empty() && t.type != std::vector<std::string>{"object"})
        error(t.loc, "the type 'object' is the root and has no parent type");
      continue;
    }
    const TypeId id = declare_type(t.name, t.loc);
    if (t.type.size() > 1) {
      error(t.type_loc, "a type's parent must be one type, not (either ...)");
      continue;
    }
    const std::string parent = t.type.empty() ? "object" : t.type[0];
    const TypeId pid = declare_type(parent, t.type_loc);
    auto& ps = parents_[bt::to_index(id)];
    // "area - object" then "area - surface": object adds nothing beside another parent.
    if (pid == object_type_ && !ps.empty()) continue;
    if (ps.size() == 1 && ps[0] == object_type_) ps.clear();
    const auto edge = static_cast<std::uint64_t>(id) << 32 | static_cast<std::uint32_t>(pid);
    if (parent_edges_.insert(edge).second) ps.push_back(pid);
  }
  break_type_cycles();
  index_types();
}

// A type that is its own ancestor has no objects of its own to give: every type on a cycle is
// reported once, and the edge that closes the cycle is dropped, so the rest is a forest of
// first parents plus extra parents without a cycle.
void Reader::break_type_cycles() {
  const std::size_t n = domain_.types.size();
  std::vector<char> colour(n, 0);  // 0 new, 1 on the stack, 2 done
  std::vector<char> reported(n, 0);
  std::vector<std::pair<std::size_t, std::size_t>> stack;    // type, next parent to look at
  std::vector<std::pair<std::size_t, std::size_t>> closing;  // (type, index of the parent)
  for (std::size_t root = 0; root < n; ++root) {
    if (colour[root]) continue;
    stack.emplace_back(root, 0);
    colour[root] = 1;
    while (!stack.empty()) {
      auto& [t, k] = stack.back();
      if (k == parents_[t].size()) {
        colour[t] = 2;
        stack.pop_back();
        continue;
      }
      const auto p = bt::to_index(parents_[t][k++]);
      if (colour[p] == 0) {
        colour[p] = 1;
        stack.emplace_back(p, 0);
      } else if (colour[p] == 1) {
        closing.emplace_back(t, k - 1);
        // The cycle is the stack from p up to t.
        std::size_t from = stack.size();
        while (from > 0 && stack[from - 1].first != p) --from;
        for (std::size_t s = from > 0 ? from - 1 : 0; s < stack.size(); ++s) {
          const std::size_t c = stack[s].first;
          if (reported[c]) continue;
          reported[c] = 1;
          error(domain_.types[c].loc, "type '" + domain_.types[c].name + "' is its own ancestor");
        }
      }
    }
  }
  // Indices within one type's list fall from last to first, so erasing keeps the others valid.
  std::sort(closing.begin(), closing.end(),
            [](const auto& a, const auto& b) { return a.first != b.first ? a.first < b.first : a.second > b.second; });
  for (const auto& [t, k] : closing) parents_[t].erase(parents_[t].begin() + static_cast<std::ptrdiff_t>(k));
}

// Pre/post order numbers on the forest of first parents, and for every type the nearest type at
// or above it on that forest with a second parent (-1: none).
void Reader::index_types() {
  const std::size_t n = domain_.types.size();
  std::vector<std::vector<TypeId>> children(n);
  std::vector<TypeId> roots;
  for (std::size_t t = 0; t < n; ++t) {
    if (parents_[t].empty())
      roots.push_back(static_cast<TypeId>(t));
    else
      children[bt::to_index(parents_[t][0])].push_back(static_cast<TypeId>(t));
  }
  pre_.assign(n, -1);
  post_.assign(n, -1);
  next_multi_.assign(n, -1);
  int clock = 0;
  std::vector<std::pair<TypeId, std::size_t>> stack;
  for (TypeId r : roots) {
    stack.emplace_back(r, 0);
    pre_[bt::to_index(r)] = clock++;
    next_multi_[bt::to_index(r)] = -1;
    while (!stack.empty()) {
      auto& [t, k] = stack.back();
      const auto& kids = children[bt::to_index(t)];
      if (k == kids.size()) {
        post_[bt::to_index(t)] = clock++;
        stack.pop_back();
        continue;
      }
      const TypeId c = kids[k++];
      const auto ci = bt::to_index(c);
      pre_[ci] = clock++;
      next_multi_[ci] = parents_[ci].size() > 1 ? c : next_multi_[bt::to_index(t)];
      stack.emplace_back(c, 0);
    }
  }
}

// The type a declaration names; either types get a union type of their own. -1 when unknown.
TypeId Reader::resolve_type(const std::vector<std::string>& names, const SourceLoc& loc) {
  if (names.empty()) return object_type_;
  if (names.size() == 1 && names[0] == kTypeLeftOut) return -1;  // typed_list reported it
  std::vector<TypeId> ids;
  for (const std::string& n : names) {
    auto it = type_ids_.find(n);
    if (it == type_ids_.end()) {
      std::string hint;
      if (hinting(n)) {
        std::vector<std::string> known;
        for (const auto& t : domain_.types) known.push_back(t.name);
        hint = suggestion(closest_name(n, known));
      }
      error(loc, "unknown type " + shown_name(n) + hint);
      return -1;
    }
    ids.push_back(it->second);
  }
  if (ids.size() == 1) return ids[0];
  const std::string name = union_type_name(names);
  const bool fresh = !type_ids_.count(name);
  const TypeId id = declare_type(name, loc);
  if (fresh) either_of_[bt::to_index(id)] = ids;
  return id;
}

// Whether `super` is `sub` or an ancestor of it in the hierarchy (no either types).
bool Reader::descends(TypeId sub, TypeId super) const {
  const auto s = static_cast<std::size_t>(sub), u = static_cast<std::size_t>(super);
  // Types made after :types (either types) have no parents and are nobody's parent.
  if (s >= pre_.size() || u >= pre_.size()) return sub == super;
  auto below = [&](std::size_t x) { return pre_[u] <= pre_[x] && post_[x] <= post_[u]; };
  if (below(s)) return true;
  if (next_multi_[s] < 0) return false;
  // Only through a second parent: search the types reached through one.
  std::unordered_set<TypeId> seen{sub};
  std::vector<TypeId> todo{sub};
  while (!todo.empty()) {
    const auto x = bt::to_index(todo.back());
    todo.pop_back();
    if (below(x)) return true;
    for (TypeId y = next_multi_[x]; y >= 0;) {
      const auto& ps = parents_[bt::to_index(y)];
      for (std::size_t k = 1; k < ps.size(); ++k)
        if (seen.insert(ps[k]).second) todo.push_back(ps[k]);
      y = next_multi_[bt::to_index(ps[0])];
    }
  }
  return false;
}

// Whether every object of type `sub` is also of type `super`, an argument type of a predicate or
// function. An either type `super` used with a parent of one of its members takes that parent in
// (its objects join at finish_types()): Fast Downward does not check argument types at all, and
// `(at ?v - (either car bike))` read with `?v - vehicle` is such a domain's way of saying so.
bool Reader::subtype(TypeId sub, TypeId super) {
  if (sub < 0 || super < 0 || sub == super || super == object_type_) return true;
  const auto& members = either_of_[bt::to_index(sub)];
  if (!members.empty()) return std::all_of(members.begin(), members.end(), [&](TypeId m) { return subtype(m, super); });
  auto& options = either_of_[bt::to_index(super)];
  if (options.empty()) return descends(sub, super);
  if (std::any_of(options.begin(), options.end(), [&](TypeId o) { return subtype(sub, o); })) return true;
  if (std::none_of(options.begin(), options.end(), [&](TypeId o) { return descends(o, sub); })) return false;
  options.push_back(sub);
  return true;
}

std::string Reader::type_name(TypeId t) const { return t >= 0 ? domain_.type(t).name : "?"; }

// The plain types `t` belongs to, itself included, each once (a walk over its ancestors).
std::vector<TypeId> Reader::ancestors(TypeId t) const {
  std::vector<TypeId> out{t};
  std::unordered_set<TypeId> seen{t};
  for (std::size_t i = 0; i < out.size(); ++i)
    for (TypeId p : parents_[bt::to_index(out[i])])
      if (seen.insert(p).second) out.push_back(p);
  return out;
}

// Objects get their types' (and the ancestors') memberships once every object is known: the
// memberships of each declared type are found once, walking its ancestors and the either types
// that name one of them.
void Reader::finish_types() {
  const std::size_t n = domain_.types.size();
  std::vector<std::vector<TypeId>> eithers_with(n);  // plain type -> either types naming it
  for (std::size_t e = 0; e < n; ++e)
    for (TypeId m : either_of_[e]) eithers_with[bt::to_index(m)].push_back(static_cast<TypeId>(e));
  std::unordered_map<TypeId, std::vector<TypeId>> memberships;
  auto of = [&](TypeId declared) -> const std::vector<TypeId>& {
    auto it = memberships.find(declared);
    if (it != memberships.end()) return it->second;
    std::vector<TypeId> out;
    std::vector<TypeId> candidates;
    const auto& members = either_of_[bt::to_index(declared)];
    // An object of (either a b) is of the types above both a and b, and of the either types
    // that hold all of it; candidates come from a's ancestors and are checked one by one.
    candidates = ancestors(members.empty() ? declared : members[0]);
    if (!members.empty()) candidates.push_back(declared);
    // A parent named but never declared has no parent itself; every object is an object.
    std::unordered_set<TypeId> seen(candidates.begin(), candidates.end());
    if (seen.insert(object_type_).second) candidates.push_back(object_type_);
    for (std::size_t i = 0, plain = candidates.size(); i < plain; ++i)
      for (TypeId e : eithers_with[bt::to_index(candidates[i])])
        if (seen.insert(e).second) candidates.push_back(e);
    for (TypeId c : candidates)
      if (members.empty() || subtype(declared, c)) out.push_back(c);
    return memberships.emplace(declared, std::move(out)).first->second;
  };
  for (std::size_t o = 0; o < domain_.objects.size(); ++o)
    for (TypeId t : of(object_type_of_[o])) domain_.types[bt::to_index(t)].objects.push_back(static_cast<ObjectId>(o));
}

void Reader::declare_objects(const std::vector<Typed>& list, const char* what) {
  for (const Typed& t : list) {
    if (object_ids_.count(t.name)) {
      const SourceLoc& first = domain_.object(object_ids_[t.name]).loc;
      error(t.loc, std::string(what) + " " + shown_name(t.name) + " is already declared at " + first.file.str() + ":" +
                       std::to_string(first.line) + ":" + std::to_string(first.column));
      continue;
    }
    // Declared even when its type is unknown (-1, which every argument type takes): the type's
    // one error says it all, not one "unknown object" per use.
    const TypeId type = resolve_type(t.type, t.type_loc);
    object_ids_.emplace(t.name, static_cast<ObjectId>(domain_.objects.size()));
    domain_.objects.push_back(Object{t.name, t.loc});
    object_type_of_.push_back(type);
  }
}

}  // namespace btforge::model::pddl_reader
