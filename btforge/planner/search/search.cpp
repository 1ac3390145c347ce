#include "btforge/planner/search/search.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <limits>
#include <optional>
#include <queue>
#include <vector>

#include "btforge/planner/heuristics/landmarks.hpp"
#include "btforge/planner/search/open_list.hpp"
#include "btforge/planner/heuristics/relaxed.hpp"
#include "btforge/model/axioms.hpp"
#include "btforge/model/effects.hpp"
#include "btforge/model/state.hpp"

namespace btforge::planner {

namespace {

using Clock = std::chrono::steady_clock;

// Every distinct state once, as packed words in one arena; open addressing on a hash.
class StateTable {
 public:
  explicit StateTable(std::size_t words) : words_(words), slots_(1024, -1) {}
  std::size_t words() const { return words_; }
  std::size_t size() const { return count_; }
  const std::uint64_t* get(std::int32_t id) const { return arena_.data() + bt::to_index(id) * words_; }
  // The id of `s`, and whether it was new. `s` must not point into the table.
  std::pair<std::int32_t, bool> insert(const std::uint64_t* s) {
    if ((count_ + 1) * 2 > slots_.size()) grow();
    std::size_t i = hash(s) & (slots_.size() - 1);
    while (slots_[i] >= 0) {
      if (std::equal(s, s + words_, get(slots_[i]))) return {slots_[i], false};
      i = (i + 1) & (slots_.size() - 1);
    }
    const auto id = static_cast<std::int32_t>(count_++);
    arena_.insert(arena_.end(), s, s + words_);
    slots_[i] = id;
    return {id, true};
  }

