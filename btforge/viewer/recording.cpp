#include "btforge/viewer/recording.hpp"

namespace btforge::viewer {

const char* to_string(Event::Kind kind) {
  switch (kind) {
    case Event::Kind::Drop: return "drop";
    case Event::Kind::Knock: return "knock";
    case Event::Kind::ActionFailure: return "action_failure";
    case Event::Kind::Replan: return "replan";
    case Event::Kind::GoalTrue: return "goal_true";
    case Event::Kind::GoalFalse: return "goal_false";
  }
  return "?";
}

std::size_t Recording::version_at(std::uint64_t tick) const {
  std::size_t version = 0;
  for (std::size_t v = 0; v < trees.size(); ++v)
    if (trees[v].from_tick <= tick) version = v;
  return version;
}

std::vector<bt::Status> Recording::statuses_at(std::uint64_t tick) const {
  if (trees.empty()) return {};
  const std::size_t version = version_at(tick);
  std::vector<bt::Status> status(trees[version].tree.size(), bt::Status::Idle);
  for (const StatusChange& c : changes) {
    if (c.tick > tick) break;
    if (static_cast<std::size_t>(c.version) != version) continue;
    if (bt::IdSpan<bt::Status, std::int32_t>(status).contains(c.node)) status[bt::to_index(c.node)] = c.to;
  }
  return status;
}

}  // namespace btforge::viewer
