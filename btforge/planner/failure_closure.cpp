#include "btforge/planner/failure_closure.hpp"

#include <algorithm>
#include <deque>
#include <string>
#include <unordered_set>
#include <utility>

#include "btforge/model/axioms.hpp"
#include "btforge/model/effects.hpp"
#include "btforge/model/strips_world.hpp"
#include "btforge/planner/pabt/ticker.hpp"
#include "btforge/planner/search/plan_tree.hpp"
#include "btforge/planner/solve.hpp"

namespace btforge::planner {

namespace {

// The symbolic world with the random failure draw replaced by a script: the i-th applicable
// start of the tick fails when script[i] is set. It remembers each action's last fate, which
// is part of the configuration while that action runs.
class ScriptedWorld : public model::StripsWorld {
 public:
  using model::StripsWorld::StripsWorld;
  std::vector<char> script;
  std::size_t asked = 0;
  std::vector<std::pair<model::ActionId, char>> fates;  // this tick's starts

 protected:
  bool fails_on_start(model::ActionId a) override {
    const char f = asked < script.size() ? script[asked] : 0;
    ++asked;
    fates.emplace_back(a, f);
    return f != 0;
  }
};

// A running action node: how many ticks it has run and whether its run fails.
struct Run {
  std::int32_t node;
  std::int32_t age;
  char fails;
};

// The ticker is not part of a configuration: what a tick reads of it is the running nodes,
// which `runs` holds (Ticker::continue_from).
struct Config {
  ScriptedWorld world;
  std::vector<Run> runs;
};

std::string key_of(const Config& c) {
  std::string k;
  std::vector<std::uint64_t> blocks(c.world.state().num_blocks());
  boost::to_block_range(c.world.state(), blocks.begin());
  k.append(reinterpret_cast<const char*>(blocks.data()), blocks.size() * sizeof(std::uint64_t));
  for (const Run& r : c.runs) {
    k.append(reinterpret_cast<const char*>(&r.node), sizeof r.node);
    k.append(reinterpret_cast<const char*>(&r.age), sizeof r.age);
    k.push_back(r.fails);
  }
  return k;
}

std::string state_key(const model::State& s) {
  std::string k;
  boost::to_string(s, k);
  return k;
}

}  // namespace

Exploration explore_failures(const Problem& p, const bt::Tree& tree, std::uint64_t work, int max_failures_per_tick) {
  Exploration out;
  if (tree.empty() || !Ticker::supports(tree)) return out;
  const model::Grounded& g = *p.grounded;
  std::deque<Config> queue;
  std::unordered_set<std::string> seen, hole_states;
  {
    Config c{ScriptedWorld(g), {}};
    c.world.reset();
    c.world.set_state(p.init);
    seen.insert(key_of(c));
    queue.push_back(std::move(c));
  }
  // Counted as if a configuration copied the ticker's per-node statuses too (it once did; the
  // count decides where the pass stops, so the trees stay those it gave).
  const std::uint64_t per_copy = 1 + tree.size() / 16;
  Ticker ticker(tree);
  std::vector<std::int32_t> running;
  while (!queue.empty()) {
    if (out.work >= work) return out;
    const Config from = std::move(queue.front());
    queue.pop_front();
    ++out.configurations;
    running.clear();
    for (const Run& r : from.runs) running.push_back(r.node);
    // Every failure script with at most max_failures_per_tick failures: run with one, and the
    // starts it asked about beyond the script give the scripts that fail one more of them.
    std::vector<std::vector<char>> scripts{{}};
    for (std::size_t i = 0; i < scripts.size(); ++i) {
      Config c = from;
      c.world.script = scripts[i];
      c.world.asked = 0;
      c.world.fates.clear();
      ticker.continue_from(running);
      const bt::Status st = ticker.tick(c.world);
      out.work += ticker.visited().size() + per_copy + c.world.state().num_blocks();
      const auto failures = std::count(scripts[i].begin(), scripts[i].end(), char{1});
      if (c.world.asked > scripts[i].size() && failures < max_failures_per_tick)
        for (std::size_t k = scripts[i].size(); k < c.world.asked; ++k) {
          std::vector<char> s = scripts[i];
          s.resize(k, 0);
          s.push_back(1);
          scripts.push_back(std::move(s));
        }
      if (st == bt::Status::Success) continue;
      if (st == bt::Status::Failure && model::goal_holds(g, c.world.state())) continue;
      // A root Failure is ticked again (the action contract's rule 7). From a configuration
      // where nothing runs no run can fail within the tick (none completes in the tick it
      // starts in), so a Failure there is the same on every tick: a hole. After a run failed,
      // the next tick starts afresh from the state it left.
      if (st == bt::Status::Failure && from.runs.empty()) {
        if (hole_states.insert(state_key(c.world.state())).second) out.holes.push_back(c.world.state());
        continue;
      }
      std::vector<Run> runs;
      for (const std::int32_t n : ticker.running()) {
        Run r{n, 1, 0};
        const auto before = std::find_if(from.runs.begin(), from.runs.end(), [&](const Run& x) { return x.node == n; });
        if (before != from.runs.end()) {
          r.age = before->age + 1;
          r.fails = before->fails;
        } else {
          for (const auto& [a, f] : c.world.fates)
            if (a == tree.node(n).leaf) r.fails = f;
        }
        runs.push_back(r);
      }
      std::sort(runs.begin(), runs.end(), [](const Run& a, const Run& b) { return a.node < b.node; });
      c.runs = std::move(runs);
      if (seen.insert(key_of(c)).second) queue.push_back(std::move(c));
    }
  }
  out.complete = true;
  return out;
}

namespace {

// Whether `tree` ticked from `s` in the undisturbed symbolic world reaches Success.
bool reaches_goal(const model::Grounded& g, const bt::Tree& tree, const model::State& s, std::uint64_t max_ticks) {
  model::StripsWorld world(g);
  world.reset();
  world.set_state(s);
  Ticker ticker(tree);
  bt::Status st = bt::Status::Running;
  for (std::uint64_t t = 0; t < max_ticks && st == bt::Status::Running; ++t) st = ticker.tick(world);
  return st == bt::Status::Success;
}

bt::Status first_tick(const model::Grounded& g, const bt::Tree& tree, const model::State& s) {
  model::StripsWorld world(g);
  world.reset();
  world.set_state(s);
  Ticker ticker(tree);
  return ticker.tick(world);
}

}  // namespace

ClosureReport close_failure_holes(const Problem& p, bt::Tree& tree, bool fallback_last, const ClosureOptions& options,
                                  const SolveOptions& planning) {
  ClosureReport report;
  const model::Grounded& g = *p.grounded;
  // The derived and conditional regressions hold along the plan's states only (from_plan's
  // fallback to a Sequence with memory), so an alternative from a hole need not cover it.
  if (!options.enabled || tree.empty() || !Ticker::supports(tree) || model::has_derived(g) || model::has_conditional(g))
    return report;
  report.ran = true;
  std::unordered_set<std::string> found, unclosable;
  std::size_t plans = 0;
  const auto left = [&] { return options.work > report.work ? options.work - report.work : 0; };
  while (true) {
    const Exploration ex = explore_failures(p, tree, left(), options.max_failures_per_tick);
    report.work += ex.work;
    for (const model::State& h : ex.holes) found.insert(state_key(h));
    report.holes_found = static_cast<std::uint32_t>(found.size());
    report.holes_left = static_cast<std::uint32_t>(ex.holes.size());
    report.complete = ex.complete && ex.holes.empty();
    if (ex.holes.empty()) break;
    std::uint32_t closed = 0;
    for (const model::State& hole : ex.holes) {
      if (plans >= options.max_plans || left() == 0) break;
      if (unclosable.count(state_key(hole))) continue;
      // An alternative inserted for an earlier hole of this round may cover this one.
      if (first_tick(g, tree, hole) != bt::Status::Failure) continue;
      Problem sub = p;
      sub.init = hole;
      SolveOptions o = planning;
      o.failure_closure.enabled = false;
      o.limits.max_work = std::min(o.limits.max_work, left());
      o.search_work = std::min(o.search_work, left());
      o.exhaustive_work = std::min(o.exhaustive_work, left());
      // The quality passes may get suspicious_boost times their budget.
      o.quality_pass_work =
          std::min(o.quality_pass_work,
                   static_cast<std::uint64_t>(static_cast<double>(left()) / (1.0 + std::max(1.0, o.suspicious_boost))));
      const Result r = solve(sub, o);
      ++plans;
      report.work += r.stats.work + r.stats.search_work;
      if (r.status != Status::Solved) {
        unclosable.insert(state_key(hole));
        continue;
      }
      const std::vector<model::ActionId> plan = executed_plan(sub, r.tree);
      const bt::Tree branch = tree_from_plan(g, p.goal, plan, &hole);
      // The XML reader's depth limit holds for PA-BT's branch; the same for this one.
      if (!fits_as_last_branch(branch)) {
        unclosable.insert(state_key(hole));
        continue;
      }
      bt::Tree next = tree;
      if (next[0].kind != bt::NodeKind::Fallback) {
        next = bt::Tree::make_control(bt::NodeKind::Fallback, {next, branch});
      } else {
        const std::int32_t n = next.child_count(0);
        next.insert_child(0, fallback_last && n > 1 ? n - 1 : n, branch);
      }
      std::uint64_t budget = 64;
      for (const model::ActionId a : plan)
        budget += static_cast<std::uint64_t>(std::max(1, g.action(a).duration_ticks)) + 1;
      report.work += budget * next.size() / 16;
      // The plan's own tree reaches the goal from the hole; with the branches before it, it
      // must too, or the alternative is no closure.
      if (!reaches_goal(g, next, hole, 4 * budget)) {
        unclosable.insert(state_key(hole));
        continue;
      }
      tree = std::move(next);
      ++report.holes_closed;
      ++closed;
    }
    // Without budget for another exploration, the holes this round did not close are left.
    report.holes_left -= closed;
    if (closed == 0 || plans >= options.max_plans || left() == 0) break;
  }
  return report;
}

void close_failures(const Problem& p, const SolveOptions& options, Result& r, bool fallback_last) {
  if (r.status != Status::Solved) return;
  const ClosureReport c = close_failure_holes(p, r.tree, fallback_last, options.failure_closure, options);
  r.stats.closure_ran = c.ran;
  r.stats.closure_complete = c.complete;
  r.stats.holes_found = c.holes_found;
  r.stats.holes_closed = c.holes_closed;
  r.stats.holes_left = c.holes_left;
  r.stats.closure_work = c.work;
  r.stats.nodes = r.tree.size();
  r.stats.depth = r.tree.depth();
}

}  // namespace btforge::planner
