#include "btforge/planner/search/plan_tree.hpp"

#include <algorithm>
#include <cstdint>
#include <optional>

#include "btforge/bt/tree_parse.hpp"

#include "btforge/model/axioms.hpp"
#include "btforge/model/effects.hpp"

namespace btforge::planner {

std::vector<std::vector<model::LiteralId>> regress_plan(const model::Grounded& g,
                                                        const std::vector<model::LiteralId>& goal,
                                                        const std::vector<model::ActionId>& plan) {
  return regress_plan_with(g, goal, plan, [](std::size_t, const std::vector<model::LiteralId>& r) { return r; });
}

std::vector<std::vector<model::LiteralId>> regress_plan_with(const model::Grounded& g,
                                                             const std::vector<model::LiteralId>& goal,
                                                             const std::vector<model::ActionId>& plan,
                                                             const RegressionExpand& expand,
                                                             const std::vector<model::State>* states) {
  std::vector<std::vector<model::LiteralId>> r(plan.size() + 1);
  std::vector<model::LiteralId> cur = goal;
  std::sort(cur.begin(), cur.end());
  cur.erase(std::unique(cur.begin(), cur.end()), cur.end());
  r[plan.size()] = cur;
  model::GroundAction fired;
  for (std::size_t i = plan.size(); i-- > 0;) {
    const model::GroundAction* act = &g.action(plan[i]);
    // Conditional effects kept native: the action as it is in the plan's state.
    if (!act->conditional.empty() && states != nullptr) {
      fired = model::as_fired(g, plan[i], (*states)[i]);
      act = &fired;
    }
    const model::GroundAction& a = *act;
    std::vector<model::LiteralId> prev;
    for (model::LiteralId l : expand(i, cur))
      if (std::find(a.add.begin(), a.add.end(), l) == a.add.end()) prev.push_back(l);
    prev.insert(prev.end(), a.pre.begin(), a.pre.end());
    std::sort(prev.begin(), prev.end());
    prev.erase(std::unique(prev.begin(), prev.end()), prev.end());
    r[i] = prev;
    cur.swap(prev);
  }
  return r;
}

namespace {

constexpr int kMaxBudget = static_cast<int>(kPlanTreeMaxDepth);
// Steps a chain holds at most, and R_j a guard lists side by side at most: longer ranges are
// halved, so a literal that holds over a long run of steps is tested at O(log n) places.
constexpr std::size_t kChainSteps = 8;
constexpr std::size_t kFlatGuard = 4;

bt::Tree condition(model::LiteralId l) { return bt::Tree::make_leaf(bt::Node::condition(l)); }

// A Sequence over `kids`, or the one kid itself.
bt::Tree seq(std::vector<bt::Tree> kids) {
  return kids.size() == 1 ? std::move(kids.front()) : bt::Tree::make_control(bt::NodeKind::Sequence, kids);
}

// Appends `t` to the children of a `kind` node, splicing its children in when it is a `kind`
// node itself (memoryless Sequences and Fallbacks are associative).
void append(std::vector<bt::Tree>& out, bt::Tree t, bt::NodeKind kind) {
  if (t[0].kind != kind) {
    out.push_back(std::move(t));
    return;
  }
  for (std::int32_t c : t.children(0)) out.push_back(t.subtree(c));
}

class Builder {
 public:
  // `retest`: literals tested again wherever an R_j needs them (derived ones, which a step can
  // make false without deleting them).
  Builder(const std::vector<std::vector<model::LiteralId>>& r, const std::vector<model::ActionId>& plan,
          const std::vector<model::LiteralId>& retest)
      : r_(r), plan_(plan), run_end_(r.size()) {
    model::LiteralId top = -1;
    for (const auto& set : r)
      for (model::LiteralId l : set) top = std::max(top, l);
    tested_.assign(static_cast<std::size_t>(top + 1), 0);
    // run_end_[j][k]: the last step e such that R_j[k] is in every R_i, j <= i <= e.
    bt::IdVector<std::size_t, model::LiteralId> seen_at(tested_.size(), SIZE_MAX), end_of(tested_.size(), 0);
    for (std::size_t j = r.size(); j-- > 0;) {
      run_end_[j].resize(r[j].size());
      for (std::size_t k = 0; k < r[j].size(); ++k) {
        const model::LiteralId l = r[j][k];
        run_end_[j][k] = seen_at[l] == j + 1 ? end_of[l] : j;
        seen_at[l] = j;
        end_of[l] = run_end_[j][k];
      }
    }
    bt::IdVector<char, model::LiteralId> again(tested_.size(), 0);
    for (model::LiteralId l : retest)
      if (again.contains(l)) again[l] = 1;
    for (std::size_t j = 0; j < r.size(); ++j)
      for (std::size_t k = 0; k < r[j].size(); ++k)
        if (again[r[j][k]]) run_end_[j][k] = j;
  }

