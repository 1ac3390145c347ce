#include "btforge/planner/pabt/expansion.hpp"

#include <algorithm>

namespace btforge::planner {
namespace {

using bt::Node;
using bt::NodeKind;
using bt::Tree;

bool is_sequence(NodeKind k) { return k == NodeKind::Sequence || k == NodeKind::SequenceMemory; }
bool is_fallback(NodeKind k) { return k == NodeKind::Fallback || k == NodeKind::FallbackMemory; }

bool contains(const std::vector<model::LiteralId>& v, model::LiteralId l) {
  return std::find(v.begin(), v.end(), l) != v.end();
}

// Itself or through a conditional effect (then the alternative tests the condition first).
bool adds(const model::Grounded& g, bt::LeafId action, model::LiteralId l) {
  const model::GroundAction& a = g.action(action);
  if (contains(a.add, l)) return true;
  for (const model::GroundEffect& e : a.conditional)
    if (contains(e.add, l)) return true;
  return false;
}

}  // namespace

model::LiteralId guarded_literal(const Tree& t, const model::Grounded& g, std::int32_t i) {
  const auto& n = t.nodes();
  if (n[i].kind == NodeKind::Condition) return n[i].leaf;
  if (!is_fallback(n[i].kind) || n[i].size < 3 || n[i + 1].kind != NodeKind::Condition) return -1;
  const model::LiteralId c = n[i + 1].leaf;
  const std::int32_t end = i + n[i].size;
  for (std::int32_t a = i + 2; a < end; a += n[a].size) {
    if (n[a].kind == NodeKind::Action) {
      if (!adds(g, n[a].leaf, c)) return -1;
      continue;
    }
    if (!is_sequence(n[a].kind)) return -1;
    std::int32_t last = a + 1;
    for (std::int32_t k = a + 1; k < a + n[a].size; k += n[k].size) last = k;
    // An alternative ending in the test of c (run-time replanning's plan for c) also succeeds
    // only where c holds.
    const bool tests_c = n[last].kind == NodeKind::Condition && n[last].leaf == c;
    if (!tests_c && (n[last].kind != NodeKind::Action || !adds(g, n[last].leaf, c))) return -1;
  }
  return c;
}

// ---------------------------------------------------------------------------------------------
PlanTree PlanTree::adopt(Tree tree) {
  PlanTree t;
  t.expanded.assign(tree.size(), 0);
  const auto& n = tree.nodes();
  // In a Fallback every condition but the last child is a check that a later child stands in
  // for: the PPA's own condition, a guarded requirement's guards.
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!is_fallback(n[i].kind) || n[i].size < 3) continue;
    const auto end = static_cast<std::int32_t>(i) + n[i].size;
    for (std::int32_t c = static_cast<std::int32_t>(i) + 1; c + tree.node(c).size < end; c += tree.node(c).size)
      if (tree.node(c).kind == NodeKind::Condition) t.expanded[bt::to_index(c)] = 1;
  }
  t.tree = std::move(tree);
  return t;
}

void PlanTree::replace(std::int32_t i, const Tree& sub, const std::vector<std::uint8_t>& flags) {
  const std::int32_t old = tree.node(i).size;
  tree.replace_subtree(i, sub);
  expanded.erase(expanded.begin() + i, expanded.begin() + i + old);
  expanded.insert(expanded.begin() + i, flags.begin(), flags.end());
}

std::int32_t PlanTree::child_at(std::int32_t i, std::int32_t position) const {
  std::int32_t at = i + 1;
  for (std::int32_t c = 0; c < position; ++c) at += tree.node(at).size;
  return at;
}

void PlanTree::insert_child(std::int32_t parent, std::int32_t position, const Tree& sub,
                            const std::vector<std::uint8_t>& flags) {
  const std::int32_t at = child_at(parent, position);
  tree.insert_child(parent, position, sub);
  expanded.insert(expanded.begin() + at, flags.begin(), flags.end());
}

void PlanTree::erase(std::int32_t i) {
  const std::int32_t size = tree.node(i).size;
  tree.erase_subtree(i);
  expanded.erase(expanded.begin() + i, expanded.begin() + i + size);
}

// ---------------------------------------------------------------------------------------------
Expander::Expander(const Analysis& analysis, Statistics& stats)
    : analysis_(analysis), g_(analysis.grounded()), stats_(stats) {
  const std::size_t n = g_.literal_count();
  pos_mark_.assign(n, 0);
  soft_mark_.assign(n, 0);
  guard_stamp_.assign(n, 0);
  guard_value_.assign(n, 0);
  neg_mark_.assign(n, 0);
  group_mark_.assign(analysis.mutexes().group_count(), 0);
  group_owner_.assign(analysis.mutexes().group_count(), -1);
  bucket_.resize(n);
}

std::string Expander::dead_reason(model::LiteralId l) const {
  auto it = dead_.find(l);
  return it == dead_.end() ? std::string() : it->second;
}

