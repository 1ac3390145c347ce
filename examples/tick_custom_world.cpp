// Example: plan a tree, then tick it against a world you write yourself (bt::World). Here the
// world is a toy robot arm: it keeps the set of facts that hold, every action takes a few ticks
// (Running), and the first pick of a brick slips once, so the tree has to react.
// Uses only the installed btforge package (examples/CMakeLists.txt).
//
//   tick_custom_world DOMAIN.yaml
#include <iostream>
#include <set>

#include <btforge/bt/executor.hpp>
#include <btforge/bt/world.hpp>
#include <btforge/model/domain.hpp>
#include <btforge/model/grounding.hpp>
#include <btforge/planner/solve.hpp>

using namespace btforge;

namespace {

// Conditions are ground literals and actions are ground actions, with the grounding's ids
// (btforge/model/grounding.hpp), so the world can use the domain's own pre/add/del lists.
class ToyArm : public bt::World {
 public:
  explicit ToyArm(const model::Grounded& grounded) : g_(grounded), facts_(grounded.init.begin(), grounded.init.end()) {}

  bool evaluate(bt::LeafId condition) override { return facts_.count(condition) > 0; }

  bt::Status start(bt::LeafId action) override {
    const model::GroundAction& a = g_.actions[action];
    for (model::LiteralId p : a.pre)
      if (!facts_.count(p)) return bt::Status::Failure;  // not applicable here and now
    ticks_left_ = kTicksPerAction;
    std::cout << "  start  " << a.name << '\n';
    return bt::Status::Running;
  }

  bt::Status resume(bt::LeafId action) override {
    if (--ticks_left_ > 0) return bt::Status::Running;
    const model::GroundAction& a = g_.actions[action];
    if (a.name.rfind("pick(", 0) == 0 && !slipped_) {
      slipped_ = true;  // the gripper closes on nothing once: the action fails, nothing changes
      std::cout << "  FAIL   " << a.name << " (slipped)\n";
      return bt::Status::Failure;
    }
    for (model::LiteralId d : a.del) facts_.erase(d);
    for (model::LiteralId p : a.add) facts_.insert(p);
    std::cout << "  done   " << a.name << '\n';
    return bt::Status::Success;
  }

  void halt(bt::LeafId action) override { std::cout << "  halt   " << g_.actions[action].name << '\n'; }

  void advance() override { ++tick_; }
  int ticks() const { return tick_; }

 private:
  static constexpr int kTicksPerAction = 3;
  const model::Grounded& g_;
  std::set<model::LiteralId> facts_;
  int ticks_left_ = 0;
  bool slipped_ = false;
  int tick_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: tick_custom_world DOMAIN.yaml\n";
    return 2;
  }
  model::LoadResult loaded = model::load_domain_file(argv[1]);
  for (const model::Diagnostic& d : loaded.diagnostics) std::cerr << d.str() << '\n';
  if (!loaded.domain) return 2;
  model::GroundResult ground = model::ground(*loaded.domain);
  for (const model::Diagnostic& d : ground.diagnostics) std::cerr << d.str() << '\n';
  if (!ground.grounded) return 2;
  const model::Grounded& grounded = *ground.grounded;

  planner::Result plan = planner::solve(planner::Problem::from_grounded(grounded));
  if (plan.status != planner::Status::Solved) {
    std::cerr << argv[1] << ": no plan: " << plan.reason << '\n';
    return 1;
  }

  // Tick until the root succeeds (the goal holds) or a bound is hit.
  ToyArm arm(grounded);
  bt::Executor executor(plan.tree);
  bt::Status status = bt::Status::Running;
  while (status != bt::Status::Success && arm.ticks() < 500) status = executor.tick(arm);
  if (status != bt::Status::Success) {
    std::cout << "not done after " << arm.ticks() << " ticks (" << bt::to_string(status) << ")\n";
    return 1;
  }
  std::cout << "SUCCESS after " << arm.ticks() << " ticks (" << arm.ticks() * bt::kTickSeconds << " s)\n";
  return 0;
}
