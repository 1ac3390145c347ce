// Grounding by reachability against the full grounding: on random small tasks (fixed seeds),
// the reachable ground actions are exactly the full grounding's actions that the delete
// relaxation reaches from init, with preconditions on static predicates left out, in the same
// order.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "btforge/model/grounding.hpp"

namespace btforge::model {
namespace {

// A random task over two types: predicates of arity 0-2, actions of 0-3 parameters whose
// literals use parameters of the slot's type or (sometimes) a constant, negated preconditions,
// (in)equalities and both parameter semantics.
Domain random_domain(std::mt19937& rng) {
  auto pick = [&](int n) { return static_cast<int>(std::uniform_int_distribution<int>(0, n - 1)(rng)); };
  auto chance = [&](double p) { return std::uniform_real_distribution<double>(0, 1)(rng) < p; };
  Domain d;
  d.name = "random";
  d.file = "random.yaml";
  const int n_types = 1 + pick(2);
  for (int t = 0; t < n_types; ++t) d.types.push_back(Type{"t" + std::to_string(t), {}, {}});
  const int n_objects = 2 + pick(3);
  for (int o = 0; o < n_objects; ++o) {
    d.objects.push_back(Object{"o" + std::to_string(o), {}});
    d.types[bt::to_index(o % n_types)].objects.push_back(o);
  }
  const int n_preds = 2 + pick(3);
  for (int p = 0; p < n_preds; ++p) {
    Predicate pred{"q" + std::to_string(p), {}, {}};
    const int arity = pick(3);
    for (int i = 0; i < arity; ++i) pred.params.push_back(pick(n_types));
    d.predicates.push_back(pred);
  }
  const int n_actions = 1 + pick(3);
  for (int ai = 0; ai < n_actions; ++ai) {
    ActionTemplate a;
    a.name = "a" + std::to_string(ai);
    const int n_params = pick(4);
    for (int i = 0; i < n_params; ++i) {
      a.param_names.push_back("x" + std::to_string(i));
      a.param_types.push_back(pick(n_types));
    }
    a.distinct_params = chance(0.5);
    auto literal = [&]() -> std::optional<LiteralTemplate> {
      LiteralTemplate l;
      l.predicate = pick(n_preds);
      for (TypeId slot : d.predicate(l.predicate).params) {
        std::vector<int> params;
        for (int i = 0; i < n_params; ++i)
          if (a.param_types[bt::to_index(i)] == slot) params.push_back(i);
        const auto& objs = d.type(slot).objects;
        if (!params.empty() && !chance(0.15)) {
          l.args.push_back(Term{true, params[bt::to_index(pick(static_cast<int>(params.size())))]});
        } else if (!objs.empty()) {
          l.args.push_back(Term{false, objs[bt::to_index(pick(static_cast<int>(objs.size())))]});
        } else {
          return std::nullopt;
        }
      }
      return l;
    };
    for (int k = pick(4); k > 0; --k)
      if (auto l = literal()) {
        l->negated = chance(0.25);
        a.pre.push_back(*l);
      }
    for (int k = 1 + pick(2); k > 0; --k)
      if (auto l = literal()) a.add.push_back(*l);
    for (int k = pick(3); k > 0; --k)
      if (auto l = literal()) a.del.push_back(*l);
    if (n_params >= 2 && chance(0.4))
      a.constraints.push_back(TermConstraint{Term{true, 0}, Term{true, 1}, chance(0.3), {}});
    d.actions.push_back(a);
  }
  // Init: a random set of type-correct atoms; goal: one atom, sometimes negated.
  for (int k = 2 + pick(5); k > 0; --k) {
    Atom atom;
    atom.predicate = pick(n_preds);
    bool ok = true;
    for (TypeId slot : d.predicate(atom.predicate).params) {
      const auto& objs = d.type(slot).objects;
      if (objs.empty())
        ok = false;
      else
        atom.args.push_back(objs[bt::to_index(pick(static_cast<int>(objs.size())))]);
    }
    if (ok && std::find(d.init.begin(), d.init.end(), atom) == d.init.end()) d.init.push_back(atom);
  }
  Atom goal = d.init.empty() ? Atom{} : d.init.front();
  goal.negated = chance(0.3);
  if (!d.init.empty()) d.goal.push_back(goal);
  return d;
}

struct Signature {
  std::string name;
  std::set<std::string> pre, add, del;
  bool operator==(const Signature& o) const { return name == o.name && pre == o.pre && add == o.add && del == o.del; }
};

std::set<std::string> names(const Grounded& g, const std::vector<LiteralId>& ids) {
  std::set<std::string> out;
  for (LiteralId l : ids) out.insert(g.literal_name(l));
  return out;
}

// The full grounding pruned by hand: the delete relaxation from init over ground actions,
// then static preconditions dropped; when the relaxation does not reach the goal, the full
// grounding itself (ground() falls back to it on small tasks so the planner can explain) but
// the actions whose objects make a static precondition over parameters false in init.
std::vector<Signature> pruned_full(const Domain& d, const Grounded& g, bool& goal_reached) {
  std::vector<char> is_static(d.predicates.size(), 1), added(d.predicates.size(), 0), deleted(d.predicates.size(), 0);
  for (const auto& a : d.actions)
    for (const auto* list : {&a.add, &a.del})
      for (const auto& l : *list) {
        is_static[bt::to_index(l.predicate)] = 0;
        (list == &a.add ? added : deleted)[bt::to_index(l.predicate)] = 1;
      }
  std::vector<char> reached(g.literal_count(), 0), applied(g.action_count(), 0);
  for (LiteralId l : g.init) reached[bt::to_index(l)] = 1;
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t a = 0; a < g.action_count(); ++a) {
      if (applied[a]) continue;
      const auto& pre = g.actions[a].pre;
      if (!std::all_of(pre.begin(), pre.end(), [&](LiteralId l) { return reached[bt::to_index(l)] != 0; })) continue;
      applied[a] = 1;
      changed = true;
      for (LiteralId l : g.actions[a].add) reached[bt::to_index(l)] = 1;
    }
  }
  goal_reached = std::all_of(g.goal.begin(), g.goal.end(), [&](LiteralId l) { return reached[bt::to_index(l)] != 0; });
  std::vector<Signature> out;
  for (std::size_t a = 0; a < g.action_count(); ++a) {
    if (!applied[a] && goal_reached) continue;
    if (!goal_reached) {  // ground() falls back to the full grounding, preconditions as written
      const GroundAction& ga = g.actions[a];
      bool denied = false;
      for (const LiteralTemplate& lt : d.action(ga.template_index).pre) {
        if (!is_static[bt::to_index(lt.predicate)] ||
            std::none_of(lt.args.begin(), lt.args.end(), [](const Term& t) { return t.is_param; }))
          continue;
        Atom atom{lt.predicate, {}, {}, false};
        for (const Term& t : lt.args) atom.args.push_back(t.is_param ? ga.args[bt::to_index(t.index)] : t.index);
        const LiteralId l = g.find_literal(atom);
        const bool in_init = l >= 0 && std::find(g.init.begin(), g.init.end(), l) != g.init.end();
        denied = denied || in_init == lt.negated;
      }
      if (denied) continue;
      out.push_back(Signature{g.actions[a].name, names(g, g.actions[a].pre), names(g, g.actions[a].add),
                              names(g, g.actions[a].del)});
      continue;
    }
    // Also dropped: a literal that holds in every reachable state, the negation of an atom no
    // action adds and init lacks, or an atom no action deletes and init has.
    const auto invariant = [&](LiteralId l) {
      const Atom& atom = g.literal(l);
      const auto p = bt::to_index(atom.predicate);
      if (atom.negated ? added[p] : deleted[p]) return false;
      const LiteralId positive = atom.negated ? g.complement_of(l) : l;
      const bool in_init = std::find(g.init.begin(), g.init.end(), positive) != g.init.end();
      return in_init != atom.negated;
    };
    std::vector<LiteralId> pre;
    for (LiteralId l : g.actions[a].pre)
      if (!is_static[bt::to_index(g.literal(l).predicate)] && !invariant(l)) pre.push_back(l);
    out.push_back(Signature{g.actions[a].name, names(g, pre), names(g, g.actions[a].add), names(g, g.actions[a].del)});
  }
  return out;
}

