#include "btforge/planner/search/plan_tree.hpp"

#include <algorithm>
#include <array>

#include "btforge/model/axioms.hpp"

namespace btforge::planner {

std::vector<std::vector<model::LiteralId>> regress_plan(const model::Grounded& g,
                                                        const std::vector<model::LiteralId>& goal,
                                                        const std::vector<model::ActionId>& plan) {
  return regress_plan_with(g, goal, plan, [](std::size_t, const std::vector<model::LiteralId>& r) { return r; });
}

std::vector<std::vector<model::LiteralId>> regress_plan_with(const model::Grounded& g,
                                                             const std::vector<model::LiteralId>& goal,
                                                             const std::vector<model::ActionId>& plan,
                                                             const RegressionExpand& expand) {
  std::vector<std::vector<model::LiteralId>> r(plan.size() + 1);
  std::vector<model::LiteralId> cur = goal;
  std::sort(cur.begin(), cur.end());
  cur.erase(std::unique(cur.begin(), cur.end()), cur.end());
  r[plan.size()] = cur;
  for (std::size_t i = plan.size(); i-- > 0;) {
    const auto& a = g.actions[static_cast<std::size_t>(plan[i])];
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

// Depth of the trees built here, counted as Tree::depth() counts (a leaf is 1): a chain of L
// steps is at most 2L + 2 deep, a split adds 2 on its left part and 1 on its right.
constexpr int kMaxBudget = static_cast<int>(kPlanTreeMaxDepth);

std::size_t chain_capacity(int budget) { return budget < 2 ? 0 : static_cast<std::size_t>((budget - 2) / 2); }

// capacity[b]: the most steps a tree of depth at most b can hold (saturating).
const std::array<std::size_t, kMaxBudget + 1>& capacities() {
  static const std::array<std::size_t, kMaxBudget + 1> table = [] {
    std::array<std::size_t, kMaxBudget + 1> c{};
    constexpr std::size_t kHuge = std::size_t{1} << 60;
    for (int b = 0; b <= kMaxBudget; ++b) {
      c[static_cast<std::size_t>(b)] = chain_capacity(b);
      if (b >= 4) {
        const std::size_t split =
            std::min(kHuge, c[static_cast<std::size_t>(b - 2)] + c[static_cast<std::size_t>(b - 1)]);
        c[static_cast<std::size_t>(b)] = std::max(c[static_cast<std::size_t>(b)], split);
      }
    }
    return c;
  }();
  return table;
}

class Builder {
 public:
  Builder(const std::vector<std::vector<model::LiteralId>>& r, const std::vector<model::ActionId>& plan)
      : r_(r), plan_(plan) {}

  // Achieve(lo, hi): Success once R_hi holds; otherwise runs the action of the latest step j in
  // [lo, hi) whose R_j holds and, when that action returns Success, goes on to the next step in
  // the same tick; Failure when no R_j (lo <= j <= hi) holds or the action failed.
  bt::Tree achieve(std::size_t lo, std::size_t hi, int budget) const {
    const std::size_t steps = hi - lo;
    if (steps == 0) return seq(conditions(lo));
    if (steps <= chain_capacity(budget) || budget < 4) return chain(lo, hi);
    // The right part a plain chain as long as its depth allows (its guard here costs its R_j
    // once, and a chain adds nothing more), longer only when the left part would not fit.
    const auto& cap = capacities();
    const std::size_t left_cap = cap[static_cast<std::size_t>(budget - 2)];
    std::size_t right = std::max(chain_capacity(budget - 1), steps > left_cap ? steps - left_cap : 0);
    right = std::max<std::size_t>(1, std::min(right, steps - 1));
    const std::size_t p = hi - right;
    // Sequence( Fallback(R_hi, R_{hi-1}, ..., R_p, Achieve(lo, p)), Achieve(p, hi) ): the guard
    // sends a state already in [p, hi] straight to the right part, and the left part's Success
    // (R_p holds) continues into it within the tick.
    std::vector<bt::Tree> guard;
    for (std::size_t j = hi + 1; j-- > p;) guard.push_back(seq(conditions(j)));
    guard.push_back(achieve(lo, p, budget - 2));
    return bt::Tree::make_control(bt::NodeKind::Sequence,
                                  {bt::Tree::make_control(bt::NodeKind::Fallback, guard), achieve(p, hi, budget - 1)});
  }

 private:
  std::vector<bt::Tree> conditions(std::size_t j) const {
    std::vector<bt::Tree> out;
    for (model::LiteralId l : r_[j]) out.push_back(bt::Tree::make_leaf(bt::Node::condition(l)));
    return out;
  }
  static bt::Tree seq(std::vector<bt::Tree> kids) {
    return kids.size() == 1 ? kids.front() : bt::Tree::make_control(bt::NodeKind::Sequence, kids);
  }
  // Fallback(R_hi, Sequence(Achieve(lo, hi - 1), a_{hi-1})), unrolled: each step's action sits
  // right after the subtree that makes its R hold, so its Success reaches the next step.
  bt::Tree chain(std::size_t lo, std::size_t hi) const {
    std::vector<bt::Tree> first = conditions(lo);
    first.push_back(bt::Tree::make_leaf(bt::Node::action(plan_[lo])));
    bt::Tree t = bt::Tree::make_control(bt::NodeKind::Fallback, {seq(conditions(lo + 1)), seq(std::move(first))});
    for (std::size_t k = lo + 1; k < hi; ++k) {
      bt::Tree body =
          bt::Tree::make_control(bt::NodeKind::Sequence, {t, bt::Tree::make_leaf(bt::Node::action(plan_[k]))});
      t = bt::Tree::make_control(bt::NodeKind::Fallback, {seq(conditions(k + 1)), body});
    }
    return t;
  }

  const std::vector<std::vector<model::LiteralId>>& r_;
  const std::vector<model::ActionId>& plan_;
};

}  // namespace

bt::Tree tree_from_plan(const model::Grounded& g, const std::vector<model::LiteralId>& goal,
                        const std::vector<model::ActionId>& plan, const model::State* init) {
  const auto r = !model::has_derived(g) ? regress_plan(g, goal, plan)
                 : init != nullptr      ? regress_plan_derived(g, *init, goal, plan)
                                        : regress_plan_derived(g, model::initial_state(g), goal, plan);
  // A step whose R_j is empty always applies, so nothing before it is ever needed.
  std::size_t lo = 0;
  for (std::size_t j = 0; j < r.size(); ++j)
    if (r[j].empty()) lo = j;
  // An empty goal is an empty Sequence (Success); an empty plan checks the goal.
  if (r[lo].empty() && lo == plan.size()) return bt::Tree::make_control(bt::NodeKind::Sequence, {});
  return Builder(r, plan).achieve(lo, plan.size(), kMaxBudget);
}

}  // namespace btforge::planner
