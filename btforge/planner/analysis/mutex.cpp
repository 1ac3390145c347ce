#include "btforge/planner/analysis/mutex.hpp"

#include <algorithm>
#include <deque>
#include <set>
#include <unordered_map>

namespace btforge::planner {
namespace {

using model::ActionTemplate;
using model::Domain;
using model::LiteralTemplate;
using model::Term;

bool same_term(const Term& a, const Term& b) { return a.is_param == b.is_param && a.index == b.index; }

// Whether two terms of one action can denote the same object. Parameters bind distinct objects,
// so two different parameters never can.
bool may_equal(const Term& a, const Term& b, const ActionTemplate& act, const Domain& d) {
  if (a.is_param && b.is_param) return a.index == b.index;
  if (!a.is_param && !b.is_param) return a.index == b.index;
  const Term& p = a.is_param ? a : b;
  const Term& c = a.is_param ? b : a;
  return d.is_of_type(c.index, act.param_types[bt::to_index(p.index)]);
}

bool same_atom(const LiteralTemplate& a, const LiteralTemplate& b) {
  if (a.predicate != b.predicate || a.args.size() != b.args.size()) return false;
  for (std::size_t i = 0; i < a.args.size(); ++i)
    if (!same_term(a.args[i], b.args[i])) return false;
  return true;
}

bool contains(const std::vector<LiteralTemplate>& list, const LiteralTemplate& l) {
  return std::any_of(list.begin(), list.end(), [&](const LiteralTemplate& x) { return same_atom(x, l); });
}

// Some argument position where the two atoms certainly differ.
bool surely_distinct(const LiteralTemplate& a, const LiteralTemplate& b, const ActionTemplate& act, const Domain& d) {
  if (a.predicate != b.predicate || a.args.size() != b.args.size()) return true;
  for (std::size_t i = 0; i < a.args.size(); ++i)
    if (!may_equal(a.args[i], b.args[i], act, d)) return true;
  return false;
}

std::vector<Term> instance_terms(const LiteralTemplate& l, const InvariantPart& part) {
  std::vector<Term> out;
  out.reserve(part.param_positions.size());
  for (int pos : part.param_positions) out.push_back(l.args[bt::to_index(pos)]);
  return out;
}

using Key = std::vector<std::vector<int>>;
Key key_of(const Invariant& inv) {
  Key k;
  for (const auto& p : inv.parts) {
    std::vector<int> row{p.predicate};
    row.insert(row.end(), p.param_positions.begin(), p.param_positions.end());
    k.push_back(std::move(row));
  }
  for (std::size_t j = 0; j < inv.excluded.size(); ++j) {
    std::vector<int> row{-1, static_cast<int>(j)};
    row.insert(row.end(), inv.excluded[j].begin(), inv.excluded[j].end());
    k.push_back(std::move(row));
  }
  return k;
}

const std::vector<model::ObjectId>& objects_of(const Term& t, const ActionTemplate& act, const Domain& d) {
  return d.type(act.param_types[bt::to_index(t.index)]).objects;
}

// The term at instance position j can only name objects the invariant does not cover.
bool excluded_term(const Invariant& inv, std::size_t j, const Term& t, const ActionTemplate& act, const Domain& d) {
  if (j >= inv.excluded.size() || inv.excluded[j].empty()) return false;
  const auto& ex = inv.excluded[j];
  if (!t.is_param) return std::binary_search(ex.begin(), ex.end(), t.index);
  const auto& objs = objects_of(t, act, d);
  return !objs.empty() && std::all_of(objs.begin(), objs.end(),
                                      [&](model::ObjectId o) { return std::binary_search(ex.begin(), ex.end(), o); });
}

// The invariant without the instances an unbalanced add may land in, at one position whose
// term ranges over a type: sound, as instances are counted apart.
void exclusions(const Invariant& inv, const std::vector<Term>& inst, const ActionTemplate& act, const Domain& d,
                std::vector<Invariant>& out) {
  for (std::size_t j = 0; j < inst.size(); ++j) {
    if (j < inv.excluded.size() && !inv.excluded[j].empty()) continue;
    std::vector<model::ObjectId> objs;
    if (inst[j].is_param)
      objs = objects_of(inst[j], act, d);
    else
      objs.push_back(inst[j].index);
    if (objs.empty() || objs.size() * 2 > d.objects.size()) continue;  // it would cover little
    Invariant next = inv;
    next.excluded.resize(static_cast<std::size_t>(inv.arity));
    std::sort(objs.begin(), objs.end());
    next.excluded[j] = std::move(objs);
    out.push_back(std::move(next));
  }
}

// All ways to add predicate `d`'s atom as a part whose parameter positions hold `terms`.
void refinements(const Invariant& inv, const LiteralTemplate& d, const std::vector<Term>& terms,
                 std::vector<Invariant>& out) {
  const std::size_t n = d.args.size();
  if (n < terms.size()) return;
  std::vector<int> chosen;
  std::vector<char> used(n, 0);
  auto rec = [&](auto&& self, std::size_t j) -> void {
    if (j == terms.size()) {
      InvariantPart part;
      part.predicate = d.predicate;
      part.param_positions = chosen;
      if (std::find(inv.parts.begin(), inv.parts.end(), part) != inv.parts.end()) return;
      Invariant next = inv;
      next.parts.push_back(std::move(part));
      std::sort(next.parts.begin(), next.parts.end());
      out.push_back(std::move(next));
      return;
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (used[i] || !same_term(d.args[i], terms[j])) continue;
      used[i] = 1;
      chosen.push_back(static_cast<int>(i));
      self(self, j + 1);
      chosen.pop_back();
      used[i] = 0;
    }
  };
  rec(rec, 0);
}

enum class Check { Invariant, Heavy, Unbalanced };

// True in the state the action starts in: a positive literal of the precondition, or of the
// condition of the conditional effect `ce` (null: an unconditional effect). A negated one says
// the atom is false, never that it is true.
bool known_true(const LiteralTemplate& l, const ActionTemplate& act, const model::ConditionalEffect* ce) {
  auto has = [&](const std::vector<LiteralTemplate>& list) {
    return std::any_of(list.begin(), list.end(),
                       [&](const LiteralTemplate& x) { return !x.negated && same_atom(x, l); });
  };
  return has(act.pre) || (ce && has(ce->condition));
}

// Whether some add of the action (unconditional, or of any conditional effect, which may fire
// with it) may put `del`'s atom back: adds win over deletes, so that delete balances nothing.
bool may_be_readded(const LiteralTemplate& del, const ActionTemplate& act, const Domain& d) {
  if (contains(act.add, del)) return true;
  for (const auto& ce : act.conditional)
    for (const LiteralTemplate& a : ce.add)
      if (!surely_distinct(a, del, act, d)) return true;
  return false;
}

// Checks one candidate against every action; on Unbalanced fills the refinements to try.
// Conditional effects (ActionTemplate::conditional) count as effects that may fire: each of
// their adds must be balanced by a delete that surely happens with it (unconditional or of the
// same effect) of an atom surely true, and no two adds that may fire together may land in one
// instance (the variants the grounder makes of drop-all add at(b1,r) and at(b2,r) at once).
Check check(const Invariant& inv, const Domain& d, std::vector<Invariant>& refine) {
  for (const ActionTemplate& act : d.actions) {
    // Every (add effect, part) pair puts a possibly new atom into one instance.
    struct Added {
      const LiteralTemplate* atom;
      std::vector<Term> inst;
      const model::ConditionalEffect* effect;  // null: unconditional
    };
    std::vector<Added> added;
    auto collect = [&](const std::vector<LiteralTemplate>& adds, const model::ConditionalEffect* ce) {
      for (const LiteralTemplate& e : adds) {
        if (known_true(e, act, ce)) continue;  // already true before: the count does not change
        for (const InvariantPart& pe : inv.parts) {
          if (pe.predicate != e.predicate) continue;
          std::vector<Term> inst = instance_terms(e, pe);
          bool outside = false;
          for (std::size_t j = 0; j < inst.size() && !outside; ++j) outside = excluded_term(inv, j, inst[j], act, d);
          if (!outside) added.push_back(Added{&e, std::move(inst), ce});
        }
      }
    };
    collect(act.add, nullptr);
    for (const auto& ce : act.conditional) collect(ce.add, &ce);
    // Too heavy: two distinct new atoms that may land in one instance.
    for (std::size_t i = 0; i < added.size(); ++i)
      for (std::size_t j = i + 1; j < added.size(); ++j) {
        if (same_atom(*added[i].atom, *added[j].atom)) continue;
        bool same_instance = true;
        for (std::size_t k = 0; k < added[i].inst.size() && same_instance; ++k)
          same_instance = may_equal(added[i].inst[k], added[j].inst[k], act, d);
        if (same_instance) return Check::Heavy;
      }
    // Balanced: each new atom's instance loses a true atom.
    for (const Added& e : added) {
      std::vector<const LiteralTemplate*> dels;
      for (const LiteralTemplate& del : act.del) dels.push_back(&del);
      if (e.effect)
        for (const LiteralTemplate& del : e.effect->del) dels.push_back(&del);
      bool balanced = false;
      for (const LiteralTemplate* del : dels) {
        if (!known_true(*del, act, e.effect) || may_be_readded(*del, act, d) || !surely_distinct(*del, *e.atom, act, d))
          continue;
        for (const InvariantPart& pd : inv.parts) {
          if (pd.predicate != del->predicate) continue;
          bool same = true;
          for (std::size_t j = 0; j < pd.param_positions.size() && same; ++j)
            same = same_term(del->args[bt::to_index(pd.param_positions[j])], e.inst[j]);
          if (same) {
            balanced = true;
            break;
          }
        }
        if (balanced) break;
      }
      if (balanced) continue;
      for (const LiteralTemplate* del : dels) {
        if (!known_true(*del, act, e.effect) || may_be_readded(*del, act, d)) continue;
        refinements(inv, *del, e.inst, refine);
      }
      exclusions(inv, e.inst, act, d, refine);
      return Check::Unbalanced;
    }
  }
  return Check::Invariant;
}

}  // namespace

std::string Invariant::describe(const model::Domain& domain) const {
  static const char* names[] = {"x", "y", "z", "u", "v", "w"};
  std::string out = "at most one of ";
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const auto& p = parts[i];
    const auto& pred = domain.predicate(p.predicate);
    if (i) out += ", ";
    out += pred.name;
    if (pred.params.empty()) continue;
    out += '(';
    for (std::size_t a = 0; a < pred.params.size(); ++a) {
      if (a) out += ',';
      bool param = false;
      for (std::size_t j = 0; j < p.param_positions.size(); ++j)
        if (p.param_positions[j] == static_cast<int>(a)) {
          out += j < 6 ? names[j] : "?";
          param = true;
        }
      if (!param) out += '*';
    }
    out += ')';
  }
  return out;
}

