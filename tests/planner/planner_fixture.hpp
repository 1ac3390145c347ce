#pragma once
// Loading domains and checking planned trees in the symbolic world, shared by the planner tests.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "btforge/bt/executor.hpp"
#include "btforge/bt/genome.hpp"
#include "btforge/model/domain.hpp"
#include "btforge/model/grounding.hpp"
#include "btforge/model/state.hpp"
#include "btforge/planner/heuristics/landmarks.hpp"
#include "btforge/planner/pabt/pabt.hpp"
#include "btforge/model/strips_world.hpp"

namespace btforge::planner::testing {

// A loaded and grounded domain; the Grounded points into the Domain, so both live here.
struct Loaded {
  std::unique_ptr<model::Domain> domain;
  std::unique_ptr<model::Grounded> grounded;
  std::string errors;  // diagnostics text when loading failed
  bool ok() const { return grounded != nullptr; }
  Problem problem() const { return Problem::from_grounded(*grounded); }
};

inline Loaded from_load(model::LoadResult lr) {
  Loaded out;
  for (const auto& d : lr.diagnostics)
    if (d.severity == model::Severity::Error) out.errors += d.str() + "\n";
  if (!lr.domain) return out;
  out.domain = std::make_unique<model::Domain>(std::move(*lr.domain));
  model::GroundResult gr = model::ground(*out.domain);
  for (const auto& d : gr.diagnostics)
    if (d.severity == model::Severity::Error) out.errors += d.str() + "\n";
  if (gr.grounded) out.grounded = std::make_unique<model::Grounded>(std::move(*gr.grounded));
  return out;
}

inline Loaded load_file(const std::string& relative) {
  return from_load(model::load_domain_file(std::string(BTFORGE_SOURCE_DIR) + "/" + relative));
}
inline Loaded load_text(const std::string& text, const std::string& file = "<test>") {
  return from_load(model::load_domain_text(text, file));
}

// Ticks `tree` in the symbolic world from `init` until it returns Success or Failure or
// max_ticks pass; returns the last status and fills executed actions.
inline bt::Status tick_from_init(const model::Grounded& g, const bt::Tree& tree, const model::State& init,
                                 std::uint64_t max_ticks, std::size_t* executed = nullptr,
                                 model::State* final_state = nullptr) {
  model::StripsWorld world(g);
  world.reset();
  world.set_state(init);
  bt::Executor ex(tree);
  bt::Status s = bt::Status::Running;
  for (std::uint64_t t = 0; t < max_ticks && s == bt::Status::Running; ++t) s = ex.tick(world);
  if (executed) *executed = world.executed().size();
  if (final_state) *final_state = world.state();
  return s;
}

// A deterministic walk of `steps` applicable actions from `at` (which it moves along): at step k
// the first applicable action from (salt + k) mod the action count on. The plan-improvement
// tests put it in front of a plan to make a detour.
inline std::vector<model::ActionId> applicable_walk(const model::Grounded& g, model::State& at, int steps,
                                                    std::uint64_t salt) {
  std::vector<model::ActionId> walk;
  const std::size_t n_actions = g.action_count();
  for (int k = 0; k < steps && n_actions > 0; ++k)
    for (std::size_t x = (salt + static_cast<std::uint64_t>(k)) % n_actions, n = 0; n < n_actions;
         ++n, x = (x + 1) % n_actions)
      if (model::applicable(g, static_cast<model::ActionId>(x), at)) {
        walk.push_back(static_cast<model::ActionId>(x));
        model::apply(g, static_cast<model::ActionId>(x), at);
        break;
      }
  return walk;
}

inline bool goal_holds(const Problem& p, const model::State& s) {
  for (model::LiteralId l : p.goal)
    if (!s.test(bt::to_index(l))) return false;
  return true;
}

// `s` as the words the heuristics read (bit l of word l / 64 is literal l).
inline std::vector<std::uint64_t> packed(const model::Grounded& g, const model::State& s) {
  std::vector<std::uint64_t> w((g.literal_count() + 63) / 64, 0);
  for (std::size_t l = 0; l < s.size(); ++l)
    if (s.test(l)) w[l >> 6] |= std::uint64_t{1} << (l & 63);
  return w;
}

// The ground action or literal the tests name as the grounding prints it ("move(t1,a,b)"); a
// name that is not there fails the test and gives -1.
inline model::ActionId action_named(const model::Grounded& g, const std::string& name) {
  for (std::size_t a = 0; a < g.action_count(); ++a)
    if (g.action(static_cast<model::ActionId>(a)).name == name) return static_cast<model::ActionId>(a);
  ADD_FAILURE() << "no action " << name;
  return -1;
}
inline model::LiteralId literal_named(const model::Grounded& g, const std::string& name) {
  for (std::size_t l = 0; l < g.literal_count(); ++l)
    if (g.literal_name(static_cast<model::LiteralId>(l)) == name) return static_cast<model::LiteralId>(l);
  ADD_FAILURE() << "no literal " << name;
  return -1;
}

// A walk from `start` along named actions that keeps `lm`'s accepted landmarks as the search
// does: step() applies an action and gives the landmark count of the state it reaches.
class LandmarkWalk {
 public:
  LandmarkWalk(const model::Grounded& g, const LandmarkGraph& lm, model::State start)
      : g_(g), lm_(lm), state_(std::move(start)), words_(packed(g, state_)), accepted_(lm.words()) {
    lm_.initial(words_.data(), accepted_.data());
  }
  int count() const { return lm_.count(accepted_.data(), words_.data()); }
  int step(const std::string& action) {
    model::apply(g_, action_named(g_, action), state_);
    words_ = packed(g_, state_);
    std::vector<std::uint64_t> next(lm_.words());
    lm_.progress(accepted_.data(), words_.data(), next.data());
    accepted_.swap(next);
    return count();
  }
  std::vector<model::ActionId> preferred(const std::vector<model::ActionId>& applicable) const {
    std::vector<model::ActionId> out;
    lm_.preferred(accepted_.data(), words_.data(), applicable, out);
    return out;
  }

 private:
  const model::Grounded& g_;
  const LandmarkGraph& lm_;
  model::State state_;
  std::vector<std::uint64_t> words_, accepted_;
};

}  // namespace btforge::planner::testing