  // The children of a Sequence that behaves as Achieve(x, y): Success once R_y holds;
  // otherwise it runs the action of the latest step j in [x, y) whose R_j holds and, when that
  // action returns Success, goes on to the next step in the same tick; Failure when no R_j
  // (x <= j <= y) holds or the action failed. Conditions the caller tested (marked) are left
  // out: they hold while this runs, as a step's action never deletes a literal of a later R.
  void achieve(std::size_t x, std::size_t y, int budget, std::vector<bt::Tree>& out) {
    const std::vector<model::LiteralId> common = mark_common(x, y);
    for (model::LiteralId l : common) out.push_back(condition(l));
    const std::size_t steps = y - x;
    const std::size_t cap = chain_capacity(budget);
    if ((steps <= cap && (steps <= kChainSteps || cheap_chain(x, y))) || budget < 6) {
      if (auto c = chain(x, y)) out.push_back(std::move(*c));
    } else {
      // Sequence( Fallback(Holds(m..y), Achieve(x, m)), Achieve(m, y) ) with the right part's
      // children spliced in: the guard sends a state already in [m, y] to the right part, and
      // the left part's Success (R_m holds) continues into it within the tick. Halved, unless
      // the last steps make a cheap chain that adds few conditions of its own (the R_j share
      // little): then that chain is the right part, and the guard lists only its R_j.
      std::size_t m = x + (steps + 1) / 2;
      if (peel_) {
        const std::size_t tail = std::min(cap, steps - 1);
        if (tail > kChainSteps && count_common(y - tail, y) <= tail / 2 && cheap_chain_marked(y - tail, y))
          m = y - tail;
      }
      std::optional<bt::Tree> guard = holds(m, y, budget - 2);
      if (guard) {
        std::vector<bt::Tree> left;
        achieve(x, m, budget - 2, left);
        // An empty left part always succeeds, and so would the guard's Fallback.
        if (!left.empty())
          out.push_back(bt::Tree::make_control(bt::NodeKind::Fallback, {std::move(*guard), seq(std::move(left))}));
      }  // else some R_j of the right part holds whenever the tested conditions do
      achieve(m, y, budget, out);
    }
    unmark(common);
  }

 private:
  static std::size_t chain_capacity(int budget) { return budget < 3 ? 0 : static_cast<std::size_t>((budget - 2) / 2); }

  // Whether the chain over [x, y] tests at most two conditions per step besides those tested.
  bool cheap_chain(std::size_t x, std::size_t y) const {
    std::size_t total = 0;
    for (std::size_t j = x; j <= y; ++j)
      for (model::LiteralId l : r_[j]) total += tested_[l] ? 0 : 1;
    return total <= 2 * (y - x + 1);
  }
  // The same with the conditions common to [x, y] tested first, as achieve() does.
  bool cheap_chain_marked(std::size_t x, std::size_t y) {
    const std::vector<model::LiteralId> common = mark_common(x, y);
    const bool cheap = cheap_chain(x, y);
    unmark(common);
    return cheap;
  }
  std::size_t count_common(std::size_t x, std::size_t y) const {
    std::size_t n = 0;
    for (std::size_t k = 0; k < r_[x].size(); ++k) n += run_end_[x][k] >= y && !tested_[r_[x][k]] ? 1 : 0;
    return n;
  }

  // The literals in every R_j, x <= j <= y, that are not tested yet; marks them tested.
  std::vector<model::LiteralId> mark_common(std::size_t x, std::size_t y) {
    std::vector<model::LiteralId> out;
    for (std::size_t k = 0; k < r_[x].size(); ++k) {
      const model::LiteralId l = r_[x][k];
      if (run_end_[x][k] < y || tested_[l]) continue;
      tested_[l] = 1;
      out.push_back(l);
    }
    return out;
  }
  void unmark(const std::vector<model::LiteralId>& ls) {
    for (model::LiteralId l : ls) tested_[l] = 0;
  }
  // R_j's conditions not tested yet.
  std::vector<bt::Tree> residual(std::size_t j) const {
    std::vector<bt::Tree> out;
    for (model::LiteralId l : r_[j])
      if (!tested_[l]) out.push_back(condition(l));
    return out;
  }
  bool holds_already(std::size_t j) const {
    return std::all_of(r_[j].begin(), r_[j].end(), [&](model::LiteralId l) { return tested_[l] != 0; });
  }

