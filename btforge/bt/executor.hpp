#pragma once
// Ticks a Tree against a World with the thesis's semantics (docs/ARCHITECTURE.md, "Data flow": Tree).
#include <cstdint>
#include <functional>
#include <vector>

#include "btforge/bt/status.hpp"
#include "btforge/bt/tree.hpp"
#include "btforge/bt/world.hpp"

namespace btforge::bt {

class Executor {
 public:
  // The tree must outlive the executor and stay unchanged while it is used (call reset() after
  // changing it).
  explicit Executor(const Tree& tree);

  // One tick: ticks the root once, halts actions that were Running and were not reached,
  // then calls world.advance(). Returns the root's status.
  Status tick(World& world);
  // Halts every running action and forgets memory: the tree starts over on the next tick.
  void halt_all(World& world);
  // Forget all state without calling the world (e.g. after the world was reset).
  void reset();

  // Status each node returned on the last tick (Idle if it was not reached).
  const std::vector<Status>& last_status() const { return status_; }
  // Node visits since construction or reset (a node ticked once counts once).
  std::uint64_t visits() const { return visits_; }

  // Called for every node whose status changes between ticks (for traces); may be empty.
  std::function<void(std::int32_t node, Status previous, Status now)> on_status_change;

 private:
  Status tick_node(std::int32_t i, World& world);
  void halt_subtree(std::int32_t i, World& world);

  const Tree* tree_;
  std::vector<Status> status_;        // this tick's status per node (Idle = not reached)
  std::vector<Status> previous_;      // last tick's
  std::vector<std::int32_t> memory_;  // memory nodes: index of the child to resume from
  std::vector<std::int32_t> running_now_, running_before_;
  std::vector<std::uint64_t> halted_tick_;  // tick in which a Parallel halted the node
  std::uint64_t tick_number_ = 0;           // never reset, so stale halted_tick_ entries never match
  std::uint64_t visits_ = 0;
};

}  // namespace btforge::bt