 private:
  std::uint64_t hash(const std::uint64_t* s) const {
    std::uint64_t h = 0x9e3779b97f4a7c15ULL;
    for (std::size_t k = 0; k < words_; ++k) {
      h ^= s[k] + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
      h *= 0xff51afd7ed558ccdULL;
    }
    return h ^ (h >> 29);
  }
  void grow() {
    std::vector<std::int32_t> old(slots_.size() * 2, -1);
    old.swap(slots_);
    for (std::int32_t id : old) {
      if (id < 0) continue;
      std::size_t i = hash(get(id)) & (slots_.size() - 1);
      while (slots_[i] >= 0) i = (i + 1) & (slots_.size() - 1);
      slots_[i] = id;
    }
  }
  std::size_t words_;
  std::vector<std::uint64_t> arena_;
  std::vector<std::int32_t> slots_;
  std::size_t count_ = 0;
};

bool bit(const std::uint64_t* s, model::LiteralId l) {
  return (s[bt::to_index(l) >> 6] >> (bt::to_index(l) & 63)) & 1U;
}

// The parts the searches share: packed states, applicability, successors, plan extraction.
// A state is stored over the literals some usable action adds or deletes only, when they are at
// most half of all (mystery grounds 4,500 literals of which some 100 change): the others keep
// their value from init, so a stored state is a fraction of the full layout. state() gives the
// full layout the heuristics and the successor generator read, so the search is the same.
struct Space {
  Space(const Problem& p, const std::vector<char>& usable)
      : g(*p.grounded), goal(p.goal), full_words((g.literal_count() + 63) / 64), table(stored_words(p, usable)) {
    // Successor generator: each action filed under its precondition with the fewest actions,
    // so a state only looks at the actions filed under the literals that hold in it.
    bt::IdVector<std::size_t, model::LiteralId> uses(g.literal_count(), 0);
    for (std::size_t a = 0; a < g.action_count(); ++a)
      if (usable.empty() || usable[a])
        for (model::LiteralId l : g.actions[a].pre) ++uses[l];
    by_key.resize(g.literal_count());
    for (std::size_t a = 0; a < g.action_count(); ++a) {
      if (!usable.empty() && !usable[a]) continue;
      const auto& pre = g.actions[a].pre;
      if (pre.empty()) {
        no_pre.push_back(static_cast<model::ActionId>(a));
        continue;
      }
      model::LiteralId key = pre.front();
      for (model::LiteralId l : pre)
        if (uses[l] < uses[key]) key = l;
      by_key[bt::to_index(key)].push_back(static_cast<model::ActionId>(a));
    }
    std::vector<std::uint64_t> init(full_words, 0);
    for (std::size_t l = 0; l < p.init.size(); ++l)
      if (p.init.test(l)) init[l >> 6] |= std::uint64_t{1} << (l & 63);
    buf = init;
    view.assign(full_words, 0);
    if (table.words() < full_words) {
      // Literals no usable action changes keep init's value: `fixed` holds the true ones.
      const std::vector<char> changes = changed_literals(g, usable);
      fixed.assign(full_words, 0);
      slot.assign(g.literal_count(), -1);
      for (std::size_t l = 0; l < g.literal_count(); ++l) {
        if (changes[l]) {
          slot[l] = static_cast<std::int32_t>(literal_of.size());
          literal_of.push_back(static_cast<model::LiteralId>(l));
        } else if (bit(init.data(), static_cast<model::LiteralId>(l))) {
          fixed[l >> 6] |= std::uint64_t{1} << (l & 63);
        }
      }
      packed.assign(table.words(), 0);
    }
    store(-1, -1);
  }
  // Per literal: whether some usable action adds or deletes it.
  static std::vector<char> changed_literals(const model::Grounded& g, const std::vector<char>& usable) {
    std::vector<char> changes(g.literal_count(), 0);
    for (std::size_t a = 0; a < g.action_count(); ++a) {
      if (!usable.empty() && !usable[a]) continue;
      const model::GroundAction& act = g.actions[a];
      for (model::LiteralId l : act.add) changes[bt::to_index(l)] = 1;
      for (model::LiteralId l : act.del) changes[bt::to_index(l)] = 1;
      if (act.conditional.empty()) continue;
      // model::apply_effects also sets the negation of every atom such an action touches.
      const auto touch = [&](model::LiteralId l) {
        changes[bt::to_index(l)] = 1;
        if (const model::LiteralId c = g.complement_of(l); c >= 0) changes[bt::to_index(c)] = 1;
      };
      for (model::LiteralId l : act.add) touch(l);
      for (model::LiteralId l : act.del) touch(l);
      for (const model::GroundEffect& e : act.conditional) {
        for (model::LiteralId l : e.add) touch(l);
        for (model::LiteralId l : e.del) touch(l);
      }
    }
    return changes;
  }
  // Words per stored state: the literals usable actions change, when that at least halves the
  // full layout, or all.
  static std::size_t stored_words(const Problem& p, const std::vector<char>& usable) {
    const model::Grounded& g = *p.grounded;
    const std::size_t all = (g.literal_count() + 63) / 64;
    if (model::has_derived(g)) return all;  // the rules may change any derived literal
    const std::vector<char> changes = changed_literals(g, usable);
    const auto n = static_cast<std::size_t>(std::count(changes.begin(), changes.end(), 1));
    const std::size_t words = std::max<std::size_t>(1, (n + 63) / 64);
    return words * 2 <= all ? words : all;
  }
  bool compact() const { return table.words() < full_words; }
  // Unpacks stored state `id` into `out` (full_words words).
  void unpack(std::int32_t id, std::uint64_t* out) const {
    const std::uint64_t* s = table.get(id);
    std::copy(fixed.begin(), fixed.end(), out);
    for (std::size_t w = 0; w < table.words(); ++w)
      for (std::uint64_t bits = s[w]; bits != 0; bits &= bits - 1) {
        const std::size_t l = bt::to_index(literal_of[w * 64 + static_cast<std::size_t>(__builtin_ctzll(bits))]);
        out[l >> 6] |= std::uint64_t{1} << (l & 63);
      }
  }
  // The full layout of stored state `id`; valid until the next call.
  const std::uint64_t* state(std::int32_t id) {
    if (!compact()) return table.get(id);
    unpack(id, view.data());
    return view.data();
  }
  bool is_goal(const std::uint64_t* s) const {
    for (model::LiteralId l : goal)
      if (!bit(s, l)) return false;
    return true;
  }
  // The actions applicable in s, in a fixed order (by key literal, then action id).
  void applicable_actions(const std::uint64_t* s, std::vector<model::ActionId>& out) const {
    out = no_pre;
    work += full_words + no_pre.size();
    for (std::size_t w = 0; w < full_words; ++w)
      for (std::uint64_t bits = s[w]; bits != 0; bits &= bits - 1) {
        const std::size_t l = w * 64 + static_cast<std::size_t>(__builtin_ctzll(bits));
        work += by_key[l].size();
        for (model::ActionId a : by_key[l])
          if (applicable(s, a)) out.push_back(a);
      }
  }
  bool applicable(const std::uint64_t* s, model::ActionId a) const {
    for (model::LiteralId l : g.action(a).pre)
      if (!bit(s, l)) return false;
    return true;
  }
  // Writes the successor of state `id` by `a` into buf.
  void successor(std::int32_t id, model::ActionId a) {
    if (compact()) {
      unpack(id, buf.data());
    } else {
      const std::uint64_t* s = table.get(id);
      std::copy(s, s + table.words(), buf.begin());
    }
    const auto& act = g.action(a);
    model::PackedBits bits{buf.data()};
    if (!act.conditional.empty()) {
      // Conditions are read before any effect is written, so buf is both the state before and after.
      model::apply_effects(g, act, model::ConstPackedBits{buf.data()}, bits);
      model::evaluate_axioms(g, bits);
      return;
    }
    for (model::LiteralId l : act.del) buf[bt::to_index(l) >> 6] &= ~(std::uint64_t{1} << (bt::to_index(l) & 63));
    for (model::LiteralId l : act.add) buf[bt::to_index(l) >> 6] |= std::uint64_t{1} << (bt::to_index(l) & 63);
    model::evaluate_axioms(g, bits);
  }
  // Stores buf; a new state gets `from` and `a` as its parent.
  std::pair<std::int32_t, bool> store(std::int32_t from, model::ActionId a) {
    const std::uint64_t* s = buf.data();
    if (compact()) {
      std::fill(packed.begin(), packed.end(), 0);
      for (std::size_t w = 0; w < full_words; ++w)
        for (std::uint64_t bits = buf[w] & ~fixed[w]; bits != 0; bits &= bits - 1) {
          const std::size_t k = bt::to_index(slot[w * 64 + static_cast<std::size_t>(__builtin_ctzll(bits))]);
          packed[k >> 6] |= std::uint64_t{1} << (k & 63);
        }
      s = packed.data();
    }
    const auto r = table.insert(s);
    if (r.second) {
      parent.push_back(from);
      via.push_back(a);
    }
    return r;
  }
  std::vector<model::ActionId> plan_to(std::int32_t id) const {
    std::vector<model::ActionId> plan;
    for (; parent[id] >= 0; id = parent[id]) plan.push_back(via[id]);
    std::reverse(plan.begin(), plan.end());
    return plan;
  }