void Expander::compute_context(const Tree& t, std::int32_t node) {
  ++stamp_;
  path_.clear();
  path_pos_.clear();
  positive_.clear();
  negative_.clear();
  const auto& n = t.nodes();
  const Mutexes& m = analysis_.mutexes();
  std::int32_t p = 0;
  while (p != node) {
    const NodeKind kind = n[p].kind;
    std::int32_t c = p + 1, pos = 0;
    while (!(c <= node && node < c + n[c].size)) {
      const model::LiteralId l = guarded_literal(t, g_, c);
      if (l >= 0 && is_sequence(kind)) {
        positive_.push_back(Protected{l, p, pos, c, static_cast<std::int32_t>(path_.size())});
        pos_mark_[l] = stamp_;
        for (const std::int32_t* grp = m.groups_begin(l); grp != m.groups_end(l); ++grp) {
          group_mark_[*grp] = stamp_;
          group_owner_[*grp] = l;
        }
      } else if (l < 0 && is_sequence(kind) && is_fallback(n[c].kind)) {
        // A guarded requirement (Fallback(L1, ..., Lj, l), see increase_priority): l holds here
        // unless a guard does, so undoing l counts as a conflict (ordered last), softly.
        std::int32_t last = c + 1;
        bool conditions = true;
        for (std::int32_t k = c + 1; k < c + n[c].size; k += n[k].size) {
          last = k;
          if (k + n[k].size < c + n[c].size) conditions = conditions && n[k].kind == NodeKind::Condition;
        }
        const model::LiteralId req = conditions && last != c + 1 ? guarded_literal(t, g_, last) : -1;
        if (req >= 0) soft_mark_[req] = stamp_;
      } else if (l >= 0 && is_fallback(kind)) {
        negative_.push_back(l);
        neg_mark_[l] = stamp_;
      }
      c += n[c].size;
      ++pos;
    }
    path_.push_back(p);
    path_pos_.push_back(pos);
    p = c;
  }
  if (n[node].kind != NodeKind::Condition) return;
  const model::LiteralId self = n[node].leaf;
  negative_.push_back(self);
  neg_mark_[self] = stamp_;
}

bool Expander::resolve_conflict(PlanTree& t, std::int32_t action_node, model::LiteralId undone) {
  if (action_node < 0 || static_cast<std::size_t>(action_node) >= t.tree.size() ||
      t.tree.node(action_node).kind != NodeKind::Action)
    return false;
  compute_context(t.tree, action_node);
  if (pos_mark_[undone] != stamp_) return false;
  return increase_priority(t, action_node, {undone});
}

bool Expander::blocked_by(model::LiteralId p, model::LiteralId* by) const {
  const Mutexes& m = analysis_.mutexes();
  for (const std::int32_t* grp = m.groups_begin(p); grp != m.groups_end(p); ++grp) {
    if (group_mark_[*grp] == stamp_ && group_owner_[*grp] != p) {
      *by = group_owner_[*grp];
      return true;
    }
  }
  return false;
}

// No achiever of p can apply here: p is a guard, checked but never expanded usefully.
bool Expander::is_guard(model::LiteralId p) const {
  if (guard_stamp_[p] == stamp_) return guard_value_[p] != 0;
  guard_stamp_[p] = stamp_;
  guard_value_[p] = guard_uncached(p) ? 1 : 0;
  return guard_value_[p] != 0;
}

bool Expander::guard_uncached(model::LiteralId p) const {
  for (model::ActionId b : g_.achievers_of(p)) {
    count(1);
    if (!analysis_.usable(b)) continue;
    count(g_.action(b).pre.size());
    bool ok = true;
    for (model::LiteralId q : g_.action(b).pre)
      if (neg_mark_[q] == stamp_) {
        ok = false;
        break;
      }
    if (ok) return false;
  }
  return true;
}

void Expander::collapse(PlanTree& t, std::int32_t i) {
  if (bt::is_leaf(t.tree.node(i).kind)) {
    if (t.tree.node(i).kind == NodeKind::Condition) t.expanded[bt::to_index(i)] = 0;
    return;
  }
  const model::LiteralId l = guarded_literal(t.tree, g_, i);
  if (l < 0) return;
  t.replace(i, Tree::make_leaf(Node::condition(l)), {0});
}

ExpandOutcome Expander::expand(PlanTree& t, std::int32_t node, const std::function<bool(model::LiteralId)>& holds,
                               std::size_t max_nodes) {
  return expand_impl(t, node, holds, max_nodes, -1);
}

ExpandOutcome Expander::expand_without_moves(PlanTree& t, std::int32_t node,
                                             const std::function<bool(model::LiteralId)>& holds,
                                             std::size_t max_nodes) {
  return expand_impl(t, node, holds, max_nodes, -1, false);
}

ExpandOutcome Expander::extend(PlanTree& t, std::int32_t fallback, const std::function<bool(model::LiteralId)>& holds,
                               std::size_t max_nodes) {
  if (fallback < 0 || static_cast<std::size_t>(fallback) + 1 >= t.tree.size() ||
      !is_fallback(t.tree.node(fallback).kind) || t.tree.node(fallback + 1).kind != NodeKind::Condition ||
      t.expanded[bt::to_index(fallback) + 1] > 1)
    return ExpandOutcome::Dead;
  const ExpandOutcome out = expand_impl(t, fallback + 1, holds, max_nodes, fallback);
  if (out == ExpandOutcome::Dead) t.expanded[bt::to_index(fallback) + 1] = 2;  // do not try again
  return out;
}

