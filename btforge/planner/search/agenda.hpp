#pragma once
// Goal agenda search (after Koehler and Hoffmann's goal agenda, 2000): the goals in an order in
// which achieving one should not break an earlier one (PA-BT's order, btforge/planner/analysis/goal_order.hpp),
// one greedy search per growing prefix of that order, each from the state where the previous
// one ended. Before a goal is kept, a trap check: every goal still to come must stay reachable
// in the delete relaxation without an action that deletes a goal already kept. When one does
// not (a tower's base stands on a block needed higher up), the greedy-necessary landmarks of
// that goal which the kept goals cut off are looked at, and the one that can be reached now is
// achieved first (a "reasonable ordering" of a landmark before a goal, Hoffmann, Porteous and
// Sebastia 2004). Not complete; btforge/planner/solve.cpp tries it when PA-BT gave up and the greedy
// search on the whole task stopped at its limit.
#include <vector>

#include "btforge/model/grounding.hpp"
#include "btforge/planner/problem.hpp"
#include "btforge/planner/search/search.hpp"

namespace btforge::planner {

struct AgendaStats {
  std::size_t searches = 0;
  std::size_t repairs = 0;  // landmarks achieved ahead of a goal that would have cut them off
};

// A plan for p's goal by the agenda `order` (p's goals, each once), or GaveUp naming the goal
// whose search failed. The limits bound all the searches together (states: each search's own).
SearchResult agenda_search(const Problem& p, const std::vector<model::LiteralId>& order, const SearchLimits& limits,
                           const GreedyOptions& options, const std::vector<char>& usable = {},
                           AgendaStats* stats = nullptr);

}  // namespace btforge::planner