  const model::Grounded& g;
  std::vector<model::LiteralId> goal;
  std::size_t full_words;
  std::vector<std::vector<model::ActionId>> by_key;  // literal -> actions filed under it
  std::vector<model::ActionId> no_pre;
  StateTable table;
  std::vector<std::uint64_t> buf, view;
  // Compact storage (empty otherwise): stored bit -> literal, literal -> stored bit (-1: fixed),
  // the fixed literals true in every state, a packing buffer.
  std::vector<model::LiteralId> literal_of;
  std::vector<std::int32_t> slot;
  std::vector<std::uint64_t> fixed, packed;
  bt::IdVector<std::int32_t, std::int32_t> parent;  // state id -> its parent's, -1 for init
  bt::IdVector<model::ActionId, std::int32_t> via;
  mutable std::uint64_t work = 0;  // actions looked at by applicable_actions, words scanned
};

std::string seconds_text(double s) {
  // A later stage's share is what the earlier ones left, which is below 0 once they overran it.
  std::string t = std::to_string(std::max(0.0, s));
  while (!t.empty() && t.back() == '0') t.pop_back();
  if (!t.empty() && t.back() == '.') t.pop_back();
  return t;
}

struct Budget {
  const SearchLimits& limits;
  Clock::time_point start = Clock::now();
  double cpu_start = thread_cpu_seconds();
  std::uint64_t polls = 0;
  double spent() const {
    return limits.cpu_time ? thread_cpu_seconds() - cpu_start
                           : std::chrono::duration<double>(Clock::now() - start).count();
  }
  // Empty while within limits, else the limit's text.
  std::string exceeded(std::size_t stored, std::uint64_t work) {
    if (stored >= limits.max_states) return "state limit " + std::to_string(limits.max_states);
    if (work >= limits.max_work) return "work limit " + std::to_string(limits.max_work);
    if ((polls & 255) == 0 && limits.on_work) limits.on_work(work);
    if ((++polls & 3) == 0 && spent() > limits.max_seconds) {
      time_limit = true;
      // A later stage's share rounds to 0 when the earlier ones spent the time: "time limit 0 s"
      // would read as a limit someone set.
      const std::string t = seconds_text(limits.max_seconds);
      if (t == "0") return "no time left (the stages before it spent the time limit)";
      return "time limit " + t + (limits.cpu_time ? " s CPU" : " s");
    }
    return {};
  }
  bool time_limit = false;
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start).count(); }
};