ExpandOutcome Expander::expand_impl(PlanTree& t, std::int32_t node, const Holds& holds, std::size_t max_nodes,
                                    std::int32_t extend, bool may_move) {
  const model::LiteralId c = t.tree.node(node).leaf;
  compute_context(t.tree, node);
  Pruned why;
  gather_alternatives(t.tree, c, holds, why);
  std::vector<Alternative> kept = drop_dominated(why);
  stats_.alternatives_pruned += why.unusable + why.cyclic + why.blocked + why.dominated + why.statically_dominated;
  // A conflict when no alternative that undoes nothing could apply now: the tree cannot go on
  // without undoing what a higher-priority part achieved (or what blocks an alternative).
  bool conflict = !any_clean(kept, holds);
  if (extend >= 0) {
    drop_present(t.tree, extend, kept);
    conflict = false;  // no priority increase on a tree built elsewhere
  }
  if (conflict && may_move && raise_priority(t, node, kept, why, holds)) return ExpandOutcome::Moved;
  ++stats_.expansions;
  if (kept.empty()) {
    dead_[c] = why_dead(c, why, extend >= 0);
    t.expanded[bt::to_index(node)] = 1;
    return ExpandOutcome::Dead;
  }
  std::vector<Tree> children = branches(c, kept);
  std::size_t guarded = 0;
  if (opportunistic_ && extend < 0) {
    std::vector<Tree> first;
    guarded = opportunistic_branches(c, holds, kept, first);
    children.insert(children.begin() + 1, std::make_move_iterator(first.begin()), std::make_move_iterator(first.end()));
  }
  return insert_branches(t, node, extend, children, max_nodes, guarded);
}

void Expander::set_opportunities(const std::vector<model::LiteralId>& goal,
                                 const std::vector<std::pair<model::LiteralId, model::LiteralId>>& edges) {
  opportunistic_ = true;
  is_goal_.assign(g_.literal_count(), 0);
  ready_when_.assign(g_.literal_count(), {});
  adds_goal_.assign(g_.action_count(), 0);
  for (model::LiteralId l : goal) is_goal_[l] = 1;
  bt::IdVector<std::vector<model::LiteralId>, model::LiteralId> before(g_.literal_count());
  for (const auto& [h, l] : edges)
    if (h != l && is_goal_[h] && is_goal_[l]) before[l].push_back(h);
  // Transitive predecessors, each goal's found by a walk of its own (the edges may hold cycles).
  bt::IdVector<std::uint32_t, model::LiteralId> seen(g_.literal_count(), 0);
  std::uint32_t walk = 0;
  std::vector<model::LiteralId> stack;
  for (model::LiteralId l : goal) {
    ++walk;
    seen[l] = walk;
    stack.assign(before[l].begin(), before[l].end());
    while (!stack.empty()) {
      const model::LiteralId h = stack.back();
      stack.pop_back();
      if (seen[h] == walk) continue;
      seen[h] = walk;
      ready_when_[l].push_back(h);
      stack.insert(stack.end(), before[h].begin(), before[h].end());
    }
  }
  for (model::LiteralId l : goal)
    for (model::ActionId a : g_.achievers_of(l)) adds_goal_[a] = 1;
}

bool Expander::within_two_steps(model::LiteralId l, const Holds& holds) const {
  const auto harmless = [&](const model::GroundAction& a, const model::GroundAction* after) {
    for (model::LiteralId d : a.del)
      if (is_goal_[d] && holds(d) && !contains(a.add, d)) return false;
    if (after) {
      for (model::LiteralId d : after->del)
        if (is_goal_[d] && (holds(d) || contains(a.add, d)) && !contains(after->add, d)) return false;
    }
    return true;
  };
  for (model::ActionId a : g_.achievers_of(l)) {
    const model::GroundAction& act = g_.action(a);
    count(1);
    if (!analysis_.usable(a) || !act.conditional.empty() || !contains(act.add, l)) continue;
    count(act.pre.size() + act.del.size());
    model::LiteralId unmet = -1;
    for (model::LiteralId p : act.pre)
      if (!holds(p)) {
        unmet = p;
        break;
      }
    if (unmet < 0) {
      if (harmless(act, nullptr)) return true;
      continue;
    }
    for (model::ActionId b : g_.achievers_of(unmet)) {
      const model::GroundAction& first = g_.action(b);
      count(1);
      if (!analysis_.usable(b) || !first.conditional.empty()) continue;
      count(first.pre.size() + act.pre.size());
      if (!std::all_of(first.pre.begin(), first.pre.end(), holds)) continue;
      const auto after = [&](model::LiteralId p) {
        return contains(first.add, p) || (holds(p) && !contains(first.del, p));
      };
      if (std::all_of(act.pre.begin(), act.pre.end(), after) && harmless(first, &act)) return true;
    }
  }
  return false;
}