  // Success exactly when some R_j, x <= j <= y, holds; nullopt when one always does (its
  // untested part is empty).
  std::optional<bt::Tree> holds(std::size_t x, std::size_t y, int budget) {
    const std::vector<model::LiteralId> common = mark_common(x, y);
    std::vector<bt::Tree> options;
    bool always = false;
    if (y - x + 1 <= kFlatGuard || budget < 6) {
      for (std::size_t j = y + 1; j-- > x && !always;) {
        if (holds_already(j))
          always = true;
        else
          options.push_back(seq(residual(j)));
      }
    } else {
      const std::size_t m = x + (y - x + 1) / 2;
      for (const auto& [a, b] : {std::pair{m, y}, std::pair{x, m - 1}}) {
        std::optional<bt::Tree> part = holds(a, b, budget - 2);
        if (!part) {
          always = true;
          break;
        }
        append(options, std::move(*part), bt::NodeKind::Fallback);
      }
    }
    std::vector<bt::Tree> kids;
    for (model::LiteralId l : common) kids.push_back(condition(l));
    unmark(common);
    if (!always) {
      bt::Tree any =
          options.size() == 1 ? std::move(options.front()) : bt::Tree::make_control(bt::NodeKind::Fallback, options);
      append(kids, std::move(any), bt::NodeKind::Sequence);
    }
    if (kids.empty()) return std::nullopt;
    return seq(std::move(kids));
  }

  // Fallback(R_y, Sequence(Achieve(x, y - 1), a_{y-1})), unrolled: each step's action sits
  // right after the subtree that makes its R hold, so its Success reaches the next step. Steps
  // before the latest R_k that always holds are left out; nullopt when R_y always holds.
  std::optional<bt::Tree> chain(std::size_t x, std::size_t y) const {
    std::size_t from = x;
    for (std::size_t k = x; k <= y; ++k)
      if (holds_already(k)) from = k;
    if (from == y) return std::nullopt;
    std::vector<bt::Tree> first = residual(from);
    first.push_back(bt::Tree::make_leaf(bt::Node::action(plan_[from])));
    bt::Tree t = bt::Tree::make_control(bt::NodeKind::Fallback, {seq(residual(from + 1)), seq(std::move(first))});
    for (std::size_t k = from + 1; k < y; ++k) {
      bt::Tree body =
          bt::Tree::make_control(bt::NodeKind::Sequence, {t, bt::Tree::make_leaf(bt::Node::action(plan_[k]))});
      t = bt::Tree::make_control(bt::NodeKind::Fallback, {seq(residual(k + 1)), body});
    }
    return t;
  }

  const std::vector<std::vector<model::LiteralId>>& r_;
  const std::vector<model::ActionId>& plan_;
  std::vector<std::vector<std::size_t>> run_end_;
  bt::IdVector<char, model::LiteralId> tested_;

 public:
  // Whether achieve() may cut a range into a long cheap chain and the rest, which makes the
  // tree deeper (the rest is cut again one level down).
  bool peel_ = true;
};

}  // namespace

bt::Tree tree_from_plan(const model::Grounded& g, const std::vector<model::LiteralId>& goal,
                        const std::vector<model::ActionId>& plan, const model::State* init) {
  const auto r = !model::has_derived(g) && !model::has_conditional(g) ? regress_plan(g, goal, plan)
                 : init != nullptr                                    ? regress_plan_derived(g, *init, goal, plan)
                                   : regress_plan_derived(g, model::initial_state(g), goal, plan);
  // A step whose R_j is empty always applies, so nothing before it is ever needed.
  std::size_t lo = 0;
  for (std::size_t j = 0; j < r.size(); ++j)
    if (r[j].empty()) lo = j;
  // An empty goal is an empty Sequence (Success); an empty plan checks the goal.
  if (r[lo].empty() && lo == plan.size()) return bt::Tree::make_control(bt::NodeKind::Sequence, {});
  std::vector<model::LiteralId> retest = g.axiom_tables.derived;
  for (model::LiteralId l : g.axiom_tables.negated)
    if (l >= 0) retest.push_back(l);
  Builder builder(r, plan, retest);
  std::vector<bt::Tree> kids;
  builder.achieve(lo, plan.size(), kMaxBudget, kids);
  bt::Tree tree = seq(std::move(kids));
  if (static_cast<std::size_t>(tree.depth()) <= kPlanTreeMaxDepth) return tree;
  // Cheap chains cut off one after the other went too deep: halve every range instead.
  builder.peel_ = false;
  kids.clear();
  builder.achieve(lo, plan.size(), kMaxBudget, kids);
  return seq(std::move(kids));
}

bool fits_as_last_branch(const bt::Tree& fallback) {
  return static_cast<std::size_t>(fallback.depth()) + 1 <= bt::kMaxXmlTreeDepth;
}

}  // namespace btforge::planner
