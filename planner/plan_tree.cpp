#include "planner/plan_tree.hpp"

#include <algorithm>

namespace btforge::planner {

std::vector<std::vector<model::LiteralId>> regress_plan(const model::Grounded& g,
                                                        const std::vector<model::LiteralId>& goal,
                                                        const std::vector<model::ActionId>& plan) {
  std::vector<std::vector<model::LiteralId>> r(plan.size() + 1);
  std::vector<model::LiteralId> cur = goal;
  std::sort(cur.begin(), cur.end());
  cur.erase(std::unique(cur.begin(), cur.end()), cur.end());
  r[plan.size()] = cur;
  for (std::size_t i = plan.size(); i-- > 0;) {
    const auto& a = g.actions[static_cast<std::size_t>(plan[i])];
    std::vector<model::LiteralId> prev;
    for (model::LiteralId l : cur)
      if (std::find(a.add.begin(), a.add.end(), l) == a.add.end()) prev.push_back(l);
    prev.insert(prev.end(), a.pre.begin(), a.pre.end());
    std::sort(prev.begin(), prev.end());
    prev.erase(std::unique(prev.begin(), prev.end()), prev.end());
    r[i] = prev;
    cur.swap(prev);
  }
  return r;
}

bt::Tree tree_from_plan(const model::Grounded& g, const std::vector<model::LiteralId>& goal,
                        const std::vector<model::ActionId>& plan) {
  const auto r = regress_plan(g, goal, plan);
  const auto conditions = [](const std::vector<model::LiteralId>& ls) {
    std::vector<bt::Tree> out;
    for (model::LiteralId l : ls) out.push_back(bt::Tree::make_leaf(bt::Node::condition(l)));
    return out;
  };
  const auto sequence = [](std::vector<bt::Tree> kids) {
    return kids.size() == 1 ? kids.front() : bt::Tree::make_control(bt::NodeKind::Sequence, kids);
  };
  std::vector<bt::Tree> steps;
  steps.push_back(sequence(conditions(r[plan.size()])));
  for (std::size_t i = plan.size(); i-- > 0;) {
    std::vector<bt::Tree> kids = conditions(r[i]);
    kids.push_back(bt::Tree::make_leaf(bt::Node::action(plan[i])));
    steps.push_back(sequence(std::move(kids)));
  }
  return steps.size() == 1 ? steps.front() : bt::Tree::make_control(bt::NodeKind::Fallback, steps);
}

}  // namespace btforge::planner
