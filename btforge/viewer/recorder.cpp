#include "btforge/viewer/recorder.hpp"

#include <cmath>

namespace btforge::viewer {

// Passes every call through to the real world; advance() and failed actions are reported to the
// recorder. It adds no randomness and no state, so an episode runs exactly as it would without.
class EpisodeRecorder::Wrapper : public sim::EpisodeWorld {
 public:
  Wrapper(EpisodeRecorder& recorder, sim::EpisodeWorld& inner) : recorder_(recorder), inner_(inner) {}
  void reset(std::uint64_t seed) override {
    inner_.reset(seed);
    recorder_.sample_initial();
  }
  std::string fault() const override { return inner_.fault(); }
  void report(sim::EpisodeResult& result) const override { inner_.report(result); }
  bool at_rest() const override {
    // Both episode loops ask this first in every tick (sim::SettlePause), so a leaf reached
    // after it is the tree's tick, not replanning checking preconditions after the last one.
    touched_ = false;
    return inner_.at_rest();
  }
  bool quiescent() const override { return inner_.quiescent(); }
  std::string dead_end() const override { return inner_.dead_end(); }
  const sim::SymbolicWorld* symbolic() const override { return inner_.symbolic(); }
  bool evaluate(bt::LeafId condition) override {
    touched_ = true;
    return inner_.evaluate(condition);
  }
  bt::Status start(bt::LeafId action) override { return noted(action, inner_.start(action)); }
  bt::Status resume(bt::LeafId action) override { return noted(action, inner_.resume(action)); }
  void halt(bt::LeafId action) override { inner_.halt(action); }
  // A tick of the tree reaches at least one leaf before it advances the world; a settling pause
  // only advances it.
  void advance() override {
    inner_.advance();
    recorder_.end_tick(touched_);
    touched_ = false;
  }

