#include "btforge/planner/analysis/goal_order.hpp"

#include <algorithm>
#include <functional>
#include <queue>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/strong_components.hpp>
#include <boost/graph/topological_sort.hpp>

namespace btforge::planner {

ThreatModel::ThreatModel(const model::Grounded& g, const Mutexes& m, const std::vector<char>& usable)
    : g_(g), mutexes_(m), usable_(usable) {}

bool ThreatModel::action_breaks(model::ActionId a, model::LiteralId h) const {
  const auto& act = g_.action(a);
  if (std::find(act.add.begin(), act.add.end(), h) != act.add.end()) return false;
  if (std::find(act.del.begin(), act.del.end(), h) != act.del.end()) return true;
  for (model::LiteralId e : act.add)
    if (mutexes_.mutex(e, h)) return true;
  // A precondition mutex with h: h is false before a, and a does not add it.
  for (model::LiteralId p : act.pre)
    if (mutexes_.mutex(p, h)) return true;
  return false;
}

bool ThreatModel::blocked_while(model::LiteralId goal, model::LiteralId h) const {
  bool any = false;
  for (model::ActionId a : g_.achievers_of(goal)) {
    if (!usable_[a]) continue;
    any = true;
    bool blocked = false;
    for (model::LiteralId p : g_.action(a).pre)
      if (mutexes_.mutex(p, h)) {
        blocked = true;
        break;
      }
    if (!blocked) return false;
  }
  return any;
}

bool ThreatModel::all_achievers_break(model::LiteralId p, model::LiteralId h) const {
  const std::uint64_t key =
      (static_cast<std::uint64_t>(static_cast<std::uint32_t>(p)) << 32) | static_cast<std::uint32_t>(h);
  if (auto it = memo_.find(key); it != memo_.end()) return it->second;
  bool any = false, all = true;
  for (model::ActionId b : g_.achievers_of(p)) {
    if (!usable_[b]) continue;
    any = true;
    if (!action_breaks(b, h)) {
      all = false;
      break;
    }
  }
  const bool out = any && all;
  memo_.emplace(key, out);
  return out;
}

bool ThreatModel::breaks(model::LiteralId goal, model::LiteralId h, const model::State* now, bool direct_only) const {
  if (goal == h) return false;
  bool any = false;
  for (model::ActionId a : g_.achievers_of(goal)) {
    if (!usable_[a]) continue;
    any = true;
    if (action_breaks(a, h)) continue;
    if (direct_only) return false;
    bool via_pre = false;
    for (model::LiteralId p : g_.action(a).pre) {
      if (p == h || (now != nullptr && now->test(bt::to_index(p)))) continue;
      if (all_achievers_break(p, h)) {
        via_pre = true;
        break;
      }
    }
    if (!via_pre) return false;
  }
  return any;
}

GoalOrder order_literals(const ThreatModel& threats, const std::vector<model::LiteralId>& literals,
                         const model::State* now) {
  GoalOrder out;
  const std::size_t n = literals.size();
  if (n <= 1) {
    out.order = literals;
    return out;
  }
  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS>;
  Graph graph(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      if (i != j && threats.breaks(literals[i], literals[j], now)) {
        boost::add_edge(i, j, graph);
        out.edges.emplace_back(literals[i], literals[j]);
      }
  // Cycles: inside a strong component keep only the edges that agree with the given order.
  std::vector<int> comp(n, 0);
  boost::strong_components(graph,
                           boost::make_iterator_property_map(comp.begin(), boost::get(boost::vertex_index, graph)));
  Graph dag(n);
  for (auto [e, end] = boost::edges(graph); e != end; ++e) {
    const std::size_t s = boost::source(*e, graph), t = boost::target(*e, graph);
    if (comp[s] == comp[t] && s > t) {
      ++out.cycles_broken;
      continue;
    }
    boost::add_edge(s, t, dag);
  }
  // Boost's topological_sort (reverse DFS finish order) proves the graph acyclic; for the order
  // itself Kahn's algorithm takes the earliest given literal among the ready ones, so unrelated
  // goals keep the file's order.
  std::vector<std::size_t> finish;
  boost::topological_sort(dag, std::back_inserter(finish));
  std::vector<int> indegree(n, 0);
  for (auto [e, end] = boost::edges(dag); e != end; ++e) ++indegree[boost::target(*e, dag)];
  std::priority_queue<std::size_t, std::vector<std::size_t>, std::greater<>> ready;
  for (std::size_t i = 0; i < n; ++i)
    if (indegree[i] == 0) ready.push(i);
  while (!ready.empty()) {
    const std::size_t i = ready.top();
    ready.pop();
    out.order.push_back(literals[i]);
    for (auto [e, end] = boost::out_edges(i, dag); e != end; ++e)
      if (--indegree[boost::target(*e, dag)] == 0) ready.push(boost::target(*e, dag));
  }
  return out;
}

}  // namespace btforge::planner