bool Expander::promote_ready_goal(PlanTree& t, std::int32_t node, const Holds& holds) {
  if (!opportunistic_ || t.tree.empty() || t.tree.node(0).kind != NodeKind::Sequence) return false;
  const std::vector<std::int32_t> kids = t.tree.children(0);
  const auto at = std::find(kids.begin(), kids.end(), node);
  if (at == kids.end() || t.tree.node(node).kind != NodeKind::Condition) return false;
  const model::LiteralId c = t.tree.node(node).leaf;
  if (!is_goal_[c] || within_two_steps(c, holds)) return false;
  const auto k = static_cast<std::size_t>(at - kids.begin());
  const ThreatModel& threats = analysis_.threats();
  for (std::size_t j = k + 1; j < kids.size(); ++j) {
    const std::int32_t child = kids[j];
    if (t.tree.node(child).kind != NodeKind::Condition || t.expanded[bt::to_index(child)]) continue;
    const model::LiteralId l = t.tree.node(child).leaf;
    if (!is_goal_[l] || holds(l) || !std::all_of(ready_when_[l].begin(), ready_when_[l].end(), holds)) continue;
    bool fine = true;  // what comes after it now is achieved while it holds
    for (std::size_t m = k; m < j && fine; ++m) {
      const model::LiteralId h = guarded_literal(t.tree, g_, kids[m]);
      fine = h < 0 || (!threats.breaks(h, l) && !threats.blocked_while(h, l));
    }
    if (!fine || !within_two_steps(l, holds)) continue;
    t.erase(child);
    t.insert_child(0, static_cast<std::int32_t>(k), Tree::make_leaf(Node::condition(l)), {0});
    ++opportunities_taken_;
    return true;
  }
  return false;
}

std::size_t Expander::opportunistic_branches(model::LiteralId c, const Holds& holds,
                                             const std::vector<Alternative>& kept, std::vector<Tree>& out) {
  const auto sure = [&](model::LiteralId p) { return pos_mark_[p] == stamp_ || holds(p); };
  std::size_t made = 0;
  for (model::ActionId a : g_.achievers_of(c)) {
    count(1);
    if (!adds_goal_[a] || !analysis_.usable(a)) continue;
    const model::GroundAction& act = g_.action(a);
    count(act.pre.size() + act.del.size() + kept.size());
    if (!act.conditional.empty() || !contains(act.add, c)) continue;
    if (std::any_of(kept.begin(), kept.end(), [&](const Alternative& x) { return x.action == a; })) continue;
    if (!std::all_of(act.pre.begin(), act.pre.end(), sure)) continue;
    if (std::any_of(act.pre.begin(), act.pre.end(), [&](model::LiteralId p) { return neg_mark_[p] == stamp_; }))
      continue;
    bool harmless = true;
    for (model::LiteralId d : act.del)
      if (!contains(act.add, d) && (pos_mark_[d] == stamp_ || soft_mark_[d] == stamp_ || (is_goal_[d] && holds(d))))
        harmless = false;
    if (!harmless) continue;
    model::LiteralId final_goal = -1;
    for (model::LiteralId l : act.add)
      if (l != c && is_goal_[l] && !holds(l) && std::all_of(ready_when_[l].begin(), ready_when_[l].end(), sure)) {
        final_goal = l;
        break;
      }
    if (final_goal < 0) continue;
    std::vector<Tree> seq;
    for (model::LiteralId h : ready_when_[final_goal])
      if (pos_mark_[h] != stamp_) seq.push_back(Tree::make_leaf(Node::condition(h)));
    for (model::LiteralId p : analysis_.precondition_order(a))
      if (pos_mark_[p] != stamp_) seq.push_back(Tree::make_leaf(Node::condition(p)));
    seq.push_back(Tree::make_leaf(Node::action(a)));
    out.push_back(seq.size() == 1 ? seq.front() : Tree::make_control(NodeKind::Sequence, seq));
    ++made;
  }
  opportunities_taken_ += made;
  return made;
}

// Could it apply from here without changing what the tree has done: every precondition that
// cannot be achieved here (a guard) holds now.
bool Expander::viable_now(const std::vector<model::LiteralId>& pre, model::LiteralId except, const Holds& holds) const {
  for (model::LiteralId p : pre)
    if (p != except && pos_mark_[p] != stamp_ && !holds(p) && is_guard(p)) return false;
  return true;
}

