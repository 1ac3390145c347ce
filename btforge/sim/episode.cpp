#include "btforge/sim/episode.hpp"

#include <algorithm>
#include <sstream>
#include <utility>

namespace btforge::sim {

const char* to_string(Outcome outcome) {
  switch (outcome) {
    case Outcome::Success: return "success";
    case Outcome::Failure: return "failure";
    case Outcome::Timeout: return "timeout";
    case Outcome::Error: return "error";
  }
  return "?";
}

const char* to_string(Until until) { return until == Until::Goal ? "goal" : "status"; }

bool parse_until(const std::string& text, Until& until) {
  if (text == "goal")
    until = Until::Goal;
  else if (text == "status")
    until = Until::Status;
  else
    return false;
  return true;
}

std::string stuck_reason() {
  return "stuck: the tree failed with no action running in a world that cannot change on its own";
}

double episode_cost(const EpisodeResult& result, std::size_t tree_nodes, const model::CostWeights& w) {
  double cost = w.per_millimetre * result.goal_error_mm + w.per_node * static_cast<double>(tree_nodes) +
                w.per_unmet_goal * static_cast<double>(result.unmet_goals.size()) +
                w.per_tick * static_cast<double>(result.ticks) + result.action_cost;
  if (result.outcome == Outcome::Failure || result.outcome == Outcome::Error) cost += w.failure;
  if (result.outcome == Outcome::Timeout) cost += w.timeout;
  return cost;
}

std::string cost_terms(const model::Domain& domain, bool physics_world) {
  const model::CostWeights& w = domain.cost;
  std::vector<std::string> terms;
  auto number = [](double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  };
  if (domain.action_costs) terms.push_back("action costs");
  if (w.per_node != 0.0) terms.push_back(number(w.per_node) + " per node");
  if (w.per_unmet_goal != 0.0) terms.push_back(number(w.per_unmet_goal) + " per unmet goal literal");
  if (physics_world && w.per_millimetre != 0.0)
    terms.push_back(number(w.per_millimetre) + " per mm of brick error (physics)");
  if (w.per_tick != 0.0) terms.push_back(number(w.per_tick) + " per tick");
  if (w.failure != 0.0) terms.push_back(number(w.failure) + " per failure");
  if (w.timeout != 0.0) terms.push_back(number(w.timeout) + " per timeout");
  std::string out;
  for (const auto& t : terms) out += (out.empty() ? "" : " + ") + t;
  return out.empty() ? "0" : out;
}

EpisodeResult run_episode(const bt::Tree& tree, EpisodeWorld& world, const EpisodeOptions& options,
                          const model::CostWeights& weights) {
  world.reset(options.seed);
  bt::Executor executor(tree);
  EpisodeResult result;
  // result.ticks counts finished ticks, so during a tick it is that tick's 0-based index.
  if (options.on_status_change)
    executor.on_status_change = [&options, &result](std::int32_t node, bt::Status previous, bt::Status now) {
      options.on_status_change(result.ticks, node, previous, now);
    };
  bt::Status status = bt::Status::Idle;  // the root after the last tick of the tree
  bt::Status before = bt::Status::Idle;  // and after the one before it
  SettlePause settle(options.settle_ticks);
  std::uint64_t skipped_visits = 0;  // the visits the skipped ticks would have made
  const std::uint64_t stop_interval = std::max<std::uint64_t>(1, options.stop_interval);
  for (std::uint64_t pass = 0; result.ticks < options.max_ticks; ++pass) {
    if (options.stop && pass % stop_interval == 0 && options.stop()) {
      result.interrupted = true;
      result.reason = "interrupted";
      break;
    }
    bool ticked = false;
    std::uint64_t tick_visits = 0;
    if (settle.pauses(world)) {
      world.advance();
    } else {
      const std::uint64_t visits_before = executor.visits();
      before = std::exchange(status, executor.tick(world));
      tick_visits = executor.visits() - visits_before;
      ticked = true;
    }
    ++result.ticks;
    // Ticks that would repeat this one exactly (same visits, no status change to trace).
    if (ticked && status == bt::Status::Running && result.ticks < options.max_ticks) {
      const std::uint64_t skipped = world.skip_quiet_ticks(options.max_ticks - result.ticks);
      result.ticks += skipped;
      skipped_visits += skipped * tick_visits;
    }
    if (std::string fault = world.fault(); !fault.empty()) {
      result.outcome = Outcome::Error;
      result.reason = std::move(fault);
      break;
    }
    if (std::string dead_end = world.dead_end(); !dead_end.empty()) {
      result.outcome = Outcome::Failure;
      result.reason = "unrecoverable: " + dead_end;
      break;
    }
    if (status == bt::Status::Success) break;
    if (status == bt::Status::Failure && ticked) {
      ++result.tree_failures;
      if (options.until == Until::Status) break;
      if (stuck(before, status, world)) {
        result.outcome = Outcome::Failure;
        result.reason = stuck_reason();
        break;
      }
    }
  }
  if (result.reason.empty()) {
    if (status == bt::Status::Success) {
      result.outcome = Outcome::Success;
    } else if (status == bt::Status::Failure && options.until == Until::Status) {
      result.outcome = Outcome::Failure;
      result.reason = "the tree returned failure";
    } else {
      result.outcome = Outcome::Timeout;
      result.reason = "tick limit " + std::to_string(options.max_ticks) + " reached (raise it with --max-ticks)";
      if (result.tree_failures > 0)
        result.reason += " (the tree failed in " + std::to_string(result.tree_failures) + " tick(s))";
    }
  }
  if (result.outcome != Outcome::Error) executor.halt_all(world);
  result.node_visits = executor.visits() + skipped_visits;
  result.sim_seconds = static_cast<double>(result.ticks) * bt::kTickSeconds;
  world.report(result);
  result.tree_nodes = tree.size();
  result.cost = episode_cost(result, tree.size(), weights);
  return result;
}

}  // namespace btforge::sim