// What every search here holds: its budget, its state space, the relaxed heuristic over it, and
// the result it fills in when it ends.
struct SearchRun {
  SearchRun(const Problem& problem, const SearchLimits& limits, const std::vector<char>& usable)
      : budget{limits}, sp(problem, usable), h(sp.g, problem.goal, usable) {}
  SearchResult finish(SearchOutcome outcome, std::string reason) {
    result.outcome = outcome;
    result.reason = std::move(reason);
    result.stored = sp.table.size();
    result.work = work();
    result.time_limit = budget.time_limit;
    result.seconds = budget.elapsed();
    return result;
  }
  std::uint64_t work() const { return h.work() + sp.work; }
  std::string exceeded() { return budget.exceeded(sp.table.size(), work()); }
  Budget budget;
  Space sp;
  RelaxedHeuristic h;
  SearchResult result;
};

// The greedy search's sub-queues (btforge/planner/search/open_list.hpp): what each is keyed by
// and which successors it takes. Every successor goes to each queue that takes it, under that
// queue's key of its parent.
enum class QueueKey { FF, Landmarks, Type };  // h_FF; the landmark count; (relaxed plan length, depth)
enum class QueueTakes { All, Preferred, Novel };
struct QueueSpec {
  QueueKey key;
  QueueTakes takes;
};

// The queues a configuration asks for, in the order the open list breaks ties between equal
// counters (so in this order a search pops them).
std::vector<QueueSpec> open_lists(const GreedyOptions& o) {
  const struct {
    QueueSpec queue;
    bool wanted;
  } table[] = {
      {{QueueKey::FF, QueueTakes::All}, true},
      {{QueueKey::FF, QueueTakes::Preferred}, o.preferred},
      {{QueueKey::Landmarks, QueueTakes::All}, o.landmarks},
      {{QueueKey::Landmarks, QueueTakes::Preferred}, o.landmarks && o.preferred},
      {{QueueKey::Type, QueueTakes::All}, o.type_based},
      {{QueueKey::FF, QueueTakes::Novel}, o.novelty},
  };
  std::vector<QueueSpec> out;
  for (const auto& row : table)
    if (row.wanted) out.push_back(row.queue);
  return out;
}

}  // namespace

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

SearchResult greedy_search(const Problem& problem, const SearchLimits& limits, const std::vector<char>& usable) {
  return greedy_search(problem, limits, GreedyOptions{}, usable);
}