std::vector<Invariant> synthesize_invariants(const model::Domain& d, std::size_t max_candidates) {
  std::vector<Invariant> found;
  std::deque<Invariant> queue;
  std::set<Key> seen;
  auto push = [&](Invariant inv) {
    if (seen.insert(key_of(inv)).second) queue.push_back(std::move(inv));
  };
  // Only predicates some action changes can take part: a static predicate's instances are
  // never constrained by balance.
  bt::IdVector<char, model::PredicateId> fluent(d.predicates.size(), 0);
  for (const auto& a : d.actions) {
    for (const auto& l : a.add) fluent[l.predicate] = 1;
    for (const auto& l : a.del) fluent[l.predicate] = 1;
    for (const auto& ce : a.conditional) {
      for (const auto& l : ce.add) fluent[l.predicate] = 1;
      for (const auto& l : ce.del) fluent[l.predicate] = 1;
    }
  }
  for (std::size_t p = 0; p < d.predicates.size(); ++p) {
    if (!fluent[p]) continue;
    const int n = static_cast<int>(d.predicates[p].params.size());
    for (int counted = -1; counted < n; ++counted) {
      InvariantPart part;
      part.predicate = static_cast<model::PredicateId>(p);
      for (int i = 0; i < n; ++i)
        if (i != counted) part.param_positions.push_back(i);
      Invariant inv;
      inv.arity = static_cast<int>(part.param_positions.size());
      inv.parts.push_back(std::move(part));
      push(std::move(inv));
    }
  }
  std::size_t examined = 0;
  while (!queue.empty() && examined < max_candidates) {
    Invariant inv = std::move(queue.front());
    queue.pop_front();
    ++examined;
    std::vector<Invariant> refine;
    const Check c = check(inv, d, refine);
    if (c == Check::Invariant) {
      // A single part with every argument fixed says nothing ("at most one of p(x)").
      const auto& only = inv.parts[0];
      const bool trivial =
          inv.parts.size() == 1 && only.param_positions.size() == d.predicate(only.predicate).params.size();
      if (!trivial) found.push_back(std::move(inv));
      continue;
    }
    if (c == Check::Unbalanced)
      for (auto& r : refine) {
        bool fl = true;
        for (const auto& part : r.parts) fl = fl && fluent[part.predicate];
        if (fl) push(std::move(r));
      }
  }
  return found;
}

