#pragma once
// The physics world's time stepper. CPodes (BDF, Newton) builds its Newton matrix from a dense
// difference-quotient Jacobian: one realization of the whole system per state variable. Simbody's
// CPodesIntegrator hands CPodes every q and u, those of the sleeping (locked) bricks included,
// whose derivatives are zero by construction; with 12 bricks that is 164 variables where a drop
// moves 2-3 bricks (34-47), and the Jacobian was most of the cost (bench/RESULTS.md, "Speed of
// many bricks"). AwakeCpodes integrates only the variables of unlocked bodies (the gripper and
// the awake bricks) with the same CPodes, tolerances and per-step quaternion normalisation; the
// locked ones stay at their locked values in the State it realizes. The set is fixed between
// two initialize() calls, which the world makes whenever it locks or unlocks a brick.
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include <Simbody.h>

#include "btforge/sim/scene_config.hpp"

namespace btforge::sim::physics {

class Stepper {
 public:
  virtual ~Stepper() = default;
  // Starts over from `s` (any stage): the prescribed (locked) values are applied to it first.
  virtual void initialize(const SimTK::State& s) = 0;
  // Integrates towards `until` (never past it), taking at most `max_steps` internal steps: true
  // when `until` is reached, false when the step limit stopped it first (call again to go on).
  // Throws std::runtime_error when a step fails.
  virtual bool step_to(double until, int max_steps) = 0;
  // The current state, realized through Acceleration.
  virtual const SimTK::State& state() const = 0;
  // Since the last initialize().
  virtual std::uint64_t steps() const = 0;
  virtual std::uint64_t realizations() const = 0;
  // State variables integrated since the last initialize() (the size of CPodes' Jacobian).
  virtual std::size_t variables() const = 0;
  // Since the last initialize(): calls redone because the solution did not satisfy the ODE.
  virtual std::uint64_t redone_calls() const { return 0; }
  // From the next initialize() on, `bodies` are not integrated: `prescribe` sets their q and u
  // for the State's time before every realization. For bodies whose motion no force couples to
  // the integrated ones (the empty gripper follows its reference exactly, as in the kinematic
  // fast-forward, fast_forward.cpp). A stepper may ignore it and integrate them (the default).
  using Prescriber = std::function<void(SimTK::State&)>;
  virtual void set_prescribed(std::vector<SimTK::MobilizedBodyIndex> bodies, Prescriber prescribe) {
    (void)bodies;
    (void)prescribe;
  }
};

// CPodes on the awake variables for IntegratorMethod::CPodes, Simbody's integrator otherwise.
std::unique_ptr<Stepper> make_stepper(const SimTK::MultibodySystem& system, const IntegratorConfig& config);

}  // namespace btforge::sim::physics