SearchResult greedy_search(const Problem& problem, const SearchLimits& limits, const GreedyOptions& options,
                           const std::vector<char>& usable) {
  SearchRun run(problem, limits, usable);
  Space& sp = run.sp;
  RelaxedHeuristic& h = run.h;
  SearchResult& r = run.result;
  int best_ff = RelaxedHeuristic::kInfinite, best_lm = RelaxedHeuristic::kInfinite;
  std::uint64_t progress_work = 0;  // the work when the last new best value was found
  const auto finish = [&](SearchOutcome o, std::string reason) {
    r.best_h = o == SearchOutcome::Found ? 0 : best_ff;
    return run.finish(o, std::move(reason));
  };
  // Lazy (deferred) evaluation: an entry is (parent, action), queued under the parent's values,
  // and the state it leads to is made and evaluated only when popped.
  std::optional<LandmarkGraph> lm =
      options.landmarks ? std::optional<LandmarkGraph>(std::in_place, sp.g, problem.goal, sp.state(0), usable,
                                                       options.disjunctive_landmarks, options.one_step_landmarks)
                        : std::nullopt;
  const bool costed = options.costs && has_action_costs(sp.g);
  h.use_action_costs(costed);
  if (lm && costed) lm->use_action_costs(true);
  const std::size_t lw = lm ? lm->words() : 0;
  std::vector<std::uint64_t> accepted(lw);  // state id -> its accepted landmarks, lw words each
  if (lm) lm->initial(sp.state(0), accepted.data());
  bt::IdVector<std::int32_t, std::int32_t> depth{0};  // state id -> actions from init
  const std::vector<QueueSpec> queues = open_lists(options);
  AlternatingOpenList open(options.seed);
  std::vector<int> queue_ids;
  for (const QueueSpec& q : queues)
    queue_ids.push_back(q.key == QueueKey::Type ? open.add_type_queue()
                                                : open.add_queue(q.takes == QueueTakes::Preferred));
  const bool novelty =
      std::any_of(queues.begin(), queues.end(), [](const QueueSpec& q) { return q.takes == QueueTakes::Novel; });
  // Width-1 novelty per FF value (the idea of best-first width search, Lipovetzky and Geffner
  // 2017): seen[h] marks the literals true in some expanded state with FF value h; a successor
  // whose action adds a literal unseen at its parent's value goes to the novelty queue too.
  std::vector<std::vector<std::uint8_t>> seen;
  std::vector<model::ActionId> helpful, lm_helpful, successors;
  bt::IdVector<std::uint8_t, model::ActionId> is_preferred(sp.g.action_count(), 0);

  // Evaluates state `id` and queues its successors; nothing when it is a relaxed dead end.
  const auto expand = [&](std::int32_t id) {
    const std::uint64_t* state = sp.state(id);
    const int value = h.ff(state, options.preferred ? &helpful : nullptr);
    ++r.evaluated;
    if (id == 0) r.initial_h = value;
    if (value == RelaxedHeuristic::kInfinite) return;
    const std::uint64_t* acc = lm ? accepted.data() + bt::to_index(id) * lw : nullptr;
    const int lm_value = lm ? lm->count(acc, state) : 0;
    bool progress = false;
    if (value < best_ff) best_ff = value, progress = true;
    if (lm && lm_value < best_lm) best_lm = lm_value, progress = true;
    if (progress && options.boost > 0) open.boost(options.boost);
    if (progress) progress_work = run.work();
    ++r.expanded;
    sp.applicable_actions(state, successors);
    if (options.id_order) std::sort(successors.begin(), successors.end());
    if (options.preferred) {
      if (lm && options.landmark_preferred) lm->preferred(acc, state, successors, lm_helpful);
      for (model::ActionId a : helpful) is_preferred[a] = 1;
      for (model::ActionId a : lm_helpful) is_preferred[a] = 1;
    }
    // Keyed by the relaxed plan's length, which is FF's value without costs: with costs the
    // values spread over a range too wide for a bucket (or a literal table) each.
    const int steps = costed ? h.plan_actions() : value;
    const std::int64_t type = (static_cast<std::int64_t>(steps) << 32) | depth[id];
    std::vector<std::uint8_t>* novel = nullptr;
    if (novelty) {
      const auto at = static_cast<std::size_t>(steps);
      if (seen.size() <= at) seen.resize(at + 1);
      novel = &seen[at];
      if (novel->empty()) novel->assign(sp.g.literal_count(), 0);
      for (std::size_t w = 0; w < sp.full_words; ++w)
        for (std::uint64_t bits = state[w]; bits != 0; bits &= bits - 1)
          (*novel)[w * 64 + static_cast<std::size_t>(__builtin_ctzll(bits))] = 1;
    }
    const std::int64_t key_of[] = {value, lm_value, type};  // by QueueKey
    for (model::ActionId a : successors) {
      const OpenEntry e{id, a};
      const bool preferred = is_preferred[a] != 0;
      bool fresh = false;
      if (novel)
        for (model::LiteralId q : sp.g.action(a).add) fresh = fresh || !(*novel)[bt::to_index(q)];
      for (std::size_t k = 0; k < queues.size(); ++k) {
        const QueueSpec& q = queues[k];
        if ((q.takes == QueueTakes::Preferred && !preferred) || (q.takes == QueueTakes::Novel && !fresh)) continue;
        open.push(queue_ids[k], key_of[static_cast<int>(q.key)], e);
      }
    }
    for (model::ActionId a : helpful) is_preferred[a] = 0;
    for (model::ActionId a : lm_helpful) is_preferred[a] = 0;
  };

  if (sp.is_goal(sp.state(0))) return finish(SearchOutcome::Found, {});
  expand(0);
  if (r.initial_h == RelaxedHeuristic::kInfinite)
    return finish(SearchOutcome::Unsolvable, "a goal literal is unreachable even ignoring delete effects");
  while (!open.empty()) {
    if (std::string why = run.exceeded(); !why.empty()) return finish(SearchOutcome::GaveUp, why);
    if (options.stall_work > 0 && run.work() - progress_work > options.stall_work) {
      r.stalled = true;
      return finish(SearchOutcome::GaveUp, "no progress in " + std::to_string(options.stall_work) + " work");
    }
    const OpenEntry e = open.pop();
    sp.successor(e.parent, e.action);
    const auto [id, fresh] = sp.store(e.parent, e.action);
    if (!fresh) continue;  // an entry sits in several sub-queues; the state is made once
    depth.push_back(depth[e.parent] + 1);
    if (lm) {
      accepted.resize(accepted.size() + lw);
      lm->progress(accepted.data() + bt::to_index(e.parent) * lw, sp.state(id),
                   accepted.data() + bt::to_index(id) * lw);
    }
    if (sp.is_goal(sp.state(id))) {
      r.plan = sp.plan_to(id);
      return finish(SearchOutcome::Found, {});
    }
    expand(id);
  }
  return finish(SearchOutcome::Unsolvable, "greedy best-first search exhausted all " + std::to_string(sp.table.size()) +
                                               " reachable states that are not relaxed dead ends");
}