void Expander::gather_alternatives(const Tree& tree, model::LiteralId c, const Holds& holds, Pruned& why) {
  alts_.clear();
  const auto& all = g_.achievers_of(c);
  candidates_for(c, candidates_);
  std::size_t usable = 0;
  for (model::ActionId a : all) usable += analysis_.usable(a) ? 1 : 0;
  why.unusable = all.size() - usable;
  // Under conditions one action may give several candidates, or none (an inconsistent condition).
  why.statically_dominated = usable > candidates_.size() ? usable - candidates_.size() : 0;
  count(all.size());
  for (const auto& [a, effect] : candidates_) {
    const Alternative candidate{a, effect, -1, 0, 0, 0};
    const std::vector<model::LiteralId>& pre = pre_of(candidate);
    count(2 * pre.size() + g_.action(a).del.size() + 1);
    bool skip = false;
    for (model::LiteralId p : pre)
      if (neg_mark_[p] == stamp_) {
        ++why.cyclic;
        why.cycle_pre = p;
        skip = true;
        break;
      }
    if (skip) continue;
    for (model::LiteralId p : pre) {
      model::LiteralId by = -1;
      if (pos_mark_[p] != stamp_ && blocked_by(p, &by)) {
        ++why.blocked;
        why.block_pre = p;
        why.blocker = by;
        skip = true;
        // A literal that the tree achieves blocks it (a goal, a fallback's literal, or a sibling
        // precondition that can be achieved): a candidate for a priority increase. A guard does
        // not: it is how things are (on(x,s) for pick(x,s)), not something the tree did.
        for (const Protected& pr : positive_) {
          if (pr.literal != by) continue;
          const bool goal = pr.level == 0;
          const bool achieved = !bt::is_leaf(tree.node(pr.child).kind);
          const bool sibling = pr.level + 1 == static_cast<std::int32_t>(path_.size()) && !is_guard(by);
          if (goal || achieved || sibling) why.blocked_candidates.push_back({a, effect, p, by});
        }
        break;
      }
    }
    if (skip) continue;
    expected_deletes(candidate, holds, deletes_);
    model::LiteralId conflict = -1;
    for (model::LiteralId d : deletes_)
      if (pos_mark_[d] == stamp_ || soft_mark_[d] == stamp_) {
        conflict = d;
        break;
      }
    std::int32_t unmet = 0;
    for (model::LiteralId p : pre)
      if (pos_mark_[p] != stamp_ && !holds(p)) ++unmet;
    std::int32_t harm = 0;
    for (model::LiteralId d : g_.action(a).conditional.empty() ? g_.action(a).del : deletes_)
      harm += analysis_.goal_relevant(d) ? 1 : 0;
    alts_.push_back(Alternative{a, effect, conflict, unmet, harm, static_cast<std::int32_t>(pre.size())});
  }
  std::sort(alts_.begin(), alts_.end(), [](const Alternative& x, const Alternative& y) {
    if ((x.conflict >= 0) != (y.conflict >= 0)) return x.conflict < 0;
    if (x.unmet != y.unmet) return x.unmet < y.unmet;
    if (x.harm != y.harm) return x.harm < y.harm;
    if (x.pre != y.pre) return x.pre < y.pre;
    if (x.action != y.action) return x.action < y.action;
    return x.effect < y.effect;
  });
}

// Dominance: a kept alternative whose (not already guaranteed) preconditions are a subset of
// a later one's always runs first, so the later one's action can never start.
std::vector<Expander::Alternative> Expander::drop_dominated(Pruned& why) {
  std::vector<Alternative> kept;
  bool always = false;  // a kept alternative needs nothing beyond the context
  touched_.clear();
  auto effective = [&](const Alternative& a, std::vector<model::LiteralId>& out) {
    out.clear();
    count(pre_of(a).size() + 1);
    for (model::LiteralId p : pre_of(a))
      if (pos_mark_[p] != stamp_) out.push_back(p);
    std::sort(out.begin(), out.end());
  };
  std::vector<model::LiteralId> eb, ea;
  for (const Alternative& alt : alts_) {
    if (always) {
      ++why.dominated;
      continue;
    }
    effective(alt, eb);
    bool dom = false;
    for (model::LiteralId p : eb) {
      for (std::int32_t k : bucket_[p]) {
        effective(kept[bt::to_index(k)], ea);
        if (std::includes(eb.begin(), eb.end(), ea.begin(), ea.end())) {
          dom = true;
          break;
        }
      }
      if (dom) break;
    }
    if (dom) {
      ++why.dominated;
      continue;
    }
    if (eb.empty()) {
      always = true;
    } else {
      auto& b = bucket_[eb.front()];
      if (b.empty()) touched_.push_back(eb.front());
      b.push_back(static_cast<std::int32_t>(kept.size()));
    }
    kept.push_back(alt);
  }
  for (model::LiteralId l : touched_) bucket_[l].clear();
  return kept;
}

bool Expander::any_clean(const std::vector<Alternative>& kept, const Holds& holds) const {
  for (const Alternative& x : kept)
    if (x.conflict < 0 && viable_now(pre_of(x), -1, holds)) return true;
  return false;
}

// Keeps only achievers the fallback at `fallback` does not have yet (under a condition: the
// action with that condition's literals tested in its branch, or guaranteed here).
void Expander::drop_present(const Tree& tree, std::int32_t fallback, std::vector<Alternative>& kept) const {
  std::vector<std::pair<bt::LeafId, std::vector<model::LiteralId>>> present;  // action, its branch's tests
  for (std::int32_t k : tree.children(fallback)) {
    const std::int32_t act = tree.node(k).kind == NodeKind::Action ? k
                             : bt::is_control(tree.node(k).kind)   ? tree.children(k).back()
                                                                   : -1;
    if (act < 0 || tree.node(act).kind != NodeKind::Action) continue;
    std::vector<model::LiteralId> tests;
    if (act != k)
      for (std::int32_t q : tree.children(k))
        if (tree.node(q).kind == NodeKind::Condition) tests.push_back(tree.node(q).leaf);
    present.emplace_back(tree.node(act).leaf, std::move(tests));
  }
  const auto has = [&](const Alternative& x) {
    for (const auto& [action, tests] : present) {
      if (action != x.action) continue;
      if (x.effect < 0) return true;
      bool all = true;
      for (model::LiteralId l : g_.action(x.action).conditional[bt::to_index(x.effect)].condition)
        all = all && (pos_mark_[l] == stamp_ || contains(tests, l));
      if (all) return true;
    }
    return false;
  };
  kept.erase(std::remove_if(kept.begin(), kept.end(), has), kept.end());
}

