#include "btforge/planner/search/agenda.hpp"

#include <algorithm>
#include <chrono>
#include <iterator>
#include <optional>

#include "btforge/model/state.hpp"
#include "btforge/planner/heuristics/landmarks.hpp"
#include "btforge/planner/analysis/reachability.hpp"

namespace btforge::planner {
namespace {

// The usable actions that delete no literal of `keep`.
std::vector<char> keeping(const model::Grounded& g, const std::vector<model::LiteralId>& keep,
                          const std::vector<char>& usable) {
  bt::IdVector<char, model::LiteralId> kept(g.literal_count(), 0);
  std::vector<char> allowed(g.action_count(), 0);
  for (model::LiteralId l : keep) kept[l] = 1;
  for (std::size_t a = 0; a < g.action_count(); ++a) {
    if (!usable.empty() && !usable[a]) continue;
    const auto& del = g.actions[a].del;
    allowed[a] = std::none_of(del.begin(), del.end(), [&](model::LiteralId d) { return kept[d]; });
  }
  return allowed;
}

// The landmarks of `goal` from `state` (btforge/planner/heuristics/landmarks.hpp: backchained greedy-necessary
// preconditions), the goal first and those nearest the state last.
std::vector<model::LiteralId> landmarks_of(const model::Grounded& g, model::LiteralId goal, const model::State& state,
                                           const std::vector<char>& usable) {
  std::vector<std::uint64_t> packed;
  boost::to_block_range(state, std::back_inserter(packed));
  // Simple landmarks only: the agenda orders literals; backchained as before the look one step
  // back, which the agenda was measured without.
  const LandmarkGraph graph(g, {goal}, packed.data(), usable, false, false);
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
    r = SearchResult{};
    if (std::all_of(goal.begin(), goal.end(), [&](model::LiteralId l) { return state.test(l); })) return true;
    SearchLimits left = limits;
    left.max_seconds = limits.max_seconds - spent_seconds();
    left.max_work = limits.max_work > out.work ? limits.max_work - out.work : 0;
    if (left.max_seconds <= 0.0 || left.max_work == 0) {
      r.reason = left.max_work == 0 ? "work limit" : "time limit";
      r.time_limit = left.max_work != 0;
      return false;
    }
    Problem sub;
    sub.grounded = p.grounded;
    sub.init = state;
    sub.goal = goal;
    r = greedy_search(sub, left, options, usable);
    // Unsolvable here is a fact about the state the agenda's own plans reached, not about p.
    if (r.outcome == SearchOutcome::Unsolvable && state != p.init)
      r.reason = "from the state after the agenda's first " + std::to_string(out.plan.size()) +
                 " actions (a dead end they led into; the task may still be solvable), " + r.reason;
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
      const Reachability reach(g, after, keeping(g, goal, usable));
      std::optional<Reachability> now;  // from before this goal, keeping the goals kept before it
      std::optional<Reachability> all;  // from after this goal, every usable action
      std::size_t dead = order.size();  // a goal to come that no plan from `after` reaches
      for (std::size_t j = k + 1; j < order.size() && !repaired; ++j) {
        if (reach.reachable(order[j])) continue;
        if (!all) all.emplace(g, after, usable);
        if (dead == order.size() && !all->reachable(order[j])) dead = j;
        // Its landmarks that the kept goals cut off and that can be reached now, keeping the goals
        // kept before this one: achieve the nearest such first, then this goal again.
        if (!now) now.emplace(g, state, keeping(g, kept, usable));
        const std::vector<model::LiteralId> marks = landmarks_of(g, order[j], after, usable);
        for (std::size_t m = marks.size(); m-- > 0 && !repaired;) {
          const model::LiteralId l = marks[m];
          if (reach.reachable(l) || !now->reachable(l) || state.test(bt::to_index(l))) continue;
          std::vector<model::LiteralId> first = kept;
          first.push_back(l);
          SearchResult f;
          if (!search(first, f)) break;
          for (model::ActionId a : f.plan) model::apply(g, a, state);
          out.plan.insert(out.plan.end(), f.plan.begin(), f.plan.end());
          ++st.repairs;
          repaired = true;
        }
      }
      if (!repaired && dead < order.size()) {
        // Going on would only end in a search that proves this state, not the task, a dead end.
        out.outcome = SearchOutcome::GaveUp;
        out.reason = "goal " + std::to_string(k + 1) + " of the agenda, " + g.literal_name(order[k]) +
                     ": its plan leads to a dead end (the task may still be solvable): goal " +
                     std::to_string(dead + 1) + ", " + g.literal_name(order[dead]) +
                     ", is then unreachable even ignoring delete effects";
        if (st.repairs > 0)
          out.reason +=
              ", after " + std::to_string(st.repairs) + (st.repairs == 1 ? " landmark repair" : " landmark repairs");
        out.seconds = spent_seconds();
        return out;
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
