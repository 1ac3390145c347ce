#include "btforge/planner/analysis/analysis.hpp"

#include <algorithm>

namespace btforge::planner {
namespace {

std::vector<char> usable_actions(const model::Grounded& g, const Reachability& r, const Mutexes& m,
                                 std::size_t& count) {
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
      cycles_(*problem.grounded, usable_.vector()),
      threats_(*problem.grounded, mutexes_, usable_.vector()),
      candidates_(problem.grounded->literal_count()),
      candidates_done_(problem.grounded->literal_count(), 0),
      pre_order_(problem.grounded->action_count()),
      pre_order_done_(problem.grounded->action_count(), 0) {
  const model::Grounded& g = *problem.grounded;
  goal_relevant_.assign(g.literal_count(), 0);
  for (model::LiteralId l : problem.goal) {
    goal_relevant_[l] = 1;
    for (model::ActionId a : g.achievers_of(l))
      if (usable_[a])
        for (model::LiteralId p : g.action(a).pre) goal_relevant_[p] = 1;
  }
}

const std::vector<model::LiteralId>& Analysis::precondition_order(model::ActionId a) const {
  if (!pre_order_done_[a]) {
    const auto& pre = grounded().action(a).pre;
    // A handful of literals: Kahn's algorithm on the pairwise threats, the given order breaking
    // ties and cycles (order_literals does the same with Boost.Graph, for the goals).
    const std::size_t n = pre.size();
    if (n <= 1 || n > 16) {
      pre_order_[a] = n <= 1 ? pre : order_literals(threats_, pre, nullptr).order;
    } else {
      std::uint32_t before[16] = {};  // bit j of before[k]: pre[j] must come before pre[k]
      for (std::size_t j = 0; j < n; ++j)
        for (std::size_t k = 0; k < n; ++k)
          if (j != k && threats_.breaks(pre[j], pre[k])) before[k] |= 1u << j;
      // Cycles: keep only the constraints that agree with the given order.
      for (std::size_t j = 0; j < n; ++j)
        for (std::size_t k = j + 1; k < n; ++k)
          if ((before[k] >> j & 1u) && (before[j] >> k & 1u)) before[j] &= ~(1u << k);
      std::uint32_t placed = 0;
      auto& out = pre_order_[a];
      for (std::size_t step = 0; step < n; ++step) {
        std::size_t pick = n;
        for (std::size_t k = 0; k < n && pick == n; ++k)
          if (!(placed >> k & 1u) && (before[k] & ~placed) == 0) pick = k;
        if (pick == n)  // a longer cycle: the earliest unplaced
          for (std::size_t k = 0; k < n && pick == n; ++k)
            if (!(placed >> k & 1u)) pick = k;
        placed |= 1u << pick;
        out.push_back(pre[pick]);
      }
    }
    pre_order_done_[a] = 1;
  }
  return pre_order_[a];
}

const std::vector<model::ActionId>& Analysis::candidate_achievers(model::LiteralId c) const {
  if (candidates_done_[c]) return candidates_[c];
  candidates_done_[c] = 1;
  const model::Grounded& g = grounded();
  auto sorted = [](std::vector<model::LiteralId> v) {
    std::sort(v.begin(), v.end());
    return v;
  };
  // Achievers by their (sorted) precondition set, for subset lookups.
  std::vector<std::pair<std::vector<model::LiteralId>, model::ActionId>> by_pre;
  for (model::ActionId a : g.achievers_of(c))
    if (usable(a)) by_pre.emplace_back(sorted(g.action(a).pre), a);
  std::sort(by_pre.begin(), by_pre.end());
  const auto del_subset = [&](model::ActionId a, model::ActionId b) {
    auto da = sorted(g.action(a).del), db = sorted(g.action(b).del);
    return std::includes(db.begin(), db.end(), da.begin(), da.end());
  };
  auto& out = candidates_[c];
  for (model::ActionId b : g.achievers_of(c)) {
    if (!usable(b)) continue;
    const std::vector<model::LiteralId> pb = sorted(g.action(b).pre);
    bool dominated = false;
    if (pb.size() <= 10) {
      const std::uint32_t full = (1u << pb.size()) - 1;
      std::vector<model::LiteralId> sub;
      for (std::uint32_t mask = 0; mask <= full && !dominated; ++mask) {
        sub.clear();
        for (std::size_t i = 0; i < pb.size(); ++i)
          if (mask & (1u << i)) sub.push_back(pb[i]);
        auto it = std::lower_bound(by_pre.begin(), by_pre.end(), sub,
                                   [](const auto& e, const std::vector<model::LiteralId>& k) { return e.first < k; });
        for (; it != by_pre.end() && it->first == sub; ++it) {
          const model::ActionId a = it->second;
          if (a == b || (mask == full && a > b)) continue;
          if (del_subset(a, b)) {
            dominated = true;
            break;
          }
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
    if (std::string goal = reachability_.explain_goal(l); !goal.empty()) return "the goal can never hold: " + goal;
    return g.literal_name(l) + ": " + reachability_.explain(l);
  }
  for (std::size_t i = 0; i < problem_.goal.size(); ++i)
    for (std::size_t j = i + 1; j < problem_.goal.size(); ++j) {
      const model::LiteralId a = problem_.goal[i], b = problem_.goal[j];
      if (!mutexes_.mutex(a, b)) continue;
      if (literal) *literal = b;
      return g.literal_name(b) + ": cannot hold together with " + g.literal_name(a) + " (" + mutexes_.explain(a, b, g) +
             ")";
    }
  return {};
}

}  // namespace btforge::planner
