#pragma once
// Test support at the level of btforge/sim (header-only; tests/dependency_rule.sh lets it include
// btforge/sim and below, and the tests of the modules above sim include it).
//
// OpaqueWorld passes every call through to a symbolic world but does not say it is one
// (symbolic() stays nullptr), as a physics world or any other world would: the paths the GA and
// replanning take for such worlds then run in a world as fast and as deterministic as the symbolic one.
#include <cstdint>
#include <memory>

#include "btforge/model/grounding.hpp"
#include "btforge/sim/episode.hpp"
#include "btforge/sim/symbolic_world.hpp"

namespace btforge::sim::testing {

class OpaqueWorld : public sim::EpisodeWorld {
 public:
  // Wraps `inner`, which must outlive it.
  explicit OpaqueWorld(sim::SymbolicWorld& inner) : inner_(&inner) {}
  // Wraps a symbolic world of its own on `grounded`.
  explicit OpaqueWorld(const model::Grounded& grounded)
      : owned_(std::make_unique<sim::SymbolicWorld>(grounded)), inner_(owned_.get()) {}

  void reset(std::uint64_t seed) override { inner_->reset(seed); }
  void report(sim::EpisodeResult& result) const override { inner_->report(result); }
  bool quiescent() const override { return inner_->quiescent(); }
  bool evaluate(bt::LeafId c) override { return inner_->evaluate(c); }
  bt::Status start(bt::LeafId a) override { return inner_->start(a); }
  bt::Status resume(bt::LeafId a) override { return inner_->resume(a); }
  void halt(bt::LeafId a) override { inner_->halt(a); }
  void advance() override { inner_->advance(); }

 private:
  std::unique_ptr<sim::SymbolicWorld> owned_;
  sim::SymbolicWorld* inner_;
};

}  // namespace btforge::sim::testing
