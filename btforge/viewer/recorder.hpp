#pragma once
// Records one episode into a viewer::Recording without changing how it runs: the episode is run
// in world(), a pass-through wrapper round the real world that samples it after every advance()
// (once per tick, paused or not) and notes every action that fails. Node statuses come through
// status_sink() (sim::EpisodeOptions::on_status_change); with replanning, observe_tree() before
// every tick notices the tree changing (sim::EpisodeOptions::on_tree).
//
//   viewer::EpisodeRecorder recorder(grounded, *world, "physics");
//   options.on_status_change = recorder.status_sink();
//   recorder.observe_tree(0, tree);
//   auto result = sim::run_episode(tree, recorder.world(), options, weights);
//   recorder.finish(result, options.seed);
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "btforge/bt/tree.hpp"
#include "btforge/model/grounding.hpp"
#include "btforge/sim/episode.hpp"
#include "btforge/viewer/recording.hpp"

namespace btforge::viewer {

// Reads the bodies of a world that has them (the physics world, see btforge/viewer/physics_probe.cpp).
class BodyProbe {
 public:
  virtual ~BodyProbe() = default;
  virtual SceneInfo scene() const = 0;
  virtual BodyFrame frame() const = 0;
  // Disturbance counters since reset: they tell which disturbance happened in a tick.
  virtual std::uint64_t drops() const = 0;
  virtual std::uint64_t knocks() const = 0;
  // Why the last skill failed, "" when none did (appended to action-failure events).
  virtual std::string last_failure() const = 0;
};

// Recordings hold every literal's truth per tick only for domains up to this many literals;
// larger ones record the goal literals only (a 10^6-literal state per tick fits no page).
inline constexpr std::size_t kMaxRecordedLiterals = 4096;

class EpisodeRecorder {
 public:
  // `world` must outlive the recorder; `world_name` is what the page calls it. The body probe is
  // found by make_body_probe() (nullptr for the symbolic world).
  EpisodeRecorder(const model::Grounded& grounded, sim::EpisodeWorld& world, std::string world_name);
  // With the given probe (nullptr: no bodies) instead of make_body_probe(world)'s.
  EpisodeRecorder(const model::Grounded& grounded, sim::EpisodeWorld& world, std::string world_name,
                  std::unique_ptr<BodyProbe> probe);
  ~EpisodeRecorder();
  EpisodeRecorder(const EpisodeRecorder&) = delete;
  EpisodeRecorder& operator=(const EpisodeRecorder&) = delete;

  // The world to run the episode in.
  sim::EpisodeWorld& world();
  // For sim::EpisodeOptions::on_status_change; calls `also` too (e.g. a trace recorder's sink).
  std::function<void(std::uint64_t, std::int32_t, bt::Status, bt::Status)> status_sink(
      std::function<void(std::uint64_t, std::int32_t, bt::Status, bt::Status)> also = nullptr);
  // The tree about to be ticked in `tick`; a tree that differs from the last one observed starts
  // a new version and, after the first, a replan event.
  void observe_tree(std::uint64_t tick, const bt::Tree& tree);
  // Outcome, reason and tick count from the episode's result.
  void finish(const sim::EpisodeResult& result, std::uint64_t seed);

  const Recording& recording() const { return recording_; }

 private:
  class Wrapper;
  void sample_initial();
  void end_tick(bool tree_ticked);
  void action_failed(bt::LeafId action);
  std::vector<std::int32_t> true_literals() const;

  const model::Grounded& grounded_;
  sim::EpisodeWorld& inner_;
  std::unique_ptr<Wrapper> wrapper_;
  std::unique_ptr<BodyProbe> probe_;
  std::vector<bt::LeafId> recorded_literals_;  // LiteralIds behind Recording::literal_names
  Recording recording_;
  std::uint64_t tick_ = 0;  // the tick in progress: advance()s seen since reset
  std::uint64_t drops_ = 0, knocks_ = 0;
  std::vector<bool> goal_holds_;
};

// The probe for `world` when it has bodies, else nullptr. Defined in btforge/viewer/physics_probe.cpp in
// builds with the physics world, in btforge/viewer/no_physics_probe.cpp otherwise.
std::unique_ptr<BodyProbe> make_body_probe(sim::EpisodeWorld& world);

}  // namespace btforge::viewer
