#include "planner/pabt.hpp"

#include <chrono>
#include <unordered_set>

#include "bt/executor.hpp"
#include "planner/expansion.hpp"
#include "planner/ticker.hpp"
#include "sim/symbolic_world.hpp"

namespace btforge::planner {

const char* to_string(Status status) {
  switch (status) {
    case Status::Solved: return "solved";
    case Status::Unreachable: return "unreachable";
    case Status::GaveUp: return "gave_up";
  }
  return "?";
}

namespace {

using Clock = std::chrono::steady_clock;

std::uint64_t state_hash(const sim::State& s, model::ActionId last, std::vector<std::uint64_t>& buf) {
  buf.clear();
  boost::to_block_range(s, std::back_inserter(buf));
  std::uint64_t h = 0x9e3779b97f4a7c15ULL ^ static_cast<std::uint64_t>(last);
  for (std::uint64_t b : buf) {
    h ^= b + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    h *= 0xff51afd7ed558ccdULL;
  }
  return h;
}

// The goal literal planning is stuck on: the first one in tree order that does not hold.
model::LiteralId first_unmet_goal(const Problem& p, const sim::State& s, const bt::Tree& tree, const model::Grounded& g) {
  // Top-level order of the tree (goals may have been reordered by priority increases).
  std::vector<std::int32_t> kids;
  if (!tree.empty() && bt::is_control(tree[0].kind)) kids = tree.children(0);
  else if (!tree.empty()) kids.push_back(0);
  for (std::int32_t k : kids) {
    const model::LiteralId l = guarded_literal(tree, g, k);
    if (l >= 0 && !s.test(static_cast<std::size_t>(l)) &&
        std::find(p.goal.begin(), p.goal.end(), l) != p.goal.end())
      return l;
  }
  for (model::LiteralId l : p.goal)
    if (!s.test(static_cast<std::size_t>(l))) return l;
  return p.goal.empty() ? -1 : p.goal.front();
}

}  // namespace

Result plan(const Problem& problem, const Limits& limits) {
  const auto start = Clock::now();
  Analysis analysis(problem);
  Result r = plan(analysis, limits);
  r.stats.planning_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return r;
}

Result plan(const Analysis& analysis, const Limits& limits) {
  const auto start = Clock::now();
  const Problem& problem = analysis.problem();
  const model::Grounded& g = analysis.grounded();
  Result result;
  PlanTree t;
  auto finish = [&](Status status, std::string reason, model::LiteralId literal) {
    result.status = status;
    result.reason = std::move(reason);
    result.literal = literal;
    if (status != Status::Solved) {
      result.partial_tree = t.tree;
      result.tree = bt::Tree();
    }
    result.stats.nodes = result.tree.size();
    result.stats.depth = result.tree.depth();
    result.stats.planning_seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return result;
  };
  const auto name = [&](model::LiteralId l) { return l < 0 ? std::string("the goal") : g.literal_names[static_cast<std::size_t>(l)]; };

  if (problem.goal.empty()) return finish(Status::GaveUp, "the goal is empty: there is nothing to plan", -1);
  model::LiteralId bad = -1;
  if (std::string why = analysis.unreachable_goal(&bad); !why.empty()) return finish(Status::Unreachable, why, bad);

  // The goals, ordered so that achieving one does not break an earlier one.
  const GoalOrder order = order_literals(analysis.threats(), problem.goal, &problem.init);
  {
    std::vector<bt::Tree> goals;
    for (model::LiteralId l : order.order) goals.push_back(bt::Tree::make_leaf(bt::Node::condition(l)));
    t.tree = goals.size() == 1 ? goals.front() : bt::Tree::make_control(bt::NodeKind::Sequence, goals);
    t.expanded.assign(t.tree.size(), 0);
  }

  Expander expander(analysis, result.stats);
  sim::SymbolicWorld world(g);
  Ticker executor(t.tree);
  std::unordered_set<std::uint64_t> seen;
  std::vector<std::uint64_t> buf;
  const auto holds = [&](model::LiteralId l) { return world.holds(l); };

  for (std::uint32_t round = 0; round < limits.max_rounds; ++round) {
    ++result.stats.rounds;
    world.reset(0);
    world.set_state(problem.init);
    executor.reset();
    seen.clear();
    std::uint64_t changes = 0;
    std::size_t executed = 0;
    bool succeeded = false;
    while (result.stats.ticks < limits.max_ticks) {
      if ((result.stats.ticks & 63) == 0 &&
          std::chrono::duration<double>(Clock::now() - start).count() > limits.max_seconds) {
        const model::LiteralId l = first_unmet_goal(problem, world.state(), t.tree, g);
        return finish(Status::GaveUp, "time limit " + std::to_string(limits.max_seconds) + " s reached while achieving " + name(l), l);
      }
      const bt::Status st = executor.tick(world);
      ++result.stats.ticks;
      if (st == bt::Status::Success) {
        succeeded = true;
        break;
      }
      if (st == bt::Status::Running) {
        if (world.executed().size() != executed) {
          executed = world.executed().size();
          if (!seen.insert(state_hash(world.state(), world.executed().back(), buf)).second) {
            const model::LiteralId l = first_unmet_goal(problem, world.state(), t.tree, g);
            return finish(Status::GaveUp, name(l) + ": the tree keeps undoing and redoing it (a state repeats after " +
                          g.actions[static_cast<std::size_t>(world.executed().back())].name +
                          "); the conflict could not be resolved by a priority increase", l);
          }
        }
        continue;
      }
      // Failure: the first failing condition that has not been expanded.
      std::int32_t node = -1;
      for (std::int32_t i : executor.visited())
        if (executor.status(i) == bt::Status::Failure && t.tree[static_cast<std::size_t>(i)].kind == bt::NodeKind::Condition &&
            !t.expanded[static_cast<std::size_t>(i)]) {
          node = i;
          break;
        }
      if (node < 0) {
        // Every failing condition was expanded: name the goal and the dead end below it.
        const model::LiteralId l = first_unmet_goal(problem, world.state(), t.tree, g);
        std::string why = name(l) + ": no way found";
        for (std::int32_t i : executor.visited()) {
          const auto& n = t.tree[static_cast<std::size_t>(i)];
          if (executor.status(i) != bt::Status::Failure || n.kind != bt::NodeKind::Condition) continue;
          const std::string dead = expander.dead_reason(n.leaf);
          if (dead.empty()) continue;
          why += " (" + g.literal_names[static_cast<std::size_t>(n.leaf)] + ": " + dead + ")";
          break;
        }
        return finish(Status::GaveUp, why, l);
      }
      if (result.stats.expansions + result.stats.conflicts_resolved >= limits.max_expansions) {
        const model::LiteralId l = first_unmet_goal(problem, world.state(), t.tree, g);
        return finish(Status::GaveUp, "expansion limit " + std::to_string(limits.max_expansions) + " reached while achieving " + name(l), l);
      }
      executor.reset();  // before the tree changes: it clears the statuses it set
      const ExpandOutcome outcome = expander.expand(t, node, holds, limits.max_nodes);
      if (outcome == ExpandOutcome::TooBig) {
        const model::LiteralId l = first_unmet_goal(problem, world.state(), t.tree, g);
        return finish(Status::GaveUp, "node limit " + std::to_string(limits.max_nodes) + " reached while achieving " + name(l), l);
      }
      if (outcome == ExpandOutcome::Dead) continue;  // only a flag changed: the tree acts the same
      ++changes;
      executor.reset();
      seen.clear();
    }
    if (!succeeded) {
      const model::LiteralId l = first_unmet_goal(problem, world.state(), t.tree, g);
      return finish(Status::GaveUp, "tick limit " + std::to_string(limits.max_ticks) + " reached while achieving " + name(l), l);
    }
    if (changes == 0) {
      result.stats.executed_actions = world.executed().size();
      result.tree = std::move(t.tree);
      return finish(Status::Solved, {}, -1);
    }
  }
  const model::LiteralId l = first_unmet_goal(problem, problem.init, t.tree, g);
  return finish(Status::GaveUp, "round limit " + std::to_string(limits.max_rounds) +
                " reached: every run from init still changed the tree", l);
}

}  // namespace btforge::planner