Mutexes::Mutexes(const model::Grounded& g, const model::State& init) {
  const model::Domain& d = *g.domain;
  invariants_ = synthesize_invariants(d);
  const std::size_t n = g.literal_count();
  std::vector<std::vector<std::int32_t>> of(n);
  bt::IdVector<int, std::int32_t> init_true;  // by group
  std::unordered_map<std::uint64_t, std::int32_t> index;
  for (std::size_t iv = 0; iv < invariants_.size(); ++iv) {
    const Invariant& inv = invariants_[iv];
    if (inv.arity > 3) continue;  // keys below hold three 16-bit object ids
    index.clear();
    for (std::size_t l = 0; l < n; ++l) {
      const model::Atom& atom = g.literals[l];
      // "!at(b,r)" is no atom of the group: the invariant bounds the true atoms only.
      if (atom.negated) continue;
      for (const InvariantPart& part_ref : inv.parts) {
        if (part_ref.predicate != atom.predicate) continue;
        const InvariantPart* part = &part_ref;
        std::uint64_t key = 0;
        bool ok = true;
        for (std::size_t j = 0; j < part->param_positions.size(); ++j) {
          const model::ObjectId arg = atom.args[bt::to_index(part->param_positions[j])];
          if (j < inv.excluded.size() && std::binary_search(inv.excluded[j].begin(), inv.excluded[j].end(), arg))
            ok = false;
          const auto o = static_cast<std::uint64_t>(arg);
          ok = ok && o < 0xffff;
          key = (key << 16) | (o + 1);
        }
        if (!ok) continue;
        auto [it, fresh] = index.emplace(key, static_cast<std::int32_t>(group_invariant_.size()));
        if (fresh) {
          group_invariant_.push_back(static_cast<std::int32_t>(iv));
          init_true.push_back(0);
        }
        if (std::find(of[l].begin(), of[l].end(), it->second) != of[l].end()) continue;
        of[l].push_back(it->second);
        if (init.test(l)) ++init_true[it->second];
      }
    }
  }
  offsets_.assign(n + 1, 0);
  for (std::size_t l = 0; l < n; ++l) {
    auto& v = of[l];
    v.erase(std::remove_if(v.begin(), v.end(), [&](std::int32_t grp) { return init_true[grp] > 1; }), v.end());
    std::sort(v.begin(), v.end());
    offsets_[l + 1] = offsets_[l] + static_cast<std::uint32_t>(v.size());
  }
  groups_.reserve(offsets_[n]);
  for (std::size_t l = 0; l < n; ++l) groups_.insert(groups_.end(), of[l].begin(), of[l].end());
}

std::string Mutexes::explain(model::LiteralId p, model::LiteralId q, const model::Grounded& g) const {
  if (p == q) return {};
  for (const std::int32_t* a = groups_begin(p); a != groups_end(p); ++a)
    for (const std::int32_t* b = groups_begin(q); b != groups_end(q); ++b)
      if (*a == *b) return invariants_[bt::to_index(group_invariant_[*a])].describe(*g.domain);
  return {};
}

}  // namespace btforge::planner
