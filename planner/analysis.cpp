#include "planner/analysis.hpp"

#include <algorithm>
#include <map>

namespace btforge::planner {
namespace {

std::vector<char> usable_actions(const model::Grounded& g, const Reachability& r, const Mutexes& m, std::size_t& count) {
  std::vector<char> usable(g.action_count(), 0);
  count = 0;
  for (std::size_t a = 0; a < g.action_count(); ++a) {
    if (!r.applicable(static_cast<model::ActionId>(a))) continue;
    const auto& pre = g.actions[a].pre;
    bool ok = true;
    for (std::size_t i = 0; i < pre.size() && ok; ++i)
      for (std::size_t j = i + 1; j < pre.size() && ok; ++j) ok = !m.mutex(pre[i], pre[j]);
    usable[a] = ok ? 1 : 0;
    count += ok;
  }
  return usable;
}

}  // namespace

Analysis::Analysis(const Problem& problem)
    : problem_(problem),
      reachability_(*problem.grounded, problem.init),
      mutexes_(*problem.grounded, problem.init),
      usable_(usable_actions(*problem.grounded, reachability_, mutexes_, usable_count_)),
      cycles_(*problem.grounded, usable_),
      threats_(*problem.grounded, mutexes_, usable_),
      candidates_(problem.grounded->literal_count()),
      candidates_done_(problem.grounded->literal_count(), 0),
      pre_order_(problem.grounded->action_count()),
      pre_order_done_(problem.grounded->action_count(), 0) {
  const model::Grounded& g = *problem.grounded;
  goal_relevant_.assign(g.literal_count(), 0);
  for (model::LiteralId l : problem.goal) {
    goal_relevant_[static_cast<std::size_t>(l)] = 1;
    for (model::ActionId a : g.achievers[static_cast<std::size_t>(l)])
      if (usable_[static_cast<std::size_t>(a)])
        for (model::LiteralId p : g.actions[static_cast<std::size_t>(a)].pre) goal_relevant_[static_cast<std::size_t>(p)] = 1;
  }
}

const std::vector<model::LiteralId>& Analysis::precondition_order(model::ActionId a) const {
  const auto i = static_cast<std::size_t>(a);
  if (!pre_order_done_[i]) {
    const auto& pre = grounded().actions[i].pre;
    pre_order_[i] = pre.size() <= 1 ? pre : order_literals(threats_, pre, nullptr).order;
    pre_order_done_[i] = 1;
  }
  return pre_order_[i];
}

const std::vector<model::ActionId>& Analysis::candidate_achievers(model::LiteralId c) const {
  const auto ci = static_cast<std::size_t>(c);
  if (candidates_done_[ci]) return candidates_[ci];
  candidates_done_[ci] = 1;
  const model::Grounded& g = grounded();
  auto sorted = [](std::vector<model::LiteralId> v) {
    std::sort(v.begin(), v.end());
    return v;
  };
  std::map<std::vector<model::LiteralId>, std::vector<model::ActionId>> by_pre;
  for (model::ActionId a : g.achievers[ci])
    if (usable(a)) by_pre[sorted(g.actions[static_cast<std::size_t>(a)].pre)].push_back(a);
  const auto del_subset = [&](model::ActionId a, model::ActionId b) {
    auto da = sorted(g.actions[static_cast<std::size_t>(a)].del), db = sorted(g.actions[static_cast<std::size_t>(b)].del);
    return std::includes(db.begin(), db.end(), da.begin(), da.end());
  };
  auto& out = candidates_[ci];
  for (model::ActionId b : g.achievers[ci]) {
    if (!usable(b)) continue;
    const std::vector<model::LiteralId> pb = sorted(g.actions[static_cast<std::size_t>(b)].pre);
    bool dominated = false;
    if (pb.size() <= 10) {
      const std::uint32_t full = (1u << pb.size()) - 1;
      std::vector<model::LiteralId> sub;
      for (std::uint32_t mask = 0; mask <= full && !dominated; ++mask) {
        sub.clear();
        for (std::size_t i = 0; i < pb.size(); ++i)
          if (mask & (1u << i)) sub.push_back(pb[i]);
        auto it = by_pre.find(sub);
        if (it == by_pre.end()) continue;
        for (model::ActionId a : it->second) {
          if (a == b || (mask == full && a > b)) continue;
          if (del_subset(a, b)) { dominated = true; break; }
        }
      }
    }
    if (!dominated) out.push_back(b);
  }
  return out;
}

std::string Analysis::unreachable_goal(model::LiteralId* literal) const {
  const model::Grounded& g = grounded();
  for (model::LiteralId l : problem_.goal) {
    if (reachability_.reachable(l)) continue;
    if (literal) *literal = l;
    return g.literal_names[static_cast<std::size_t>(l)] + ": " + reachability_.explain(l);
  }
  for (std::size_t i = 0; i < problem_.goal.size(); ++i)
    for (std::size_t j = i + 1; j < problem_.goal.size(); ++j) {
      const model::LiteralId a = problem_.goal[i], b = problem_.goal[j];
      if (!mutexes_.mutex(a, b)) continue;
      if (literal) *literal = b;
      return g.literal_names[static_cast<std::size_t>(b)] + ": cannot hold together with " +
             g.literal_names[static_cast<std::size_t>(a)] + " (" + mutexes_.explain(a, b, g) + ")";
    }
  return {};
}

}  // namespace btforge::planner