 private:
  bt::Status noted(bt::LeafId action, bt::Status status) {
    touched_ = true;
    if (status == bt::Status::Failure) recorder_.action_failed(action);
    return status;
  }
  mutable bool touched_ = false;
  EpisodeRecorder& recorder_;
  sim::EpisodeWorld& inner_;
};

EpisodeRecorder::EpisodeRecorder(const model::Grounded& grounded, sim::EpisodeWorld& world, std::string world_name)
    : EpisodeRecorder(grounded, world, std::move(world_name), make_body_probe(world)) {}

EpisodeRecorder::EpisodeRecorder(const model::Grounded& grounded, sim::EpisodeWorld& world, std::string world_name,
                                 std::unique_ptr<BodyProbe> probe)
    : grounded_(grounded), inner_(world), wrapper_(std::make_unique<Wrapper>(*this, world)), probe_(std::move(probe)) {
  recording_.domain = grounded.domain != nullptr ? grounded.domain->name : "";
  recording_.world = std::move(world_name);
  recording_.vocabulary = &grounded.vocabulary;
  if (grounded.literal_count() <= kMaxRecordedLiterals) {
    for (std::size_t l = 0; l < grounded.literal_count(); ++l) recorded_literals_.push_back(static_cast<bt::LeafId>(l));
  } else {
    recorded_literals_.assign(grounded.goal.begin(), grounded.goal.end());
  }
  for (std::size_t i = 0; i < recorded_literals_.size(); ++i) {
    const bt::LeafId l = recorded_literals_[i];
    recording_.literal_names.push_back(grounded.literal_name(l));
    for (model::LiteralId g : grounded.goal)
      if (g == l) recording_.goal.push_back(static_cast<std::int32_t>(i));
  }
  if (probe_) recording_.scene = probe_->scene();
}

EpisodeRecorder::~EpisodeRecorder() = default;

sim::EpisodeWorld& EpisodeRecorder::world() { return *wrapper_; }

std::function<void(std::uint64_t, std::int32_t, bt::Status, bt::Status)> EpisodeRecorder::status_sink(
    std::function<void(std::uint64_t, std::int32_t, bt::Status, bt::Status)> also) {
  return [this, also = std::move(also)](std::uint64_t tick, std::int32_t node, bt::Status from, bt::Status to) {
    const auto version = static_cast<std::int32_t>(recording_.trees.empty() ? 0 : recording_.trees.size() - 1);
    recording_.changes.push_back(StatusChange{tick, version, node, to});
    if (also) also(tick, node, from, to);
  };
}

void EpisodeRecorder::observe_tree(std::uint64_t tick, const bt::Tree& tree) {
  if (!recording_.trees.empty() && recording_.trees.back().tree == tree) return;
  if (!recording_.trees.empty()) {
    const std::size_t before = recording_.trees.back().tree.size();
    recording_.events.push_back(
        {tick, Event::Kind::Replan,
         "replan: the tree grew from " + std::to_string(before) + " to " + std::to_string(tree.size()) + " nodes"});
  }
  recording_.trees.push_back(TreeVersion{tick, tree});
}

void EpisodeRecorder::finish(const sim::EpisodeResult& result, std::uint64_t seed) {
  recording_.seed = seed;
  recording_.outcome = sim::to_string(result.outcome);
  recording_.reason = result.reason;
  recording_.ticks = tick_;
}

std::vector<std::int32_t> EpisodeRecorder::true_literals() const {
  std::vector<std::int32_t> out;
  for (std::size_t i = 0; i < recorded_literals_.size(); ++i)
    if (inner_.evaluate(recorded_literals_[i])) out.push_back(static_cast<std::int32_t>(i));
  return out;
}

void EpisodeRecorder::sample_initial() {
  tick_ = 0;
  recording_.changes.clear();
  recording_.paused.clear();
  recording_.true_literals.clear();
  recording_.frames.clear();
  // Replan events belong to the trees observed; keep those, drop the rest of an earlier run.
  std::vector<Event> kept;
  for (const Event& e : recording_.events)
    if (e.kind == Event::Kind::Replan) kept.push_back(e);
  recording_.events = std::move(kept);
  recording_.initial_true = true_literals();
  goal_holds_.assign(recording_.goal.size(), false);
  for (std::size_t g = 0; g < recording_.goal.size(); ++g)
    for (std::int32_t t : recording_.initial_true) goal_holds_[g] = goal_holds_[g] || t == recording_.goal[g];
  if (probe_) {
    recording_.initial = probe_->frame();
    drops_ = probe_->drops();
    knocks_ = probe_->knocks();
  }
}

void EpisodeRecorder::action_failed(bt::LeafId action) {
  const std::string& name = grounded_.action(action).name;
  std::string text = name + " failed";
  if (probe_) {
    // The physics world names the skill's reason as "place(green,red): target occupied".
    const std::string why = probe_->last_failure();
    if (why.rfind(name + ": ", 0) == 0) text += ": " + why.substr(name.size() + 2);
  }
  recording_.events.push_back({tick_, Event::Kind::ActionFailure, std::move(text)});
}

namespace {

// The brick that moved farthest between two frames (a knock sends one back to its start).
std::size_t farthest_moved(const BodyFrame& before, const BodyFrame& after) {
  std::size_t best = 0;
  double best_distance = -1.0;
  for (std::size_t i = 0; i < after.bricks.size() && i < before.bricks.size(); ++i) {
    const double d = std::hypot(after.bricks[i][0] - before.bricks[i][0], after.bricks[i][1] - before.bricks[i][1],
                                after.bricks[i][2] - before.bricks[i][2]);
    if (d > best_distance) best_distance = d, best = i;
  }
  return best;
}

}  // namespace

void EpisodeRecorder::end_tick(bool tree_ticked) {
  const std::uint64_t tick = tick_++;
  if (!tree_ticked) recording_.paused.push_back(tick);
  recording_.true_literals.push_back(true_literals());
  const auto& now = recording_.true_literals.back();
  for (std::size_t g = 0; g < recording_.goal.size(); ++g) {
    bool holds = false;
    for (std::int32_t t : now) holds = holds || t == recording_.goal[g];
    if (holds == goal_holds_[g]) continue;
    goal_holds_[g] = holds;
    const std::string& name = recording_.literal_names[bt::to_index(recording_.goal[g])];
    recording_.events.push_back({tick, holds ? Event::Kind::GoalTrue : Event::Kind::GoalFalse,
                                 "goal " + name + (holds ? " holds" : " no longer holds")});
  }
  if (!probe_) return;
  const BodyFrame& before = recording_.frames.empty() ? recording_.initial : recording_.frames.back();
  BodyFrame frame = probe_->frame();
  const auto brick_name = [this](std::size_t i) { return recording_.scene->bricks[i]; };
  if (probe_->drops() > drops_) {
    const int held = before.gripper.grasped;
    recording_.events.push_back({tick, Event::Kind::Drop,
                                 held >= 0 ? "drop: " + brick_name(bt::to_index(held)) + " fell from the gripper"
                                           : "drop: a brick fell from the gripper"});
  }
  if (probe_->knocks() > knocks_)
    recording_.events.push_back(
        {tick, Event::Kind::Knock,
         "knock: " + brick_name(farthest_moved(before, frame)) + " was knocked back to its start"});
  drops_ = probe_->drops();
  knocks_ = probe_->knocks();
  recording_.frames.push_back(std::move(frame));
}

}  // namespace btforge::viewer
