#pragma once
// PA-BT (Colledanchise, Almeida and Ögren, ICRA 2019; "Behavior Trees in Robotics and AI",
// ch. 7), planning offline by acting in the symbolic world (docs/ARCHITECTURE.md, "Data flow": Planner):
//
//   tree = Sequence(goal literals, ordered by btforge/planner/analysis/goal_order)
//   repeat (bounded by Limits):
//     tick the tree in the symbolic world
//     Success -> if this whole run from init changed nothing, done; else run again from init
//     Failure -> expand the first failing condition not yet expanded (btforge/planner/pabt/expansion):
//                a fallback over its achievers, or a priority increase on a conflict
//
// Before searching, relaxed reachability and goal mutexes prove unreachable goals; a state
// that repeats between two tree changes (the world and the tree are deterministic, so it would
// repeat forever) ends planning with the literal that keeps being undone.
//
// The loop runs first with opportunities (btforge/planner/pabt/expansion.hpp: an achiever that
// also puts a goal literal in its final place comes first; a later goal two steps away whose
// predecessors hold is achieved before a costly one). When it took one, it runs again once
// without opportunities and from four other topological orders of the goal graph, and the tree
// whose executed plan is shortest (cheapest) is returned, the plain one on a tie. Each further
// run is bounded by counted work (what is left of Limits::max_work, at most a fixed multiple of
// the first run's), so the CPU safety net never decides the tree on a task solved within it.
// The tree kept then has each top-level goal that stayed a bare condition (it held wherever it
// was tested) expanded into its achievers, so that it re-achieves the goal after a disturbance
// (Limits::expand_bare_goals).
#include "btforge/planner/analysis/analysis.hpp"
#include "btforge/planner/limits.hpp"
#include "btforge/planner/problem.hpp"
#include "btforge/planner/result.hpp"

namespace btforge::planner {

// Plans `problem` within `limits`. Never throws for a well-formed problem; never prints.
Result plan(const Problem& problem, const Limits& limits = {});
// Same, reusing an analysis of the problem (btforge/planner/analysis/analysis.hpp).
Result plan(const Analysis& analysis, const Limits& limits = {});

}  // namespace btforge::planner