namespace {

// A* on f = g + weight * h, h = h_max (weight 1: optimal) or FF (weighted A*, not optimal).
// `below`: only plans shorter than it are wanted; longer paths are pruned, and exhausting the
// space then proves nothing about solvability.
SearchResult best_first(const Problem& problem, const SearchLimits& limits, const std::vector<char>& usable, int weight,
                        bool use_ff, std::size_t below = std::numeric_limits<std::size_t>::max(), bool costs = false) {
  costs = costs && has_action_costs(*problem.grounded);
  SearchRun run(problem, limits, usable);
  Space& sp = run.sp;
  RelaxedHeuristic& h = run.h;
  SearchResult& r = run.result;
  const auto finish = [&](SearchOutcome o, std::string reason) { return run.finish(o, std::move(reason)); };
  struct Entry {
    std::int64_t f;  // costs may sum past an int
    int h;
    std::int32_t id;
    bool operator>(const Entry& o) const { return f != o.f ? f > o.f : h != o.h ? h > o.h : id < o.id; }
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  std::vector<std::int64_t> g_of{0};
  std::vector<int> h_of;
  std::vector<std::uint8_t> closed{0};
  std::vector<model::ActionId> successors;
  h.use_action_costs(costs && use_ff);
  const auto heuristic = [&](const std::uint64_t* state) { return use_ff ? h.ff(state) : h.hmax(state); };
  const int h0 = heuristic(sp.state(0));
  ++r.evaluated;
  r.initial_h = h0;
  h_of.push_back(h0);
  if (h0 == RelaxedHeuristic::kInfinite)
    return finish(SearchOutcome::Unsolvable, "a goal literal is unreachable even ignoring delete effects");
  if ((h0 > 0 ? 1U : 0U) < below) open.push({static_cast<std::int64_t>(weight) * h0, h0, 0});
  while (!open.empty()) {
    if (std::string why = run.exceeded(); !why.empty()) return finish(SearchOutcome::GaveUp, why);
    const Entry e = open.top();
    open.pop();
    const std::size_t i = bt::to_index(e.id);
    if (closed[i] || e.f != g_of[i] + static_cast<std::int64_t>(weight) * h_of[i]) continue;
    closed[i] = 1;
    if (sp.is_goal(sp.state(e.id))) {
      r.plan = sp.plan_to(e.id);
      return finish(SearchOutcome::Found, {});
    }
    ++r.expanded;
    sp.applicable_actions(sp.state(e.id), successors);
    for (model::ActionId a : successors) {
      sp.successor(e.id, a);
      const auto [id, fresh] = sp.store(e.id, a);
      const std::size_t j = bt::to_index(id);
      const std::int64_t gn = g_of[i] + (costs ? problem.grounded->action(a).cost : 1);
      if (fresh) {
        g_of.push_back(gn);
        closed.push_back(0);
        h_of.push_back(heuristic(sp.state(id)));
        ++r.evaluated;
      } else if (gn < g_of[j]) {
        g_of[j] = gn;
        sp.parent[id] = e.id;
        sp.via[id] = a;
        closed[j] = 0;  // reopened (cannot happen with a consistent h, kept for safety)
      } else {
        continue;
      }
      // A non-goal state (h > 0) needs one more action at least (which may cost nothing).
      if (static_cast<std::size_t>(gn) + (h_of[j] > 0 && !costs ? 1 : 0) >= below) continue;
      if (h_of[j] != RelaxedHeuristic::kInfinite)
        open.push({gn + static_cast<std::int64_t>(weight) * h_of[j], h_of[j], id});
    }
  }
  if (below != std::numeric_limits<std::size_t>::max())
    return finish(SearchOutcome::GaveUp, "no plan shorter than " + std::to_string(below));
  return finish(SearchOutcome::Unsolvable, "A* exhausted all " + std::to_string(sp.table.size()) +
                                               " reachable states that are not relaxed dead ends");
}

}  // namespace

SearchResult exhaustive_search(const Problem& problem, const SearchLimits& limits, const std::vector<char>& usable) {
  SearchRun run(problem, limits, usable);
  Space& sp = run.sp;
  SearchResult& r = run.result;
  std::vector<model::ActionId> successors;
  if (sp.is_goal(sp.state(0))) return run.finish(SearchOutcome::Found, {});
  // Breadth first: state ids are given in the order states are first seen, so the next state to
  // expand is the next id, and the goal is tested when a state is made (the plan is shortest).
  for (std::int32_t id = 0; static_cast<std::size_t>(id) < sp.table.size(); ++id) {
    if (std::string why = run.exceeded(); !why.empty()) return run.finish(SearchOutcome::GaveUp, why);
    ++r.expanded;
    sp.applicable_actions(sp.state(id), successors);
    for (model::ActionId a : successors) {
      sp.successor(id, a);
      // Making the successor (the full layout, its effects), packing and hashing it: without a
      // heuristic these are most of a state's time.
      const auto& act = sp.g.action(a);
      sp.work += sp.full_words + act.add.size() + act.del.size() + 2 * sp.table.words();
      const auto [child, fresh] = sp.store(id, a);
      if (fresh && sp.is_goal(sp.buf.data())) {
        r.plan = sp.plan_to(child);
        return run.finish(SearchOutcome::Found, {});
      }
    }
  }
  return run.finish(SearchOutcome::Unsolvable,
                    "breadth-first search exhausted all " + std::to_string(sp.table.size()) + " reachable states");
}

SearchResult astar_search(const Problem& problem, const SearchLimits& limits, const std::vector<char>& usable) {
  return best_first(problem, limits, usable, 1, false);
}

SearchResult weighted_astar_search(const Problem& problem, const SearchLimits& limits, int weight,
                                   const std::vector<char>& usable, std::size_t below, bool costs) {
  return best_first(problem, limits, usable, weight, true, below, costs);
}

bool has_action_costs(const model::Grounded& g) { return g.domain && g.domain->action_costs; }

std::uint64_t plan_cost(const model::Grounded& g, const std::vector<model::ActionId>& plan) {
  std::uint64_t sum = 0;
  for (model::ActionId a : plan) sum += static_cast<std::uint64_t>(g.action(a).cost);
  return sum;
}

bool plan_reaches_goal(const model::Grounded& g, const model::State& init, const std::vector<model::LiteralId>& goal,
                       const std::vector<model::ActionId>& plan) {
  model::State s = init;
  for (model::ActionId a : plan) {
    if (!model::applicable(g, a, s)) return false;
    model::apply(g, a, s);
  }
  for (model::LiteralId l : goal)
    if (!s.test(bt::to_index(l))) return false;
  return true;
}

std::vector<model::ActionId> eliminate_redundant_actions(const model::Grounded& g, const model::State& init,
                                                         const std::vector<model::LiteralId>& goal,
                                                         std::vector<model::ActionId> plan) {
  std::vector<model::ActionId> trial;
  for (std::size_t i = 0; i < plan.size();) {
    // Drop plan[i], then every later action that no longer applies.
    model::State s = init;
    for (std::size_t k = 0; k < i; ++k) model::apply(g, plan[k], s);
    trial.assign(plan.begin(), plan.begin() + static_cast<std::ptrdiff_t>(i));
    for (std::size_t k = i + 1; k < plan.size(); ++k) {
      if (!model::applicable(g, plan[k], s)) continue;
      model::apply(g, plan[k], s);
      trial.push_back(plan[k]);
    }
    bool reached = true;
    for (model::LiteralId l : goal) reached = reached && s.test(bt::to_index(l));
    if (reached)
      plan.swap(trial);  // plan[i] is now the next action: try it at the same index
    else
      ++i;
  }
  return plan;
}

}  // namespace btforge::planner
