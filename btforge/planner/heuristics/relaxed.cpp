#include "btforge/planner/heuristics/relaxed.hpp"

#include <algorithm>
#include <functional>

namespace btforge::planner {

namespace {
bool bit(const std::uint64_t* s, model::LiteralId l) {
  return (s[bt::to_index(l) >> 6] >> (bt::to_index(l) & 63)) & 1U;
}
// Sums of action costs (IPC costs reach 10^5 and more) stop short of kInfinite, which means a
// dead end.
int saturated_add(int a, int b) {
  constexpr int kCap = RelaxedHeuristic::kInfinite - 1;
  return a >= kCap - b ? kCap : a + b;
}
}  // namespace

void RelaxedHeuristic::use_action_costs(bool on) {
  costed_ = on;
  if (!on || !step_cost_.empty()) return;
  step_cost_.resize(actions_.size());
  for (std::size_t k = 0; k < actions_.size(); ++k) {
    const int c = g_.action(actions_[k]).cost;
    step_cost_[k] = std::clamp(c, 0, kInfinite / 2) + 1;
  }
}

RelaxedHeuristic::RelaxedHeuristic(const model::Grounded& grounded, std::vector<model::LiteralId> goal,
                                   const std::vector<char>& usable)
    : g_(grounded), goal_(std::move(goal)) {
  std::sort(goal_.begin(), goal_.end());
  goal_.erase(std::unique(goal_.begin(), goal_.end()), goal_.end());
  const std::size_t n = g_.literal_count();
  needed_by_.resize(n);
  for (std::size_t a = 0; a < g_.action_count(); ++a) {
    if (!usable.empty() && !usable[a]) continue;
    const auto k = static_cast<std::int32_t>(actions_.size());
    actions_.push_back(static_cast<model::ActionId>(a));
    if (g_.actions[a].pre.empty()) no_pre_.push_back(k);
    for (model::LiteralId p : g_.actions[a].pre) needed_by_[p].push_back(k);
  }
  // Derived predicates: each ground rule is one more relaxed action, of cost 0, after the
  // actions; a negated derived literal counts as reached at once (an optimistic relaxation).
  real_ = actions_.size();
  for (std::size_t x = 0; x < g_.axioms.size(); ++x) {
    const auto k = static_cast<std::int32_t>(real_ + x);
    axiom_add_.push_back({g_.axioms[x].head});
    if (g_.axioms[x].body.empty()) no_pre_.push_back(k);
    for (model::LiteralId p : g_.axioms[x].body) needed_by_[p].push_back(k);
  }
  rules_end_ = real_ + g_.axioms.size();
  for (std::size_t k = 0; k < real_; ++k) {
    const model::GroundAction& act = g_.action(actions_[k]);
    for (const model::GroundEffect& e : act.conditional) {
      if (e.add.empty()) continue;  // deletes only: nothing to reach
      std::vector<model::LiteralId> pre = act.pre;
      for (model::LiteralId c : e.condition)
        if (std::find(pre.begin(), pre.end(), c) == pre.end()) pre.push_back(c);
      const auto j = static_cast<std::int32_t>(rules_end_ + effect_pre_.size());
      if (pre.empty()) no_pre_.push_back(j);
      for (model::LiteralId p : pre) needed_by_[p].push_back(j);
      effect_pre_.push_back(std::move(pre));
      effect_add_.push_back(&e.add);
      effect_owner_.push_back(static_cast<std::int32_t>(k));
    }
  }
  count_ = rules_end_ + effect_pre_.size();
  for (std::size_t l = 0; l < n; ++l)
    if (g_.literals[l].negated && g_.domain->predicate(g_.literals[l].predicate).derived)
      always_.push_back(static_cast<model::LiteralId>(l));
  adders_.resize(n);
  for (std::size_t k = 0; k < count_; ++k)
    for (model::LiteralId q : add_of(k)) adders_[q].push_back(static_cast<std::int32_t>(k));
  lit_cost_.assign(n, kInfinite);
  supporter_.assign(n, -1);
  goal_mark_.assign(n, 0);
  plan_mark_.assign(count_, 0);
  act_cost_.assign(count_, 0);
  unsat_.assign(count_, 0);
  for (model::LiteralId l : goal_) goal_mark_[l] = 1;
}

int RelaxedHeuristic::explore(const std::uint64_t* state, bool use_max) {
  std::fill(lit_cost_.begin(), lit_cost_.end(), kInfinite);
  std::fill(supporter_.begin(), supporter_.end(), -1);
  for (std::size_t k = 0; k < count_; ++k) {
    unsat_[k] = static_cast<int>(pre_of(k).size());
    act_cost_[k] = 0;
  }
  heap_.clear();
  // Heap steps cost about log2 of its size; the resets below are cheap sweeps.
  const auto log2_size = [&] { return static_cast<std::uint64_t>(64 - __builtin_clzll(heap_.size() | 1)); };
  work_ += (count_ + g_.literal_count()) / 4;
  const auto push = [&](model::LiteralId l, int c, std::int32_t by) {
    ++work_;
    if (c >= lit_cost_[l]) return;
    lit_cost_[l] = c;
    supporter_[l] = by;
    work_ += log2_size();
    heap_.emplace_back(c, l);
    std::push_heap(heap_.begin(), heap_.end(), std::greater<>());
  };
  const auto fire = [&](std::int32_t k) {
    const std::size_t ks = bt::to_index(k);
    const int c = use_max ? act_cost_[ks] + (is_rule(ks) ? 0 : 1) : saturated_add(act_cost_[ks], step_cost(ks));
    for (model::LiteralId q : add_of(ks)) push(q, c, k);
  };
  for (std::size_t l = 0; l < g_.literal_count(); ++l)
    if (bit(state, static_cast<model::LiteralId>(l))) push(static_cast<model::LiteralId>(l), 0, -1);
  for (model::LiteralId l : always_) push(l, 0, -1);
  for (std::int32_t k : no_pre_) fire(k);
  std::size_t goals_left = 0;
  for (model::LiteralId l : goal_) goals_left += goal_mark_[l] == 1 ? 1 : 0;
  // Settled goal literals are marked 2 until the end (a goal listed twice counts once).
  while (!heap_.empty() && goals_left > 0) {
    work_ += 2 * log2_size();  // a pop sifts down: about twice a push's comparisons
    std::pop_heap(heap_.begin(), heap_.end(), std::greater<>());
    const auto [c, l] = heap_.back();
    heap_.pop_back();
    if (c > lit_cost_[l]) continue;  // stale entry
    if (goal_mark_[l] == 1) {
      goal_mark_[l] = 2;
      --goals_left;
    }
    work_ += needed_by_[l].size();
    for (std::int32_t k : needed_by_[l]) {
      int& ac = act_cost_[bt::to_index(k)];
      ac = use_max ? std::max(ac, c) : saturated_add(ac, c);
      if (--unsat_[bt::to_index(k)] == 0) fire(k);
    }
  }
  int total = 0;
  for (model::LiteralId l : goal_) {
    auto& m = goal_mark_[l];
    if (m == 2) m = 1;
    const int c = lit_cost_[l];
    if (c == kInfinite) total = kInfinite;
    if (total == kInfinite) continue;
    total = use_max ? std::max(total, c) : saturated_add(total, c);
  }
  return total;
}

int RelaxedHeuristic::hmax(const std::uint64_t* state) { return explore(state, true); }

int RelaxedHeuristic::ff(const std::uint64_t* state, std::vector<model::ActionId>* helpful) {
  if (helpful) helpful->clear();
  if (explore(state, false) == kInfinite) return kInfinite;
  // Relaxed plan: the best supporters of the goal literals, backwards through their
  // preconditions; each action counted once.
  std::fill(plan_mark_.begin(), plan_mark_.end(), 0);
  work_ += plan_mark_.size() / 4;
  stack_.assign(goal_.begin(), goal_.end());
  int h = 0;
  plan_actions_ = 0;
  while (!stack_.empty()) {
    const model::LiteralId l = stack_.back();
    stack_.pop_back();
    const std::int32_t k = supporter_[l];
    if (k < 0 || plan_mark_[bt::to_index(k)]) continue;  // holds now, or counted
    const std::size_t ks = bt::to_index(k);
    plan_mark_[ks] = 1;
    h = saturated_add(h, step_cost(ks));
    const std::int32_t o = owner(ks);
    plan_actions_ += o >= 0 ? 1 : 0;
    bool applicable = true;
    for (model::LiteralId p : pre_of(ks)) {
      if (supporter_[p] >= 0) applicable = false;
      stack_.push_back(p);
    }
    if (helpful && applicable && o >= 0) {
      const model::ActionId a = actions_[bt::to_index(o)];
      // An action and its effects may all be in the plan: listed once.
      if (effect_pre_.empty() || std::find(helpful->begin(), helpful->end(), a) == helpful->end())
        helpful->push_back(a);
    }
  }
  return h;
}

int RelaxedHeuristic::lmcut(const std::uint64_t* state, std::uint64_t max_work) {
  const std::size_t n = g_.literal_count(), m = count_;
  const auto kInit = static_cast<std::int32_t>(n);  // kInit: the state's facts and empty preconditions
  std::vector<int> cost(m, 1), pre_max(m);
  bt::IdVector<int, model::LiteralId> hm(n + 1);  // and kInit
  std::fill(cost.begin() + static_cast<std::ptrdiff_t>(real_), cost.begin() + static_cast<std::ptrdiff_t>(rules_end_),
            0);                      // the rules are free
  std::vector<std::int32_t> pcf(m);  // precondition choice: the costliest precondition (h_max)
  bt::IdVector<std::uint8_t, model::LiteralId> zone(n, 0), seen(n + 1, 0);
  std::vector<std::int32_t> goal_pcf(1), todo, cut;
  bt::IdVector<std::vector<std::int32_t>, model::LiteralId> by_pcf(n + 1);
  std::uint64_t work = 0;
  int total = 0;
  for (;;) {
    // h_max with the current costs, remembering each action's costliest precondition.
    std::fill(hm.begin(), hm.end(), kInfinite);
    hm[kInit] = 0;
    for (std::size_t k = 0; k < m; ++k) {
      unsat_[k] = static_cast<int>(pre_of(k).size());
      pre_max[k] = 0;
      pcf[k] = kInit;
    }
    heap_.clear();
    const auto push = [&](model::LiteralId l, int c) {
      if (c >= hm[l]) return;
      hm[l] = c;
      heap_.emplace_back(c, l);
      std::push_heap(heap_.begin(), heap_.end(), std::greater<>());
    };
    const auto fire = [&](std::size_t k) {
      for (model::LiteralId q : add_of(k)) push(q, pre_max[k] + cost[k]);
    };
    for (std::size_t l = 0; l < n; ++l)
      if (bit(state, static_cast<model::LiteralId>(l))) push(static_cast<model::LiteralId>(l), 0);
    for (model::LiteralId l : always_) push(l, 0);
    for (std::int32_t k : no_pre_) fire(bt::to_index(k));
    while (!heap_.empty()) {
      std::pop_heap(heap_.begin(), heap_.end(), std::greater<>());
      const auto [c, l] = heap_.back();
      heap_.pop_back();
      if (c > hm[l]) continue;
      for (std::int32_t k : needed_by_[l]) {
        const std::size_t ks = bt::to_index(k);
        if (c >= pre_max[ks]) pre_max[ks] = c, pcf[ks] = l;
        if (--unsat_[ks] == 0) fire(ks);
      }
    }
    work += m + n;
    int goal_cost = 0;
    goal_pcf[0] = kInit;
    for (model::LiteralId l : goal_) {
      const int c = hm[l];
      if (c == kInfinite) return kInfinite;
      if (c >= goal_cost) goal_cost = c, goal_pcf[0] = l;
    }
    if (goal_cost == 0) return total;
    if (work > max_work) return -1;
    // The goal zone: facts from which a zero-cost path of the justification graph reaches the goal.
    std::fill(zone.begin(), zone.end(), 0);
    todo.assign(1, goal_pcf[0]);
    zone[goal_pcf[0]] = 1;
    while (!todo.empty()) {
      const model::LiteralId q = todo.back();
      todo.pop_back();
      for (std::int32_t k : adders_[q]) {
        const std::size_t ks = bt::to_index(k);
        if (unsat_[ks] != 0 || cost[ks] != 0 || pcf[ks] == kInit) continue;
        const model::LiteralId p = pcf[ks];
        if (!zone[p]) zone[p] = 1, todo.push_back(p);
      }
    }
    // Forward from the state without entering the zone; actions crossing into it are the cut.
    for (auto& v : by_pcf) v.clear();
    for (std::size_t k = 0; k < m; ++k)
      if (unsat_[k] == 0) by_pcf[pcf[k]].push_back(static_cast<std::int32_t>(k));
    std::fill(seen.begin(), seen.end(), 0);
    todo.assign(1, kInit);
    seen[kInit] = 1;
    for (model::LiteralId l = 0; l < kInit; ++l)
      if (bit(state, l)) seen[l] = 1, todo.push_back(l);
    for (model::LiteralId l : always_)
      if (!seen[l]) seen[l] = 1, todo.push_back(l);
    cut.clear();
    while (!todo.empty()) {
      const model::LiteralId f = todo.back();
      todo.pop_back();
      for (std::int32_t k : by_pcf[f]) {
        bool crosses = false;
        for (model::LiteralId q : add_of(bt::to_index(k))) {
          if (zone[q])
            crosses = true;
          else if (!seen[q])
            seen[q] = 1, todo.push_back(q);
        }
        if (crosses) cut.push_back(k);
      }
    }
    std::sort(cut.begin(), cut.end());
    cut.erase(std::unique(cut.begin(), cut.end()), cut.end());
    int least = kInfinite;
    for (std::int32_t k : cut) least = std::min(least, cost[bt::to_index(k)]);
    if (cut.empty() || least <= 0) return total;  // cannot happen with h_max > 0; stay admissible
    total += least;
    for (std::int32_t k : cut) cost[bt::to_index(k)] -= least;
  }
}

}  // namespace btforge::planner