const Expander::Requirement& Expander::requirement(model::ActionId action, std::int32_t effect) const {
  const auto key = std::make_pair(action, effect);
  auto it = requirements_.find(key);
  if (it != requirements_.end()) return it->second;
  Requirement r;
  const model::GroundAction& a = g_.action(action);
  r.pre = a.pre;
  if (effect >= 0)
    for (model::LiteralId l : a.conditional[bt::to_index(effect)].condition)
      if (!contains(r.pre, l)) r.pre.push_back(l);
  r.sorted = r.pre;
  std::sort(r.sorted.begin(), r.sorted.end());
  // The action's own order, then the condition's literals in an order of their own: a
  // condition is tested like a precondition, after those (the action's guards stay first).
  r.order = analysis_.precondition_order(action);
  std::vector<model::LiteralId> extra(r.pre.begin() + static_cast<std::ptrdiff_t>(a.pre.size()), r.pre.end());
  if (extra.size() > 1) extra = order_literals(analysis_.threats(), extra, nullptr).order;
  r.order.insert(r.order.end(), extra.begin(), extra.end());
  return requirements_.emplace(key, std::move(r)).first->second;
}

void Expander::candidates_for(model::LiteralId c, std::vector<std::pair<model::ActionId, std::int32_t>>& out) const {
  out.clear();
  const auto& all = g_.achievers_of(c);
  const bool conditional =
      std::any_of(all.begin(), all.end(), [&](model::ActionId a) { return !g_.action(a).conditional.empty(); });
  if (!conditional) {
    for (model::ActionId a : analysis_.candidate_achievers(c)) out.emplace_back(a, -1);
    return;
  }
  // The analysis' static dominance compares actions' own preconditions and deletes, which
  // says nothing of an achiever under a condition; the expander's dominance still applies.
  const Mutexes& m = analysis_.mutexes();
  for (model::ActionId a : all) {
    if (!analysis_.usable(a)) continue;
    const model::GroundAction& act = g_.action(a);
    if (contains(act.add, c)) {
      out.emplace_back(a, -1);
      continue;
    }
    for (std::size_t k = 0; k < act.conditional.size(); ++k) {
      if (!contains(act.conditional[k].add, c)) continue;
      const auto effect = static_cast<std::int32_t>(k);
      const std::vector<model::LiteralId>& pre = requirement(a, effect).pre;
      bool consistent = true;
      for (std::size_t i = act.pre.size(); i < pre.size() && consistent; ++i) {
        consistent = analysis_.reachability().reachable(pre[i]) && !contains(pre, g_.complement_of(pre[i]));
        for (std::size_t j = 0; j < i && consistent; ++j) consistent = !m.mutex(pre[i], pre[j]);
      }
      if (consistent) out.emplace_back(a, effect);
    }
  }
}

void Expander::expected_deletes(const Alternative& alt, const Holds& holds, std::vector<model::LiteralId>& out) const {
  out.clear();
  const model::GroundAction& act = g_.action(alt.action);
  if (act.conditional.empty()) {
    for (model::LiteralId d : act.del)
      if (!contains(act.add, d)) out.push_back(d);
    return;
  }
  const std::vector<model::LiteralId>& sorted =
      alt.effect < 0 ? requirement(alt.action, -1).sorted : requirement(alt.action, alt.effect).sorted;
  const auto required = [&](model::LiteralId l) {
    return l >= 0 && (pos_mark_[l] == stamp_ || std::binary_search(sorted.begin(), sorted.end(), l));
  };
  // A condition literal holds where the action runs when it is required or protected, fails
  // when its complement is, and is otherwise taken as it is now.
  const auto expected = [&](model::LiteralId l) {
    if (required(l)) return true;
    if (required(g_.complement_of(l))) return false;
    return holds(l);
  };
  std::vector<const model::GroundEffect*> fired;
  for (std::size_t k = 0; k < act.conditional.size(); ++k) {
    const model::GroundEffect& e = act.conditional[k];
    bool fires = static_cast<std::int32_t>(k) == alt.effect;
    if (!fires) {
      fires = true;
      for (model::LiteralId l : e.condition) fires = fires && expected(l);
    }
    if (fires) fired.push_back(&e);
  }
  // Deletes first, then adds (model::apply_effects): an atom deleted and added stays.
  const auto added = [&](model::LiteralId d) {
    if (contains(act.add, d)) return true;
    for (const model::GroundEffect* e : fired)
      if (contains(e->add, d)) return true;
    return false;
  };
  const auto take = [&](const std::vector<model::LiteralId>& dels) {
    for (model::LiteralId d : dels)
      if (!added(d) && !contains(out, d)) out.push_back(d);
  };
  take(act.del);
  for (const model::GroundEffect* e : fired) take(e->del);
}

// The conflict's triggers: what blocks a candidate that could then apply, and what each kept
// alternative undoes; true when a priority increase over them changed the tree.
bool Expander::raise_priority(PlanTree& t, std::int32_t node, const std::vector<Alternative>& kept, const Pruned& why,
                              const Holds& holds) {
  std::vector<model::LiteralId> triggers;
  for (const Pruned::BlockedBy& b : why.blocked_candidates)
    if (viable_now(pre_of(Alternative{b.action, b.effect, -1, 0, 0, 0}), b.pre, holds)) triggers.push_back(b.by);
  for (const Alternative& alt : kept) triggers.push_back(alt.conflict);
  std::sort(triggers.begin(), triggers.end());
  triggers.erase(std::unique(triggers.begin(), triggers.end()), triggers.end());
  return !triggers.empty() && increase_priority(t, node, triggers);
}