// With literal pruning the reachable grounding keeps fewer literals; the actions' effects on
// the dropped ones (atoms that never hold) are left out, so the reference drops them too.
void check_random_tasks(bool prune_literals) {
  int with_actions = 0, pruned_something = 0, unreached_goals = 0;
  for (unsigned seed = 1; seed <= 400; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 rng(seed);
    const Domain d = random_domain(rng);
    GroundLimits full_limits;
    full_limits.reachable_only = false;
    const GroundResult full = ground(d, full_limits);
    GroundLimits reach_limits;
    if (prune_literals) reach_limits.keep_all_literals_up_to = 0;
    const GroundResult reach = ground(d, reach_limits);
    ASSERT_TRUE(full.grounded.has_value()) << full.diagnostics.front().str();
    ASSERT_TRUE(reach.grounded.has_value()) << reach.diagnostics.front().str();
    const Grounded& f = *full.grounded;
    const Grounded& r = *reach.grounded;
    if (!prune_literals) {
      EXPECT_EQ(f.literal_names, r.literal_names);
      EXPECT_EQ(f.init, r.init);
      EXPECT_EQ(f.goal, r.goal);
    }
    bool goal_reached = true;
    std::vector<Signature> expected = pruned_full(d, f, goal_reached);
    unreached_goals += !goal_reached;
    const std::set<std::string> kept(r.literal_names.begin(), r.literal_names.end());
    for (auto& sig : expected)
      for (auto* set : {&sig.pre, &sig.add, &sig.del})
        for (auto it = set->begin(); it != set->end();) it = kept.count(*it) ? std::next(it) : set->erase(it);
    std::vector<Signature> got;
    for (const auto& a : r.actions) got.push_back(Signature{a.name, names(r, a.pre), names(r, a.add), names(r, a.del)});
    ASSERT_EQ(got.size(), expected.size());
    for (std::size_t i = 0; i < got.size(); ++i)
      EXPECT_TRUE(got[i] == expected[i]) << got[i].name << " vs " << expected[i].name;
    with_actions += !got.empty();
    pruned_something += got.size() < f.action_count();
  }
  // The generator is worth something: most tasks have reachable actions, many have pruned ones.
  EXPECT_GT(with_actions, 200);
  EXPECT_GT(pruned_something, 100);
  EXPECT_GT(unreached_goals, 10);  // the full-grounding fallback is exercised too
}

TEST(Reachability, EqualsThePrunedFullGroundingOnRandomSmallTasks) { check_random_tasks(false); }

TEST(Reachability, EqualsThePrunedFullGroundingWhenLiteralsArePrunedToo) { check_random_tasks(true); }

}  // namespace
}  // namespace btforge::model
