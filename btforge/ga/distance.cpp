#include "btforge/ga/distance.hpp"

#include <vector>

#include "btforge/bt/ids.hpp"

#include "btforge/model/state.hpp"
#include "btforge/planner/analysis/analysis.hpp"
#include "btforge/planner/heuristics/relaxed.hpp"
#include "btforge/sim/symbolic_world.hpp"

namespace btforge::ga {

namespace {

class RelaxedPlanDistance final : public GoalDistance {
 public:
  RelaxedPlanDistance(const model::Grounded& grounded, std::shared_ptr<const std::vector<model::LiteralId>> order)
      : grounded_(grounded), order_(std::move(order)) {
    for (model::LiteralId g : *order_) next_.emplace_back(grounded, std::vector<model::LiteralId>{g});
  }

  Distance operator()(sim::EpisodeWorld& world, const sim::EpisodeResult& result) override {
    Distance d;
    if (result.unmet_goals.empty()) return d;
    const sim::SymbolicWorld* symbolic = world.symbolic();
    if (!symbolic && result.outcome == sim::Outcome::Error) {
      // A faulted world's conditions mean nothing; it must not look closer than one that acted.
      d.relaxed_plan = static_cast<double>(grounded_.actions.size());
      return d;
    }
    if (!symbolic) {
      observed_.resize(grounded_.literals.size());
      observed_.reset();
      // Condition leaves are literal ids (btforge/bt/vocabulary.hpp).
      for (std::size_t i = 0; i < grounded_.literals.size(); ++i)
        if (world.evaluate(static_cast<bt::LeafId>(i))) observed_.set(i);
    }
    const model::State& state = symbolic ? symbolic->state() : observed_;
    std::size_t next = order_->size();
    for (std::size_t i = 0; i < order_->size(); ++i) {
      const bool holds = state.test(bt::to_index((*order_)[i]));
      if (!holds && next == order_->size()) next = i;
      if (holds && next < i) d.out_of_order_goals += 1.0;
    }
    words_.assign(state.num_blocks(), 0);
    boost::to_block_range(state, words_.begin());
    const int h = next_[next].ff(words_.data());
    d.relaxed_plan = static_cast<double>(h == planner::RelaxedHeuristic::kInfinite ? grounded_.actions.size() : h);
    return d;
  }

 private:
  const model::Grounded& grounded_;
  std::shared_ptr<const std::vector<model::LiteralId>> order_;
  // One per goal literal, in the goal order: the relaxed plan to that literal alone. FF's plans
  // for the whole goal from h_add's supporters are noisy (9 actions at init, 14 while holding the
  // first brick of the tower); to the next goal of the order they fall with every plan step.
  std::vector<planner::RelaxedHeuristic> next_;
  std::vector<std::uint64_t> words_;
  model::State observed_;  // the final state of a world without a symbolic one
};

}  // namespace

DistanceFactory relaxed_plan_distance(const model::Grounded& grounded) {
  // The goal order is the planner's analysis of the whole task: made once, shared by the threads.
  std::shared_ptr<const std::vector<model::LiteralId>> order;
  {
    const planner::Analysis analysis(planner::Problem::from_grounded(grounded));
    const model::State init = model::initial_state(grounded);
    order = std::make_shared<const std::vector<model::LiteralId>>(
        planner::order_literals(analysis.threats(), grounded.goal, &init).order);
  }
  return [&grounded, order]() -> std::unique_ptr<GoalDistance> {
    return std::make_unique<RelaxedPlanDistance>(grounded, order);
  };
}

}  // namespace btforge::ga
