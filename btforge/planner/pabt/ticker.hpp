#pragma once
// A ticker for the planner's own trees (Sequence, Fallback, Condition, Action: no memory, no
// Parallel) with bt::Executor's semantics, at a cost proportional to the nodes a tick visits
// instead of the tree's size: planning ticks a tree of ~20k nodes thousands of times while it
// grows, and bt::Executor clears and sweeps per-node arrays every tick and on every reset. The
// planner's results are checked with bt::Executor in the tests.
#include <cstdint>
#include <vector>

#include "btforge/bt/ids.hpp"
#include "btforge/bt/status.hpp"
#include "btforge/bt/tree.hpp"
#include "btforge/bt/world.hpp"

namespace btforge::planner {

class Ticker {
 public:
  explicit Ticker(const bt::Tree& tree) : tree_(&tree) { status_.assign(tree.size(), bt::Status::Idle); }

  // True when the tree holds only node kinds this ticker implements.
  static bool supports(const bt::Tree& tree) {
    for (const auto& n : tree.nodes())
      if (n.kind == bt::NodeKind::Parallel || n.kind == bt::NodeKind::SequenceMemory ||
          n.kind == bt::NodeKind::FallbackMemory)
        return false;
    return true;
  }

  bt::Status tick(bt::World& world) {
    clear_visited();
    running_before_.swap(running_now_);
    running_now_.clear();
    const bt::Status root = tree_->empty() ? bt::Status::Failure : tick_node(0, world);
    for (std::int32_t r : running_before_)
      if (status_[r] == bt::Status::Idle) world.halt(tree_->node(r).leaf);
    world.advance();
    return root;
  }

  // Nodes the last tick visited, in tick (pre-)order, and their statuses.
  const std::vector<std::int32_t>& visited() const { return visited_; }
  bt::Status status(std::int32_t i) const { return status_[i]; }
  // Action nodes that returned Running on the last tick.
  const std::vector<std::int32_t>& running() const { return running_now_; }

  // The next tick continues from a configuration in which the last tick left `running` (action
  // nodes in tick order) Running: the failure closure (btforge/planner/failure_closure.cpp)
  // ticks one ticker from many configurations instead of copying its per-node statuses, which a
  // tick clears before it reads them.
  void continue_from(const std::vector<std::int32_t>& running) {
    clear_visited();
    running_now_ = running;
  }

  // The tree changed (only between ticks that ran no action): forget everything.
  void reset() {
    clear_visited();
    running_before_.clear();
    running_now_.clear();
    status_.resize(tree_->size(), bt::Status::Idle);
  }

 private:
  void clear_visited() {
    for (std::int32_t i : visited_) status_[i] = bt::Status::Idle;
    visited_.clear();
  }
  bool was_running(std::int32_t i) const {
    for (std::int32_t r : running_before_)
      if (r == i) return true;
    return false;
  }
  bt::Status tick_node(std::int32_t i, bt::World& world) {
    const bt::Node& node = tree_->node(i);
    visited_.push_back(i);
    bt::Status result = bt::Status::Failure;
    const std::int32_t end = i + node.size;
    switch (node.kind) {
      case bt::NodeKind::Condition:
        result = world.evaluate(node.leaf) ? bt::Status::Success : bt::Status::Failure;
        break;
      case bt::NodeKind::Action:
        result = was_running(i) ? world.resume(node.leaf) : world.start(node.leaf);
        if (result == bt::Status::Running) running_now_.push_back(i);
        break;
      case bt::NodeKind::Sequence:
        result = bt::Status::Success;
        for (std::int32_t c = i + 1; c < end; c += tree_->node(c).size) {
          result = tick_node(c, world);
          if (result != bt::Status::Success) break;
        }
        break;
      case bt::NodeKind::Fallback:
        for (std::int32_t c = i + 1; c < end; c += tree_->node(c).size) {
          result = tick_node(c, world);
          if (result != bt::Status::Failure) break;
        }
        break;
      default:  // not supported (see supports()); treated as failure
        result = bt::Status::Failure;
        break;
    }
    status_[i] = result;
    return result;
  }

  const bt::Tree* tree_;
  bt::IdVector<bt::Status, std::int32_t> status_;  // by node
  std::vector<std::int32_t> visited_;
  std::vector<std::int32_t> running_before_, running_now_;
};

}  // namespace btforge::planner