std::string Expander::why_dead(model::LiteralId c, const Pruned& why, bool extending) const {
  const auto& name = [&](model::LiteralId l) -> const std::string& { return g_.literal_name(l); };
  if (g_.achievers_of(c).empty()) return g_.why_no_achiever(c);
  if (why.unusable == g_.achievers_of(c).size()) return "no action that adds it can ever apply";
  if (why.blocked > 0)
    return "every achiever that could apply there needs " + name(why.block_pre) + ", which cannot hold while " +
           name(why.blocker) + " does (" + analysis_.mutexes().explain(why.block_pre, why.blocker, g_) + ")";
  if (why.cycle_pre >= 0)
    return "every achiever needs " + name(why.cycle_pre) + ", which is itself being achieved above it" +
           (analysis_.cycles().same_cycle(c, why.cycle_pre)
                ? " (an expansion cycle: both lie in one strong component of the literal/achiever graph)"
                : " (it does not hold there)");
  if (extending) return "every achiever that can apply there is already an alternative";
  return "no achiever can apply there";
}

// The children of Fallback(c, Sequence(pre..., a), ...): c, then one branch per alternative.
std::vector<Tree> Expander::branches(model::LiteralId c, const std::vector<Alternative>& kept) const {
  std::vector<Tree> children;
  children.reserve(kept.size() + 1);
  children.push_back(Tree::make_leaf(Node::condition(c)));
  std::vector<model::LiteralId> guards, rest;
  for (const Alternative& alt : kept) {
    guards.clear();
    rest.clear();
    for (model::LiteralId p :
         alt.effect < 0 ? analysis_.precondition_order(alt.action) : requirement(alt.action, alt.effect).order) {
      if (pos_mark_[p] == stamp_) continue;  // guaranteed here
      (is_guard(p) ? guards : rest).push_back(p);
    }
    if (guards.empty() && rest.empty()) {
      children.push_back(Tree::make_leaf(Node::action(alt.action)));
      continue;
    }
    std::vector<Tree> seq;
    for (model::LiteralId p : guards) seq.push_back(Tree::make_leaf(Node::condition(p)));
    for (model::LiteralId p : rest) seq.push_back(Tree::make_leaf(Node::condition(p)));
    seq.push_back(Tree::make_leaf(Node::action(alt.action)));
    children.push_back(Tree::make_control(NodeKind::Sequence, seq));
  }
  return children;
}

// The condition at `node` replaced by the fallback, or (extending the fallback at `extend`)
// the branches appended to it; TooBig beyond max_nodes.
ExpandOutcome Expander::insert_branches(PlanTree& t, std::int32_t node, std::int32_t extend,
                                        const std::vector<Tree>& children, std::size_t max_nodes, std::size_t guarded) {
  if (extend >= 0) {
    std::size_t added = 0;
    for (std::size_t k = 1; k < children.size(); ++k) added += children[k].size();
    if (t.tree.size() + added > max_nodes) return ExpandOutcome::TooBig;
    for (std::size_t k = 1; k < children.size(); ++k)
      t.insert_child(extend, t.tree.child_count(extend), children[k], std::vector<std::uint8_t>(children[k].size(), 0));
    return ExpandOutcome::Expanded;
  }
  Tree sub = Tree::make_control(NodeKind::Fallback, children);
  if (t.tree.size() + sub.size() - 1 > max_nodes) return ExpandOutcome::TooBig;
  std::vector<std::uint8_t> flags(sub.size(), 0);
  flags[1] = 1;
  // An opportunistic alternative applies where it applies: its conditions are never expanded.
  std::size_t at = 1 + children[0].size();
  for (std::size_t k = 1; k <= guarded; ++k) {
    for (std::size_t i = at; i < at + children[k].size(); ++i)
      if (sub[i].kind == NodeKind::Condition) flags[i] = 1;
    at += children[k].size();
  }
  t.replace(node, sub, flags);
  return ExpandOutcome::Expanded;
}

