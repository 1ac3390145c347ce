#include "planner/agenda.hpp"

#include <algorithm>
#include <chrono>

#include <iterator>

#include "model/state.hpp"
#include "planner/landmarks.hpp"

namespace btforge::planner {
namespace {

// Literals reachable from `state` in the delete relaxation with the usable actions that delete
// no literal of `keep`.
std::vector<char> reachable_keeping(const model::Grounded& g, const model::State& state,
                                    const std::vector<model::LiteralId>& keep, const std::vector<char>& usable) {
  std::vector<char> kept(g.literal_count(), 0), reached(g.literal_count(), 0);
  for (model::LiteralId l : keep) kept[static_cast<std::size_t>(l)] = 1;
  std::vector<char> allowed(g.action_count(), 0);
  for (std::size_t a = 0; a < g.action_count(); ++a) {
    if (!usable.empty() && !usable[a]) continue;
    bool ok = true;
    for (model::LiteralId d : g.actions[a].del) ok = ok && !kept[static_cast<std::size_t>(d)];
    allowed[a] = ok ? 1 : 0;
  }
  std::vector<int> unmet(g.action_count(), 0);
  std::vector<model::LiteralId> todo;
  for (std::size_t l = 0; l < g.literal_count(); ++l)
    if (state.test(l)) {
      reached[l] = 1;
      todo.push_back(static_cast<model::LiteralId>(l));
    }
  // Each action fires once, when its last precondition is reached.
  std::vector<std::vector<model::ActionId>> needed_by(g.literal_count());
  for (std::size_t a = 0; a < g.action_count(); ++a) {
    if (!allowed[a]) continue;
    unmet[a] = static_cast<int>(g.actions[a].pre.size());
    for (model::LiteralId q : g.actions[a].pre)
      needed_by[static_cast<std::size_t>(q)].push_back(static_cast<model::ActionId>(a));
    if (unmet[a] == 0)
      for (model::LiteralId q : g.actions[a].add)
        if (!reached[static_cast<std::size_t>(q)]) reached[static_cast<std::size_t>(q)] = 1, todo.push_back(q);
  }
  while (!todo.empty()) {
    const model::LiteralId l = todo.back();
    todo.pop_back();
    for (model::ActionId a : needed_by[static_cast<std::size_t>(l)])
      if (--unmet[static_cast<std::size_t>(a)] == 0)
        for (model::LiteralId q : g.actions[static_cast<std::size_t>(a)].add)
          if (!reached[static_cast<std::size_t>(q)]) reached[static_cast<std::size_t>(q)] = 1, todo.push_back(q);
  }
  return reached;
}

// The landmarks of `goal` from `state` (planner/landmarks.hpp: backchained greedy-necessary
// preconditions), the goal first and those nearest the state last.
std::vector<model::LiteralId> landmarks_of(const model::Grounded& g, model::LiteralId goal, const model::State& state,
                                           const std::vector<char>& usable) {
  std::vector<std::uint64_t> packed;
  boost::to_block_range(state, std::back_inserter(packed));
  const LandmarkGraph graph(g, {goal}, packed.data(), usable);
  std::vector<model::LiteralId> out;
  for (std::size_t i = 0; i < graph.size(); ++i) out.push_back(graph.fact(i));
  return out;
}

}  // namespace

SearchResult agenda_search(const Problem& p, const std::vector<model::LiteralId>& order, const SearchLimits& limits,
                           const GreedyOptions& options, const std::vector<char>& usable, AgendaStats* stats) {
  const model::Grounded& g = *p.grounded;
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = thread_cpu_seconds();
  const auto spent_seconds = [&] {
    return limits.cpu_time ? thread_cpu_seconds() - cpu_start
                           : std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  AgendaStats local;
  AgendaStats& st = stats ? *stats : local;
  st = AgendaStats{};
  SearchResult out;
  model::State state = p.init;
  std::vector<model::LiteralId> kept;
  // One greedy search from `state` for `goal`; false (out filled) when it fails.
  const auto search = [&](const std::vector<model::LiteralId>& goal, SearchResult& r) {
    SearchLimits left = limits;
    left.max_seconds = limits.max_seconds - spent_seconds();
    left.max_work = limits.max_work > out.work ? limits.max_work - out.work : 0;
    if (left.max_seconds <= 0.0 || left.max_work == 0) {
      r = SearchResult{};
      r.reason = left.max_work == 0 ? "work limit" : "time limit";
      r.time_limit = left.max_work != 0;
      return false;
    }
    Problem sub;
    sub.grounded = p.grounded;
    sub.init = state;
    sub.goal = goal;
    r = greedy_search(sub, left, options, usable);
    ++st.searches;
    out.work += r.work;
    out.expanded += r.expanded;
    out.evaluated += r.evaluated;
    out.stored = std::max(out.stored, r.stored);
    out.time_limit = out.time_limit || r.time_limit;
    return r.outcome == SearchOutcome::Found;
  };
  const std::size_t max_repairs = 4 * order.size() + 8;
  for (std::size_t k = 0; k < order.size();) {
    std::vector<model::LiteralId> goal = kept;
    goal.push_back(order[k]);
    SearchResult r;
    if (!search(goal, r)) {
      out.outcome = SearchOutcome::GaveUp;
      out.reason = "goal " + std::to_string(k + 1) + " of the agenda, " + g.literal_names[order[k]] + ": " + r.reason;
      return out;
    }
    model::State after = state;
    for (model::ActionId a : r.plan) model::apply(g, a, after);
    // The trap check: a goal still to come that the kept goals (and this one) cut off.
    bool repaired = false;
    if (st.repairs < max_repairs) {
      const std::vector<char> reach = reachable_keeping(g, after, goal, usable);
      for (std::size_t j = k + 1; j < order.size() && !repaired; ++j) {
        if (reach[static_cast<std::size_t>(order[j])]) continue;
        // Its landmarks that the kept goals cut off and that can be reached now, keeping the goals
        // kept before this one: achieve the nearest such first, then this goal again.
        const std::vector<char> now = reachable_keeping(g, state, kept, usable);
        const std::vector<model::LiteralId> marks = landmarks_of(g, order[j], after, usable);
        for (std::size_t m = marks.size(); m-- > 0 && !repaired;) {
          const auto l = static_cast<std::size_t>(marks[m]);
          if (reach[l] || !now[l] || state.test(l)) continue;
          std::vector<model::LiteralId> first = kept;
          first.push_back(marks[m]);
          SearchResult f;
          if (!search(first, f)) break;
          for (model::ActionId a : f.plan) model::apply(g, a, state);
          out.plan.insert(out.plan.end(), f.plan.begin(), f.plan.end());
          ++st.repairs;
          repaired = true;
        }
      }
    }
    if (repaired) continue;  // this goal again, from the repaired state
    state = std::move(after);
    out.plan.insert(out.plan.end(), r.plan.begin(), r.plan.end());
    kept.push_back(order[k]);
    ++k;
  }
  out.outcome = SearchOutcome::Found;
  out.seconds = spent_seconds();
  return out;
}

}  // namespace btforge::planner
