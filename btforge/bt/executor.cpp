#include "btforge/bt/executor.hpp"

#include <algorithm>

namespace btforge::bt {

Executor::Executor(const Tree& tree) : tree_(&tree) { reset(); }

void Executor::reset() {
  const std::size_t n = tree_->size();
  status_.assign(n, Status::Idle);
  previous_.assign(n, Status::Idle);
  memory_.assign(n, 0);
  halted_tick_.assign(n, 0);
  visits_ = 0;
}

Status Executor::tick(World& world) {
  ++tick_number_;
  status_.swap(previous_);
  std::fill(status_.begin(), status_.end(), Status::Idle);
  const Status root = tree_->empty() ? Status::Failure : tick_node(0, world);

  // An action (or memory node) that was Running and was not reached this tick is halted.
  const std::size_t n = tree_->size();
  const auto& nodes = tree_->nodes();
  for (std::size_t j = 0; j < n; ++j) {
    if (previous_[j] != Status::Running || status_[j] != Status::Idle) continue;
    // A Parallel that finished this tick has already halted its running children.
    if (nodes[j].kind == NodeKind::Action && halted_tick_[j] != tick_number_) world.halt(nodes[j].leaf);
    memory_[j] = 0;
  }
  if (on_status_change)
    for (std::size_t j = 0; j < n; ++j)
      if (previous_[j] != status_[j]) on_status_change(static_cast<std::int32_t>(j), previous_[j], status_[j]);
  world.advance();
  return root;
}

void Executor::halt_all(World& world) {
  const auto& nodes = tree_->nodes();
  for (std::size_t j = 0; j < nodes.size(); ++j) {
    if (status_[j] == Status::Running && nodes[j].kind == NodeKind::Action) world.halt(nodes[j].leaf);
  }
  std::fill(status_.begin(), status_.end(), Status::Idle);
  std::fill(previous_.begin(), previous_.end(), Status::Idle);
  std::fill(memory_.begin(), memory_.end(), 0);
}

void Executor::halt_subtree(std::int32_t i, World& world) {
  const auto& nodes = tree_->nodes();
  const std::int32_t end = i + nodes[i].size;
  for (std::int32_t j = i; j < end; ++j) {
    if (status_[j] == Status::Running) {
      if (nodes[j].kind == NodeKind::Action) world.halt(nodes[j].leaf);
      status_[j] = Status::Idle;
      // Keeps the end-of-tick sweep from halting it a second time. previous_ stays as it was,
      // so on_status_change still reports Running -> Idle for a node that was running.
      halted_tick_[j] = tick_number_;
    }
    memory_[j] = 0;
  }
}

Status Executor::tick_node(std::int32_t i, World& world) {
  ++visits_;
  const auto& nodes = tree_->nodes();
  const Node& node = nodes[i];
  const std::int32_t end = i + node.size;
  Status result = Status::Failure;
  switch (node.kind) {
    case NodeKind::Condition: result = world.evaluate(node.leaf) ? Status::Success : Status::Failure; break;
    case NodeKind::Action:
      result = previous_[i] == Status::Running ? world.resume(node.leaf) : world.start(node.leaf);
      break;
    case NodeKind::Sequence:
      result = Status::Success;
      for (std::int32_t c = i + 1; c < end; c += nodes[c].size) {
        result = tick_node(c, world);
        if (result != Status::Success) break;
      }
      break;
    case NodeKind::Fallback:
      result = Status::Failure;
      for (std::int32_t c = i + 1; c < end; c += nodes[c].size) {
        result = tick_node(c, world);
        if (result != Status::Failure) break;
      }
      break;
    case NodeKind::SequenceMemory:
    case NodeKind::FallbackMemory: {
      // Memory nodes resume from the child that was running and start over once they finish.
      const Status pass = node.kind == NodeKind::SequenceMemory ? Status::Success : Status::Failure;
      result = pass;
      std::int32_t index = 0;
      for (std::int32_t c = i + 1; c < end; c += nodes[c].size, ++index) {
        if (index < memory_[i]) continue;
        result = tick_node(c, world);
        if (result != pass) break;
      }
      memory_[i] = result == Status::Running ? index : 0;
      break;
    }
    case NodeKind::Parallel: {
      std::int32_t children = 0, successes = 0, failures = 0;
      for (std::int32_t c = i + 1; c < end; c += nodes[c].size) {
        ++children;
        const Status s = tick_node(c, world);
        successes += s == Status::Success;
        failures += s == Status::Failure;
      }
      const std::int32_t m = node.threshold == 0 ? children : node.threshold;
      if (successes >= m)
        result = Status::Success;
      else if (failures > children - m)
        result = Status::Failure;
      else
        result = Status::Running;
      if (result != Status::Running)
        for (std::int32_t c = i + 1; c < end; c += nodes[c].size) halt_subtree(c, world);
      break;
    }
  }
  status_[i] = result;
  return result;
}

}  // namespace btforge::bt
