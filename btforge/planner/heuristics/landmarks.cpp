#include "btforge/planner/heuristics/landmarks.hpp"

#include <algorithm>

namespace btforge::planner {

namespace {

bool bit(const std::uint64_t* s, std::size_t i) { return (s[i >> 6] >> (i & 63)) & 1U; }
void set_bit(std::uint64_t* s, std::size_t i) { s[i >> 6] |= std::uint64_t{1} << (i & 63); }

// Narrows `common` to the literals also in `sorted` (sorted too); the first set (`first`) is
// taken whole. Backchaining intersects the preconditions of alternative achievers with it.
void keep_common(std::vector<model::LiteralId>& common, std::vector<model::LiteralId>& sorted, bool& first) {
  if (first) {
    common.swap(sorted);
    first = false;
    return;
  }
  std::vector<model::LiteralId> both;
  std::set_intersection(common.begin(), common.end(), sorted.begin(), sorted.end(), std::back_inserter(both));
  common.swap(both);
}

// Backchaining looks at every landmark once; past this many the graph stops growing (each one
// costs a relaxed exploration of the whole task).
constexpr std::size_t kMaxLandmarks = 4096;
// The look one step further back (LandmarkGraph's constructor) visits each possible first
// achiever's preconditions' achievers; past this many achievers of one landmark it is skipped.
constexpr std::size_t kMaxLookaheadAchievers = 2048;

}  // namespace

LandmarkGraph::LandmarkGraph(const model::Grounded& g, const std::vector<model::LiteralId>& goal,
                             const std::uint64_t* init, const std::vector<char>& usable, bool disjunctive,
                             bool one_step_back)
    : g_(g), index_(g.literal_count(), -1), in_disjunction_(g.literal_count()) {
  const std::size_t n = g.literal_count();
  const auto use = [&](model::ActionId a) { return usable.empty() || usable[bt::to_index(a)] != 0; };
  bt::IdVector<std::vector<model::ActionId>, model::LiteralId> needed_by(n);
  for (std::size_t a = 0; a < g.action_count(); ++a)
    if (use(a))
      for (model::LiteralId p : g.actions[a].pre) needed_by[p].push_back(static_cast<model::ActionId>(a));
  const auto new_landmark = [&](std::vector<model::LiteralId> lits) {
    facts_.push_back(std::move(lits));
    parents_.emplace_back();
    natural_parents_.emplace_back();
    goal_.push_back(0);
    return facts_.size() - 1;
  };
  const auto add = [&](model::LiteralId l) {
    auto& k = index_[l];
    if (k < 0) k = static_cast<std::int32_t>(new_landmark({l}));
    return bt::to_index(k);
  };
  const auto order = [&](std::size_t parent, std::size_t child) {
    auto& ps = parents_[child];
    if (std::find(ps.begin(), ps.end(), static_cast<std::int32_t>(parent)) == ps.end())
      ps.push_back(static_cast<std::int32_t>(parent));
  };
  const auto natural = [&](std::size_t parent, std::size_t child) {
    auto& ps = natural_parents_[child];
    if (std::find(ps.begin(), ps.end(), static_cast<std::int32_t>(parent)) == ps.end())
      ps.push_back(static_cast<std::int32_t>(parent));
  };
  for (model::LiteralId l : goal) goal_[add(l)] = 1;

  // Relaxed reachability from init with the achievers of the literals marked in `excluded` left
  // out.
  bt::IdVector<std::uint8_t, model::LiteralId> reached(n), excluded(n, 0);
  bt::IdVector<int, model::ActionId> unsat(g.action_count());
  std::vector<model::LiteralId> queue;
  const auto explore = [&] {
    std::fill(reached.begin(), reached.end(), 0);
    queue.clear();
    for (std::size_t l = 0; l < n; ++l)
      if (bit(init, l)) {
        reached[l] = 1;
        queue.push_back(static_cast<model::LiteralId>(l));
      }
    const auto reach_all = [&](const std::vector<model::LiteralId>& add) {
      if (std::any_of(add.begin(), add.end(), [&](model::LiteralId q) { return excluded[q] != 0; })) return false;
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
  // A disjunctive landmark's atoms share a predicate, as in RHW: positive, not derived.
  const auto disjunction_class = [&](model::LiteralId l) -> std::int32_t {
    const model::Atom& atom = g.literals[bt::to_index(l)];
    if (atom.negated || g.domain->predicate(atom.predicate).derived) return -1;
    return static_cast<std::int32_t>(atom.predicate);
  };
  // RHW's limit: larger disjunctions are rarely informative and many.
  constexpr std::size_t kMaxDisjunction = 4;
  const auto add_disjunction = [&](std::vector<model::LiteralId> lits, std::size_t child) {
    std::sort(lits.begin(), lits.end());
    lits.erase(std::unique(lits.begin(), lits.end()), lits.end());
    if (lits.size() < 2 || lits.size() > kMaxDisjunction) return;
    for (model::LiteralId l : lits)
      if (bit(init, bt::to_index(l)) || index_[l] >= 0) return;  // true at once, or implied by a simple one
    for (model::LiteralId l : lits)
      for (std::int32_t d : in_disjunction_[l]) {
        if (facts_[bt::to_index(d)] == lits) return order(bt::to_index(d), child);
        return;  // overlaps another disjunction
      }
    const std::size_t k = new_landmark(lits);
    for (model::LiteralId l : facts_[k]) in_disjunction_[l].push_back(static_cast<std::int32_t>(k));
    order(k, child);
  };

  std::vector<model::LiteralId> shared, implied, need;
  std::vector<model::ActionId> achievers;
  // Per literal q, for the landmark being backchained (its round): the preconditions every
  // achiever of q possible before the landmark shares (sorted; none when q is unreachable).
  bt::IdVector<std::uint32_t, model::LiteralId> stamp(n, 0);
  bt::IdVector<std::vector<model::LiteralId>, model::LiteralId> before_of(n);
  std::uint32_t stamp_round = 0;
  const auto needed_before = [&](model::LiteralId q, const std::vector<model::LiteralId>& lits,
                                 std::uint32_t round) -> const std::vector<model::LiteralId>& {
    std::vector<model::LiteralId>& out = before_of[q];
    if (stamp[q] == round) return out;
    stamp[q] = round;
    out.clear();
    bool first = true;
    for (model::ActionId b : g.achievers_of(q)) {
      const auto& pre = g.action(b).pre;
      if (!use(b) || !std::all_of(pre.begin(), pre.end(), [&](model::LiteralId p) { return reached[p] != 0; }))
        continue;
      // An action that adds the landmark too cannot come before its first achiever.
      const auto& add_b = g.action(b).add;
      if (std::any_of(add_b.begin(), add_b.end(),
                      [&](model::LiteralId x) { return std::find(lits.begin(), lits.end(), x) != lits.end(); }))
        continue;
      std::vector<model::LiteralId> sorted(pre.begin(), pre.end());
      std::sort(sorted.begin(), sorted.end());
      keep_common(out, sorted, first);
      if (out.empty()) break;
    }
    return out;
  };
  // Per disjunction class: the atoms the possible first achievers need, and how many achievers
  // need one.
  std::vector<std::pair<std::int32_t, model::LiteralId>> class_atoms;
  std::vector<std::int32_t> classes_seen, common, both_classes;
  for (std::size_t i = 0; i < facts_.size() && facts_.size() < kMaxLandmarks; ++i) {
    const std::vector<model::LiteralId> lits = facts_[i];
    if (std::any_of(lits.begin(), lits.end(), [&](model::LiteralId l) { return bit(init, bt::to_index(l)); }))
      continue;  // holds from the start: nothing before it
    for (model::LiteralId l : lits) excluded[l] = 1;
    explore();
    for (model::LiteralId l : lits) excluded[l] = 0;
    const auto possible = [&](model::ActionId a) {
      const auto& pre = g.action(a).pre;
      return use(a) && std::all_of(pre.begin(), pre.end(), [&](model::LiteralId p) { return reached[p] != 0; });
    };
    achievers.clear();
    for (model::LiteralId l : lits)
      for (model::ActionId a : g.achievers_of(l))
        if (possible(a)) achievers.push_back(a);
    if (lits.size() > 1) {
      std::sort(achievers.begin(), achievers.end());
      achievers.erase(std::unique(achievers.begin(), achievers.end()), achievers.end());
    }
    bool first = true;
    shared.clear();
    for (model::ActionId a : achievers) {
      std::vector<model::LiteralId> pre = g.action(a).pre;
      std::sort(pre.begin(), pre.end());
      keep_common(shared, pre, first);
      if (shared.empty()) break;
    }
    for (model::LiteralId p : shared)
      if (std::find(lits.begin(), lits.end(), p) == lits.end()) order(add(p), i);
    // One step further back: what every possible first achiever needs either itself or through a
    // precondition false in init whose possible achievers all need it (clear(c) before home(c) in
    // freecell, where one achiever needs incell(c) instead and every way into the cell needs
    // clear(c)). True before the landmark, not necessarily at the same time: an ordering that
    // neither delays acceptance nor makes it required again.
    if (one_step_back && !achievers.empty() && achievers.size() <= kMaxLookaheadAchievers) {
      stamp_round += 1;
      bool first_need = true;
      implied.clear();
      for (model::ActionId a : achievers) {
        need.assign(g.action(a).pre.begin(), g.action(a).pre.end());
        for (model::LiteralId q : g.action(a).pre)
          if (!bit(init, bt::to_index(q))) {
            const std::vector<model::LiteralId>& before = needed_before(q, lits, stamp_round);
            need.insert(need.end(), before.begin(), before.end());
          }
        std::sort(need.begin(), need.end());
        need.erase(std::unique(need.begin(), need.end()), need.end());
        keep_common(implied, need, first_need);
        if (implied.empty()) break;
      }
      for (model::LiteralId p : implied)
        if (std::find(lits.begin(), lits.end(), p) == lits.end() &&
            !std::binary_search(shared.begin(), shared.end(), p) && !bit(init, bt::to_index(p)))
          natural(add(p), i);
    }
    if (!disjunctive || achievers.empty()) continue;
    // Classes every possible first achiever needs an atom of, those atoms not simple landmarks.
    class_atoms.clear();
    for (std::size_t x = 0; x < achievers.size(); ++x) {
      classes_seen.clear();
      for (model::LiteralId p : g.action(achievers[x]).pre) {
        const std::int32_t c = disjunction_class(p);
        if (c < 0 || index_[p] >= 0) continue;
        class_atoms.emplace_back(c, p);
        classes_seen.push_back(c);
      }
      std::sort(classes_seen.begin(), classes_seen.end());
      classes_seen.erase(std::unique(classes_seen.begin(), classes_seen.end()), classes_seen.end());
      // A class missing from one achiever is no landmark: drop it from the candidates.
      if (x == 0) {
        common = classes_seen;
      } else {
        both_classes.clear();
        std::set_intersection(common.begin(), common.end(), classes_seen.begin(), classes_seen.end(),
                              std::back_inserter(both_classes));
        common.swap(both_classes);
      }
      if (common.empty()) break;
    }
    for (std::int32_t c : common) {
      std::vector<model::LiteralId> atoms;
      for (const auto& [cls, p] : class_atoms)
        if (cls == c) atoms.push_back(p);
      add_disjunction(std::move(atoms), i);
    }
  }
  // Orderings into init-true landmarks would make them unreachable-looking: a landmark true in
  // init is accepted at once, so it keeps no parents (backchaining gave it none).
  weight_.assign(facts_.size(), 1);
  for (std::size_t i = 0; i < facts_.size(); ++i) {
    int least = -1;
    for (model::LiteralId l : facts_[i])
      for (model::ActionId a : g.achievers_of(l))
        if (use(a)) {
          const int c = std::clamp(g.action(a).cost, 0, 1 << 18);
          least = least < 0 ? c : std::min(least, c);
        }
    if (least >= 0) weight_[i] = least + 1;
  }
  children_.resize(facts_.size());
  for (std::size_t i = 0; i < facts_.size(); ++i)
    for (std::int32_t p : parents_[i]) children_[bt::to_index(p)].push_back(static_cast<std::int32_t>(i));
  for (const auto& lits : facts_) {
    first_.push_back(lits.front());
    disjunctive_.push_back(lits.size() > 1 ? 1 : 0);
    any_disjunctive_ = any_disjunctive_ || lits.size() > 1;
  }
}

bool LandmarkGraph::holds(std::size_t i, const std::uint64_t* state) const {
  if (bit(state, bt::to_index(first_[i]))) return true;
  if (!disjunctive_[i]) return false;
  for (model::LiteralId l : facts_[i])
    if (bit(state, bt::to_index(l))) return true;
  return false;
}

void LandmarkGraph::initial(const std::uint64_t* state, std::uint64_t* accepted) const {
  std::fill(accepted, accepted + words(), 0);
  for (std::size_t i = 0; i < facts_.size(); ++i)
    if (parents_[i].empty() && holds(i, state)) set_bit(accepted, i);
}

void LandmarkGraph::progress(const std::uint64_t* from, const std::uint64_t* state, std::uint64_t* accepted) const {
  std::copy(from, from + words(), accepted);
  for (std::size_t i = 0; i < facts_.size(); ++i) {
    if (bit(from, i) || !holds(i, state)) continue;
    bool ready = true;
    for (std::int32_t p : parents_[i]) ready = ready && bit(from, bt::to_index(p));
    if (ready) set_bit(accepted, i);
  }
}

bool LandmarkGraph::required_again(std::size_t i, const std::uint64_t* accepted, const std::uint64_t* state) const {
  if (!bit(accepted, i) || holds(i, state)) return false;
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
      if (bit(state, bt::to_index(q))) continue;
      const std::int32_t k = index_[q];
      if (k >= 0 && wanted(bt::to_index(k), accepted, state)) return true;
      if (!any_disjunctive_) continue;
      for (std::int32_t d : in_disjunction_[q])
        if (!holds(bt::to_index(d), state) && wanted(bt::to_index(d), accepted, state)) return true;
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
