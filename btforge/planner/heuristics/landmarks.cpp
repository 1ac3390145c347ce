#include "btforge/planner/heuristics/landmarks.hpp"

#include <algorithm>

namespace btforge::planner {

namespace {

bool bit(const std::uint64_t* s, std::size_t i) { return (s[i >> 6] >> (i & 63)) & 1U; }
void set_bit(std::uint64_t* s, std::size_t i) { s[i >> 6] |= std::uint64_t{1} << (i & 63); }

// Backchaining looks at every landmark once; past this many the graph stops growing (each one
// costs a relaxed exploration of the whole task).
constexpr std::size_t kMaxLandmarks = 4096;

}  // namespace

LandmarkGraph::LandmarkGraph(const model::Grounded& g, const std::vector<model::LiteralId>& goal,
                             const std::uint64_t* init, const std::vector<char>& usable)
    : g_(g), index_(g.literal_count(), -1) {
  const std::size_t n = g.literal_count();
  const auto use = [&](model::ActionId a) { return usable.empty() || usable[bt::to_index(a)] != 0; };
  bt::IdVector<std::vector<model::ActionId>, model::LiteralId> needed_by(n);
  for (std::size_t a = 0; a < g.action_count(); ++a)
    if (use(a))
      for (model::LiteralId p : g.actions[a].pre) needed_by[p].push_back(static_cast<model::ActionId>(a));
  const auto add = [&](model::LiteralId l) {
    auto& k = index_[l];
    if (k < 0) {
      k = static_cast<std::int32_t>(facts_.size());
      facts_.push_back(l);
      parents_.emplace_back();
      goal_.push_back(0);
    }
    return bt::to_index(k);
  };
  for (model::LiteralId l : goal) goal_[add(l)] = 1;

  // Relaxed reachability from init with the achievers of `without` left out.
  bt::IdVector<std::uint8_t, model::LiteralId> reached(n);
  bt::IdVector<int, model::ActionId> unsat(g.action_count());
  std::vector<model::LiteralId> queue;
  const auto explore = [&](model::LiteralId without) {
    std::fill(reached.begin(), reached.end(), 0);
    queue.clear();
    for (std::size_t l = 0; l < n; ++l)
      if (bit(init, l)) {
        reached[l] = 1;
        queue.push_back(static_cast<model::LiteralId>(l));
      }
    const auto reach_all = [&](const std::vector<model::LiteralId>& add) {
      if (std::find(add.begin(), add.end(), without) != add.end()) return false;
      for (model::LiteralId q : add)
        if (!reached[q]) {
          reached[q] = 1;
          queue.push_back(q);
        }
      return true;
    };
    // A conditional effect reaches its adds with the action, its condition unchecked: more
    // reached, fewer landmarks, all of them still landmarks.
    const auto fire = [&](model::ActionId a) {
      if (!reach_all(g.action(a).add)) return;
      for (const model::GroundEffect& e : g.action(a).conditional) reach_all(e.add);
    };
    for (std::size_t a = 0; a < g.action_count(); ++a) {
      unsat[a] = static_cast<int>(g.actions[a].pre.size());
      if (use(a) && unsat[a] == 0) fire(a);
    }
    for (std::size_t head = 0; head < queue.size(); ++head)
      for (model::ActionId a : needed_by[queue[head]])
        if (--unsat[a] == 0) fire(a);
  };

  std::vector<model::LiteralId> shared;
  for (std::size_t i = 0; i < facts_.size() && facts_.size() < kMaxLandmarks; ++i) {
    const model::LiteralId l = facts_[i];
    if (bit(init, bt::to_index(l))) continue;  // holds from the start: nothing before it
    explore(l);
    bool first = true;
    shared.clear();
    for (model::ActionId a : g.achievers_of(l)) {
      const auto& act = g.action(a);
      if (!use(a)) continue;
      bool possible = true;
      for (model::LiteralId p : act.pre) possible = possible && reached[p];
      if (!possible) continue;
      std::vector<model::LiteralId> pre = act.pre;
      std::sort(pre.begin(), pre.end());
      if (first) {
        shared = std::move(pre);
        first = false;
      } else {
        std::vector<model::LiteralId> both;
        std::set_intersection(shared.begin(), shared.end(), pre.begin(), pre.end(), std::back_inserter(both));
        shared.swap(both);
      }
      if (shared.empty()) break;
    }
    for (model::LiteralId p : shared) {
      if (p == l) continue;
      const std::size_t k = add(p);
      auto& ps = parents_[i];
      if (std::find(ps.begin(), ps.end(), static_cast<std::int32_t>(k)) == ps.end())
        ps.push_back(static_cast<std::int32_t>(k));
    }
  }
  // Orderings into init-true landmarks would make them unreachable-looking: a landmark true in
  // init is accepted at once, so it keeps no parents (backchaining gave it none).
  weight_.assign(facts_.size(), 1);
  for (std::size_t i = 0; i < facts_.size(); ++i) {
    int least = -1;
    for (model::ActionId a : g.achievers_of(facts_[i]))
      if (use(a)) {
        const int c = std::clamp(g.action(a).cost, 0, 1 << 18);
        least = least < 0 ? c : std::min(least, c);
      }
    if (least >= 0) weight_[i] = least + 1;
  }
  children_.resize(facts_.size());
  for (std::size_t i = 0; i < facts_.size(); ++i)
    for (std::int32_t p : parents_[i]) children_[bt::to_index(p)].push_back(static_cast<std::int32_t>(i));
}

void LandmarkGraph::initial(const std::uint64_t* state, std::uint64_t* accepted) const {
  std::fill(accepted, accepted + words(), 0);
  for (std::size_t i = 0; i < facts_.size(); ++i)
    if (parents_[i].empty() && bit(state, bt::to_index(facts_[i]))) set_bit(accepted, i);
}

void LandmarkGraph::progress(const std::uint64_t* from, const std::uint64_t* state, std::uint64_t* accepted) const {
  std::copy(from, from + words(), accepted);
  for (std::size_t i = 0; i < facts_.size(); ++i) {
    if (bit(from, i) || !bit(state, bt::to_index(facts_[i]))) continue;
    bool ready = true;
    for (std::int32_t p : parents_[i]) ready = ready && bit(from, bt::to_index(p));
    if (ready) set_bit(accepted, i);
  }
}

bool LandmarkGraph::required_again(std::size_t i, const std::uint64_t* accepted, const std::uint64_t* state) const {
  if (!bit(accepted, i) || bit(state, bt::to_index(facts_[i]))) return false;
  if (goal_[i]) return true;
  for (std::int32_t c : children_[i])
    if (!bit(accepted, bt::to_index(c))) return true;
  return false;
}

int LandmarkGraph::count(const std::uint64_t* accepted, const std::uint64_t* state) const {
  // Landmarks stop a little past kMaxLandmarks, each weight at most 2^18 + 1: no overflow.
  int h = 0;
  for (std::size_t i = 0; i < facts_.size(); ++i)
    if (!bit(accepted, i) || required_again(i, accepted, state)) h += costed_ ? weight_[i] : 1;
  return h;
}

bool LandmarkGraph::wanted(std::size_t i, const std::uint64_t* accepted, const std::uint64_t* state) const {
  if (bit(accepted, i)) return required_again(i, accepted, state);
  for (std::int32_t p : parents_[i])
    if (!bit(accepted, bt::to_index(p))) return false;
  return true;
}

void LandmarkGraph::preferred(const std::uint64_t* accepted, const std::uint64_t* state,
                              const std::vector<model::ActionId>& applicable, std::vector<model::ActionId>& out) const {
  out.clear();
  const auto wanted_add = [&](const std::vector<model::LiteralId>& add) {
    for (model::LiteralId q : add) {
      const std::int32_t k = index_[q];
      if (k >= 0 && !bit(state, bt::to_index(q)) && wanted(bt::to_index(k), accepted, state)) return true;
    }
    return false;
  };
  for (model::ActionId a : applicable) {
    bool want = wanted_add(g_.action(a).add);
    for (const model::GroundEffect& e : g_.action(a).conditional) {
      bool fires = true;
      for (model::LiteralId c : e.condition) fires = fires && bit(state, bt::to_index(c));
      want = want || (fires && wanted_add(e.add));
    }
    if (want) out.push_back(a);
  }
}

}  // namespace btforge::planner
