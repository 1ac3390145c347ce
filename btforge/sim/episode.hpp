#pragma once
// Episodes: run a tree from a reset state until it succeeds, fails, or hits the tick limit.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "btforge/bt/executor.hpp"
#include "btforge/bt/tree.hpp"
#include "btforge/model/domain.hpp"

namespace btforge::sim {

enum class Outcome { Success, Failure, Timeout, Error };
const char* to_string(Outcome outcome);

// When an episode ends (`--until`, docs/ARCHITECTURE.md "The action contract", rule 7): only once the tree succeeds,
// ticking a failed tree again each tick as a robot that ticks its tree at 10 Hz does (Goal, the default), or at the
// first Success or Failure of the root (Status, the thesis's rule). Both end at max_ticks (Timeout), a fault (Error) or
// a dead end (Failure). Goal also ends at once, as a Failure whose reason starts "stuck:", when ticking again cannot
// change anything: the root failed in a tick that began and ended with no action running, in a world that is quiescent.
// Such a tick reads the state and makes starts that fail (which change nothing), so every later
// tick would repeat it; a dead tree costs one tick, as under Status.
enum class Until { Status, Goal };
const char* to_string(Until until);
// "status" or "goal"; false for anything else.
bool parse_until(const std::string& text, Until& until);

struct EpisodeOptions {
  std::uint64_t max_ticks = 1000;
  Until until = Until::Goal;
  std::uint64_t seed = 0;
  // While something in the world moves on its own (EpisodeWorld::at_rest false: a dropped brick
  // falling and settling) the tree is not ticked, for at most this many ticks in a row: the
  // robot waits for the scene to be still before it looks again.
  std::uint64_t settle_ticks = 30;
  // Called for every node whose status changes, with the 0-based tick it changed in (traces:
  // bt::TraceRecorder::episode_sink()). Left empty, the executor skips its change scan.
  std::function<void(std::uint64_t tick, std::int32_t node, bt::Status previous, bt::Status now)> on_status_change;
  // Called before every tick with the tree about to be ticked by an episode whose tree changes as
  // it runs (replanning's working copy, btforge/replan/replan.hpp); the viewer's recorder follows
  // it. run_episode never calls it: its tree is fixed. May be empty.
  std::function<void(std::uint64_t tick, const bt::Tree& tree)> on_tree;
  // Polled before every tick (Ctrl-C: a physics episode can run for many seconds); true ends the
  // episode at once with EpisodeResult::interrupted set, and it counts as no episode. May be empty.
  std::function<bool()> stop;
  // Polled before every stop_interval-th tick only (0 counts as 1): the GA's symbolic episodes,
  // whose ticks take tens of nanoseconds, still end within a few thousand ticks of a Ctrl-C.
  std::uint64_t stop_interval = 1;
};

// Pose of a body at the end of an episode (physics world).
struct BodyPose {
  std::string name;
  double position[3] = {0.0, 0.0, 0.0};          // m
  double orientation[4] = {1.0, 0.0, 0.0, 0.0};  // unit quaternion w, x, y, z
};

// The most executed actions an EpisodeResult names (EpisodeResult::executed_count counts them all).
inline constexpr std::size_t kListedActions = 10000;

struct EpisodeResult {
  Outcome outcome = Outcome::Failure;
  bool interrupted = false;  // EpisodeOptions::stop ended it before its end: not a result
  std::uint64_t ticks = 0;
  double sim_seconds = 0.0;
  std::uint64_t node_visits = 0;
  // The executed actions' ground names, in order: the first kListedActions of them. An episode
  // of a billion ticks may execute a billion actions, and a name takes tens of bytes.
  std::vector<std::string> executed_actions;
  std::uint64_t executed_count = 0;      // all of them: more than executed_actions holds when it was cut
  std::vector<std::string> unmet_goals;  // ground names
  double goal_error_mm = 0.0;            // physics: brick position error against goal poses
  // The executed actions' declared costs (model::executed_cost): 0 unless the domain declares them.
  double action_cost = 0.0;
  std::string reason;                    // why it failed / errored, when it did ("unrecoverable: ..." for a dead end)
  std::uint64_t tree_failures = 0;       // ticks in which the root returned Failure (Until::Goal goes on)
  std::uint64_t failures_recovered = 0;  // replanning: times the tree failed and the episode went on
  double cost = 0.0;
  // The nodes the cost's per-node term counted: the tree's, or the grown tree's at the end of a
  // replanning episode (btforge/replan/replan.hpp).
  std::size_t tree_nodes = 0;
  std::vector<BodyPose> final_poses;  // physics: every brick's pose at the end (empty elsewhere)
};

class SymbolicWorld;

// A world an episode can run in: resettable from a seed, and able to report how far from the goal
// it ended. Symbolic and physics worlds implement it.
class EpisodeWorld : public bt::World {
 public:
  // Back to the domain's initial state; disturbances draw from a generator seeded with `seed`.
  virtual void reset(std::uint64_t seed) = 0;
  // Non-empty when the world can no longer go on (e.g. a numerical blow-up): the episode ends
  // with Outcome::Error and this reason.
  virtual std::string fault() const { return {}; }
  // Non-empty when the world knows the tree cannot go on (a brick lies where no action of the
  // domain can move it from, e.g. across the target of a place): the episode ends with
  // Outcome::Failure and the reason "unrecoverable: " + this.
  virtual std::string dead_end() const { return {}; }
  // Fills executed_actions (at most kListedActions), executed_count, action_cost, unmet_goals and
  // goal_error_mm after the episode.
  virtual void report(EpisodeResult& result) const = 0;
  // False while something moves on its own (a dropped brick falling or settling).
  virtual bool at_rest() const { return true; }
  // Asked when no action runs: true when nothing can then change unless the tree starts one
  // (nothing moves, no disturbance is pending). The "stuck" end of Until::Goal asks it; a world
  // that cannot tell says false, and a dead tree then runs to the tick limit.
  virtual bool quiescent() const { return false; }
  // The STRIPS world this is, or passes every call through to (the viewer's recorder); nullptr
  // for other worlds. Replanning reads its state and executed actions (btforge/replan/replan.cpp), so a
  // wrapper that hid it would change how an episode runs.
  virtual const SymbolicWorld* symbolic() const { return nullptr; }
  // Jumps over at most `most` coming ticks that would repeat the tick that just ended exactly
  // (the tree resumes the one running action and nothing changes) and says how many; 0 where the
  // world cannot tell. run_episode then counts them as ticked: same outcome, ticks and cost.
  virtual std::uint64_t skip_quiet_ticks(std::uint64_t most) {
    (void)most;
    return 0;
  }
};

// The "stuck" test of Until::Goal for one tick. `before` is the root's status after the previous
// tick of the tree (Idle before the first): Running there is the only way an action can still
// run, because Running rises from a running action to the root unless a Parallel ends, and a
// Parallel that ends halts its children. So a root Failure after a tick that followed no Running
// root began and ended with nothing running.
inline bool stuck(bt::Status before, bt::Status now, const EpisodeWorld& world) {
  return now == bt::Status::Failure && before != bt::Status::Running && world.quiescent();
}
// The reason of an episode that ended stuck.
std::string stuck_reason();

// The waiting of EpisodeOptions::settle_ticks: pauses() says whether this tick should only
// advance the world. Once the limit is spent the tree is ticked again until the world has been
// at rest once (a brick that creeps for ever does not stall the tree).
class SettlePause {
 public:
  explicit SettlePause(std::uint64_t limit) : limit_(limit) {}
  bool pauses(const EpisodeWorld& world) {
    if (world.at_rest()) {
      paused_ = 0;
      return false;
    }
    if (paused_ >= limit_) return false;
    ++paused_;
    return true;
  }

 private:
  std::uint64_t limit_;
  std::uint64_t paused_ = 0;
};

// Resets the world with options.seed and ticks the tree (not while the world settles, see
// settle_ticks) until Success, Failure, a fault or options.max_ticks; then fills the result and
// its cost.
EpisodeResult run_episode(const bt::Tree& tree, EpisodeWorld& world, const EpisodeOptions& options,
                          const model::CostWeights& weights);

// The thesis's cost: mm of brick error + per-node weight, plus the optional penalties, plus the
// executed actions' declared costs where the domain declares them (the task's own metric, so a
// tree that reaches the goal by dearer actions costs more, as its plan does).
double episode_cost(const EpisodeResult& result, std::size_t tree_nodes, const model::CostWeights& w);
// What episode_cost adds up for this domain, for reports: "action costs + 0.1 per node + 100 per
// unmet goal literal + 1 per mm of brick error" (terms of weight 0 left out, and the brick error
// unless `physics_world`: elsewhere no brick has a pose, so the term is always 0).
std::string cost_terms(const model::Domain& domain, bool physics_world);

}  // namespace btforge::sim
