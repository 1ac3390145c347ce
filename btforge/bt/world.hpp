#pragma once
// What a tree acts in. One tick is 0.1 s of simulated time in every world. The executor calls
// evaluate/start/resume/halt while it ticks the tree, then advance() once per tick.
#include "btforge/bt/status.hpp"
#include "btforge/bt/tree.hpp"

namespace btforge::bt {

constexpr double kTickSeconds = 0.1;

class World {
 public:
  virtual ~World() = default;
  // Conditions never return Running.
  virtual bool evaluate(LeafId condition) = 0;
  // Begin executing an action that is not running. Running, Success or Failure.
  virtual Status start(LeafId action) = 0;
  // Continue an action that returned Running on the previous tick.
  virtual Status resume(LeafId action) = 0;
  // The action was Running and is no longer reached: stop it cleanly.
  virtual void halt(LeafId action) = 0;
  // Advance simulated time by one tick (kTickSeconds).
  virtual void advance() = 0;
};

}  // namespace btforge::bt