// The paper's IncreasePriority, generalised. The branch of q's Sequence that needs to undo the
// protected literal q (the branch being expanded) gets a higher priority than q, in the first
// of these forms that is valid:
//  1. the whole branch moves before q (the paper's move);
//  2. q moves after the branch (the same priority change, when something between q and the
//     branch must stay before the branch);
//  3. a condition l inside the branch is required before q, guarded by the literals above it
//     on the path: Fallback(L1, ..., Lj, l) -- "unless the branch's goal (or a subgoal on the
//     way) holds already, l first". For the Sussman anomaly: f( on(a,b) holding(a) clear(a) )
//     goes before on(b,c), so c leaves a before b is stacked on it. The guard makes the
//     requirement vacuous once the branch's goal holds, so later goals may break l.
// Valid: nothing that ends up after the moved part (and before the branch's goal) breaks it or
// is blocked while it holds (ThreatModel), and no earlier move is undone (decided_). Moves 1
// and 2 change contexts, so the expansions they touch are collapsed and re-expanded.
bool Expander::increase_priority(PlanTree& t, std::int32_t node, const std::vector<model::LiteralId>& triggers) {
  const ThreatModel& threats = analysis_.threats();
  // Innermost owner first: the smallest change.
  std::vector<Protected> qs;
  for (const Protected& pr : positive_)
    if (std::find(triggers.begin(), triggers.end(), pr.literal) != triggers.end()) qs.push_back(pr);
  std::sort(qs.begin(), qs.end(), [](const Protected& a, const Protected& b) { return a.level > b.level; });
  // Two passes: first a move that nothing after it can break even through a precondition
  // (strict); failing that, one that nothing after it breaks directly. The current order is a
  // dead end either way, and decided_ keeps a relaxed move from being undone (no oscillation).
  for (int pass = 0; pass < 2; ++pass)
    for (const Protected& q : qs) {
      const std::int32_t s = q.owner;
      const auto lvl = static_cast<std::size_t>(q.level);
      const std::int32_t m = path_pos_[lvl];                                    // position of the branch in the owner
      const bt::IdVector<std::int32_t, std::int32_t> kids(t.tree.children(s));  // by child position
      bt::IdVector<model::LiteralId, std::int32_t> lits;
      for (std::int32_t k : kids) lits.push_back(guarded_literal(t.tree, g_, k));
      const model::LiteralId ql = q.literal;
      const auto fine_after = [&](model::LiteralId h, model::LiteralId l) {  // h achieved after l is held
        return h < 0 || h == l ||
               (!threats.breaks(h, l, nullptr, pass == 1) && !threats.blocked_while(h, l) &&
                decided_.count({h, l}) == 0);
      };
      const std::int32_t branch = kids[m];
      const model::LiteralId bl = lits[m];
      // 1. The whole branch before q.
      if (bl >= 0) {
        bool ok = true;
        for (std::int32_t k = q.position; k < m && ok; ++k) ok = fine_after(lits[k], bl);
        if (ok) {
          for (std::int32_t k = q.position; k < m; ++k)
            if (lits[k] >= 0) decided_.insert({bl, lits[k]});
          t.erase(branch);
          t.insert_child(s, q.position, Tree::make_leaf(Node::condition(bl)), {0});
          for (std::int32_t k = q.position + 1; k <= m; ++k) collapse(t, t.child_at(s, k));
          ++stats_.conflicts_resolved;
          return true;
        }
        // 2. q after the branch.
        bool later = true;
        for (std::int32_t k = q.position + 1; k <= m && later; ++k) {
          const model::LiteralId h = lits[k];
          later = h < 0 || (!threats.breaks(ql, h, nullptr, pass == 1) && !threats.blocked_while(ql, h) &&
                            decided_.count({ql, h}) == 0);
        }
        if (later) {
          for (std::int32_t k = q.position + 1; k <= m; ++k)
            if (lits[k] >= 0) decided_.insert({lits[k], ql});
          t.erase(q.child);
          t.insert_child(s, m, Tree::make_leaf(Node::condition(ql)), {0});
          for (std::int32_t k = q.position; k < m; ++k) collapse(t, t.child_at(s, k));
          ++stats_.conflicts_resolved;
          return true;
        }
      }
      // 3. A guarded requirement from inside the branch, top-down.
      std::vector<std::int32_t> cands;
      for (std::size_t k = lvl + 2; k < path_.size(); ++k) cands.push_back(path_[k]);
      cands.push_back(node);
      std::vector<model::LiteralId> guards;
      if (bl >= 0) guards.push_back(bl);
      for (std::int32_t x : cands) {
        const model::LiteralId l = guarded_literal(t.tree, g_, x);
        if (l < 0) continue;
        if (std::find(guards.begin(), guards.end(), l) != guards.end()) continue;
        // While the requirement is active (no guard holds) l holds, so whatever is achieved
        // before the branch's goal -- the literals between q and the branch, and the branch's
        // own literal -- needs an achiever whose preconditions are compatible with l, or are
        // guards (holding(x) guards clear(x): holding x ends the requirement).
        const auto compatible = [&](model::LiteralId h) {
          if (h < 0) return true;
          for (model::ActionId a : analysis_.candidate_achievers(h)) {
            bool fine = true;
            for (model::LiteralId p : g_.action(a).pre)
              if (analysis_.mutexes().mutex(p, l) && std::find(guards.begin(), guards.end(), p) == guards.end()) {
                fine = false;
                break;
              }
            if (fine) return true;
          }
          return false;
        };
        bool ok = !guards.empty() && decided_.count({l, ql}) == 0 && compatible(bl);
        for (std::int32_t k = q.position; k < m && ok; ++k) {
          const model::LiteralId h = lits[k];
          ok = h < 0 ||
               (compatible(h) && (pass == 1 || !threats.breaks(h, l, nullptr, true)) && decided_.count({h, l}) == 0);
        }
        if (ok) {
          for (std::int32_t k = q.position; k < m; ++k)
            if (lits[k] >= 0) decided_.insert({l, lits[k]});
          std::vector<Tree> alts;
          for (model::LiteralId gl : guards) alts.push_back(Tree::make_leaf(Node::condition(gl)));
          alts.push_back(Tree::make_leaf(Node::condition(l)));
          std::vector<std::uint8_t> flags(alts.size() + 1, 1);
          flags[0] = 0;
          flags.back() = 0;
          t.insert_child(s, q.position, Tree::make_control(NodeKind::Fallback, alts), flags);
          ++stats_.conflicts_resolved;
          return true;
        }
        guards.push_back(l);
      }
    }
  return false;
}

}  // namespace btforge::planner
