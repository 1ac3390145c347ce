// The complete search's last resorts (btforge/planner/search/search.hpp, btforge/planner/solve.cpp): the
// greedy search without preferred operators where they lead into a region of low FF values that
// is a dead end the relaxation cannot see, and the blind breadth-first search that proves a task
// unsolvable whose reachable states it can visit. Budgets are counted work, so these tests do not
// depend on the machine.
#include <gtest/gtest.h>

#include <string>

#include "btforge/planner/search/search.hpp"
#include "btforge/planner/solve.hpp"
#include "planner_fixture.hpp"
#include "random_strips_gen.hpp"

namespace btforge::planner {
namespace {

std::string lamps(int n) {
  std::string t;
  for (int i = 0; i < n; ++i) t += (i ? ", l" : "l") + std::to_string(i);
  return t;
}

// Two routes of three actions to g; FF's relaxed plan of init takes the second (make_u, trap,
// finish_trap), whose first step make_u is the helpful action. But make_u deletes the first
// route's start and trap deletes u, so after make_u the goal is out of reach while every relaxed
// plan still needs just two actions: with n lamps, 2^n states of FF 2 that only a search that
// visits them all learns are dead. The lamps change nothing else.
std::string trap_task(int n) {
  return "domain: trap\ntypes:\n  lamp: [" + lamps(n) +
         "]\n"
         "predicates:\n  s0: []\n  s1: []\n  s2: []\n  k: []\n  u: []\n  t: []\n  g: []\n  lit: [lamp]\n"
         "actions:\n"
         "  make_u: {pre: [k], add: [u], del: [s0]}\n"
         "  trap: {pre: [k], add: [t], del: [k, u, s0]}\n"
         "  finish_trap: {pre: [t, u], add: [g]}\n"
         "  step1: {pre: [s0], add: [s1]}\n"
         "  step2: {pre: [s1], add: [s2]}\n"
         "  finish_good: {pre: [s2], add: [g]}\n"
         "  switch_on: {params: {x: lamp}, pre: [], add: [lit(x)]}\n"
         "  switch_off: {params: {x: lamp}, pre: [lit(x)], del: [lit(x)]}\n"
         "init: [k, s0]\ngoal: [g]\n";
}

// n pigeons, n - 1 holes, and n lamps: every relaxed plan houses all pigeons, no real one can;
// the reachable states (placements times lamps) are finite and few.
std::string pigeonhole_with_lamps(int n) {
  std::string pigeons, holes, init, goal;
  for (int i = 0; i < n; ++i) {
    pigeons += (i ? ", p" : "p") + std::to_string(i);
    init += (i ? ", outside(p" : "outside(p") + std::to_string(i) + ")";
    goal += (i ? ", housed(p" : "housed(p") + std::to_string(i) + ")";
  }
  for (int i = 0; i + 1 < n; ++i) {
    holes += (i ? ", h" : "h") + std::to_string(i);
    init += ", free(h" + std::to_string(i) + ")";
  }
  return "domain: pigeonhole_lamps\ntypes:\n  pigeon: [" + pigeons + "]\n  hole: [" + holes + "]\n  lamp: [" +
         lamps(n) +
         "]\n"
         "predicates:\n  free: [hole]\n  outside: [pigeon]\n  housed: [pigeon]\n  lit: [lamp]\n"
         "actions:\n"
         "  house:\n    params: {x: pigeon, h: hole}\n    pre: [outside(x), free(h)]\n"
         "    add: [housed(x)]\n    del: [outside(x), free(h)]\n"
         "  switch_on: {params: {x: lamp}, pre: [], add: [lit(x)]}\n"
         "  switch_off: {params: {x: lamp}, pre: [lit(x)], del: [lit(x)]}\n"
         "init: [" +
         init + "]\ngoal: [" + goal + "]\n";
}

// FF's own queues only, so that the test shows the preferred operators' effect alone.
GreedyOptions ff_queues(bool preferred) {
  GreedyOptions o;
  o.landmarks = false;
  o.type_based = false;
  o.novelty = false;
  o.preferred = preferred;
  return o;
}

TEST(TrapTask, PreferredOperatorsLeadIntoTheDeadRegionAndThePlainSearchEscapesIt) {
  const auto l = testing::load_text(trap_task(12));
  ASSERT_TRUE(l.ok()) << l.errors;
  SearchLimits limits;
  limits.max_work = 1'000'000;
  const SearchResult preferred = greedy_search(l.problem(), limits, ff_queues(true));
  EXPECT_EQ(preferred.outcome, SearchOutcome::GaveUp) << preferred.stored;
  EXPECT_GT(preferred.stored, 4096u);  // in the dead region
  const SearchResult plain = greedy_search(l.problem(), limits, ff_queues(false));
  ASSERT_EQ(plain.outcome, SearchOutcome::Found);
  EXPECT_EQ(plain.plan.size(), 3u);
  EXPECT_LT(plain.stored, 100u);
}

TEST(TrapTask, SolveTriesTheSearchWithoutPreferredOperatorsWhenTheFirstGivesUp) {
  const auto l = testing::load_text(trap_task(12));
  ASSERT_TRUE(l.ok()) << l.errors;
  SolveOptions o;
  o.use_pabt = false;
  o.greedy = ff_queues(true);
  o.search_work = 1'400'000;  // 70% for the first search: it gives up
  o.exhaustive_work = 0;      // (breadth first would find the 3 actions too)
  const Result r = solve(l.problem(), o);
  ASSERT_EQ(r.status, Status::Solved) << r.reason;
  EXPECT_EQ(r.method, "search-gbfs-ff-unpreferred");
  EXPECT_EQ(r.plan_length, 3u);
  o.unpreferred_share = 0.0;
  const Result without = solve(l.problem(), o);
  EXPECT_EQ(without.status, Status::GaveUp) << without.reason;
}

TEST(TrapTask, AStalledSearchGivesUpEarlyAndLeavesItsBudget) {
  const auto l = testing::load_text(trap_task(12));
  ASSERT_TRUE(l.ok()) << l.errors;
  GreedyOptions o = ff_queues(true);
  const SearchResult patient = greedy_search(l.problem(), {}, o);
  ASSERT_EQ(patient.outcome, SearchOutcome::Found);  // after the whole dead region
  o.stall_work = 100'000;
  const SearchResult stalled = greedy_search(l.problem(), {}, o);
  EXPECT_EQ(stalled.outcome, SearchOutcome::GaveUp);
  EXPECT_EQ(stalled.reason, "no progress in 100000 work");
  EXPECT_LT(stalled.work, patient.work / 4);
  // solve: the first search stalls on a fifth of 4 M work, the plain search solves the task.
  SolveOptions so;
  so.use_pabt = false;
  so.greedy = ff_queues(true);
  so.search_work = 4'000'000;
  so.stall_share = 0.2;
  const Result r = solve(l.problem(), so);
  ASSERT_EQ(r.status, Status::Solved) << r.reason;
  EXPECT_EQ(r.method, "search-gbfs-ff-unpreferred");
}

TEST(ExhaustiveSearch, ProvesUnsolvableOnWorkTheHeuristicSearchRunsOutOf) {
  const auto l = testing::load_text(pigeonhole_with_lamps(5));
  ASSERT_TRUE(l.ok()) << l.errors;
  SearchLimits limits;
  limits.max_work = 500'000;
  // Every relaxed plan houses all five pigeons: no state is a relaxed dead end until four are.
  const SearchResult greedy = greedy_search(l.problem(), limits);
  EXPECT_EQ(greedy.outcome, SearchOutcome::GaveUp) << greedy.reason;
  const SearchResult bfs = exhaustive_search(l.problem(), limits);
  ASSERT_EQ(bfs.outcome, SearchOutcome::Unsolvable) << bfs.reason;
  // A state is which pigeons are housed and which holes are taken, as many of each: the sum of
  // C(5, k) C(4, k) for k = 0..4 is 126; times 2^5 lamp states.
  const std::uint64_t placements = 1 + 5 * 4 + 10 * 6 + 10 * 4 + 5 * 1;
  EXPECT_EQ(bfs.stored, placements * 32);
  EXPECT_LT(bfs.work, limits.max_work);
}

TEST(ExhaustiveSearch, SolveProvesUnsolvableWhereTheHeuristicSearchesGiveUp) {
  const auto l = testing::load_text(pigeonhole_with_lamps(5));
  ASSERT_TRUE(l.ok()) << l.errors;
  SolveOptions o;
  o.search_work = 500'000;
  o.exhaustive_work = 500'000;
  const Result r = solve(l.problem(), o);
  EXPECT_EQ(r.status, Status::Unreachable) << r.reason;
  EXPECT_NE(r.reason.find("unsolvable (proved: breadth-first search exhausted all"), std::string::npos) << r.reason;
  EXPECT_TRUE(r.tree.empty());
  o.exhaustive_work = 0;
  EXPECT_EQ(solve(l.problem(), o).status, Status::GaveUp);
}

TEST(ExhaustiveSearch, FindsShortestPlansOnRandomTasks) {
  int solved = 0;
  for (std::uint64_t seed = 0; seed < 60; ++seed) {
    const auto l = testing::load_text(testing::random_strips_yaml(seed, true, 12, 24));
    ASSERT_TRUE(l.ok()) << l.errors;
    const SearchResult bfs = exhaustive_search(l.problem(), {});
    const SearchResult astar = astar_search(l.problem(), {});
    ASSERT_EQ(bfs.outcome, astar.outcome) << seed;
    if (bfs.outcome != SearchOutcome::Found) continue;
    ++solved;
    EXPECT_TRUE(plan_reaches_goal(*l.grounded, l.problem().init, l.problem().goal, bfs.plan)) << seed;
    EXPECT_EQ(bfs.plan.size(), astar.plan.size()) << seed;
  }
  EXPECT_EQ(solved, 60);
}

// 12 lamps and a two-place predicate of which actions change only the diagonal: 144 literals,
// 12 that change, so states are stored compactly. Every one of the 2^12 lamp states is one
// stored state, and every search plans the two switches.
TEST(ExhaustiveSearch, CompactStatesKeepEveryStateApart) {
  const std::string text = "domain: diagonal\ntypes:\n  lamp: [" + lamps(12) +
                           "]\npredicates:\n  lit: [lamp, lamp]\nactions:\n"
                           "  switch_on: {params: {x: lamp}, pre: [], add: [lit(x, x)]}\n"
                           "  switch_off: {params: {x: lamp}, pre: [lit(x, x)], del: [lit(x, x)]}\n"
                           "init: [lit(l0, l1)]\ngoal: [lit(l3, l3), lit(l11, l11), lit(l0, l1)]\n";
  const auto l = testing::load_text(text);
  ASSERT_TRUE(l.ok()) << l.errors;
  ASSERT_GE(l.grounded->literal_count(), 128u) << "not a compact layout";
  for (const SearchResult& r :
       {greedy_search(l.problem(), {}), astar_search(l.problem(), {}), exhaustive_search(l.problem(), {})}) {
    ASSERT_EQ(r.outcome, SearchOutcome::Found);
    EXPECT_EQ(r.plan.size(), 2u);
    EXPECT_TRUE(plan_reaches_goal(*l.grounded, l.problem().init, l.problem().goal, r.plan));
  }
  // A goal no action adds and init lacks: the search visits every reachable state.
  auto unreachable = l.problem();
  bt::IdVector<char, model::LiteralId> added(l.grounded->literal_count(), 0);
  for (const auto& a : l.grounded->actions)
    for (model::LiteralId q : a.add) added[q] = 1;
  unreachable.goal.clear();
  for (model::LiteralId q = 0; added.contains(q) && unreachable.goal.empty(); ++q)
    if (!added[q] && !unreachable.init.test(bt::to_index(q))) unreachable.goal = {q};
  ASSERT_EQ(unreachable.goal.size(), 1u);
  SearchLimits limits;
  const SearchResult all = exhaustive_search(unreachable, limits);
  EXPECT_EQ(all.outcome, SearchOutcome::Unsolvable);
  EXPECT_EQ(all.stored, 4096u);
}

// Two goals, g and m. m has two achievers applicable in init: mark_good, which FF's relaxed plan
// takes (its precondition s0 is settled before mark_bad's k), and mark_bad, which deletes s0 and
// with it the only real route to g (step1, finish). After mark_bad the relaxation still reaches g
// in three actions through make_u, trap and finish_trap, but trap deletes k and u, so the goal is
// out of reach behind 2^n lamp states. Both achievers of m make a landmark true. mark_bad is
// filed under `a` (numbered first; deleted, so no static fact), so it is the first preferred
// successor of init when landmark achievers are preferred.
std::string landmark_trap_task(int n) {
  return "domain: landmark_trap\ntypes:\n  lamp: [" + lamps(n) +
         "]\n"
         "predicates:\n  a: []\n  s0: []\n  k: []\n  s1: []\n  u: []\n  t: []\n  m: []\n  g: []\n  lit: [lamp]\n"
         "actions:\n"
         "  mark_bad: {pre: [a, k], add: [m], del: [a, s0]}\n"
         "  mark_good: {pre: [s0], add: [m]}\n"
         "  step1: {pre: [s0], add: [s1]}\n"
         "  finish: {pre: [s1], add: [g]}\n"
         "  make_u: {pre: [k], add: [u]}\n"
         "  trap: {pre: [k], add: [t], del: [k, u]}\n"
         "  finish_trap: {pre: [t, u], add: [g]}\n"
         "  switch_on: {params: {x: lamp}, pre: [], add: [lit(x)]}\n"
         "  switch_off: {params: {x: lamp}, pre: [lit(x)], del: [lit(x)]}\n"
         "init: [a, k, s0]\ngoal: [g, m]\n";
}

TEST(LandmarkTrap, LandmarkAchieversAsPreferredOperatorsSearchTheDeadBranchFirst) {
  const auto l = testing::load_text(landmark_trap_task(12));
  ASSERT_TRUE(l.ok()) << l.errors;
  const model::Grounded& g = *l.problem().grounded;
  // LAMA-first's configuration as Fast Downward has it: FF's helpful actions are the preferred
  // operators, the landmark count only orders its queues. The boosted preferred queues go
  // straight to the goal; mark_bad, in the unboosted ones, is never reached.
  GreedyOptions fd;
  fd.landmark_preferred = false;
  const SearchResult helpful = greedy_search(l.problem(), {}, fd);
  ASSERT_EQ(helpful.outcome, SearchOutcome::Found) << helpful.reason;
  EXPECT_EQ(helpful.plan.size(), 3u);
  // With the achievers of landmarks preferred too (the default), mark_bad is boosted with
  // mark_good, comes first and its dead branch is searched before the goal is reached.
  const SearchResult achievers = greedy_search(l.problem(), {}, GreedyOptions{});
  ASSERT_EQ(achievers.outcome, SearchOutcome::Found) << achievers.reason;
  EXPECT_EQ(achievers.plan.size(), 3u);
  EXPECT_GT(achievers.expanded, helpful.expanded);
  for (model::ActionId a : achievers.plan) EXPECT_NE(g.action(a).name, "mark_bad");
}

// solve runs the search with FF's helpful actions only after the default one gives up (here at
// its work limit, in the dead branch), and only then: a task the first search solves keeps its plan.
TEST(LandmarkTrap, SolveTriesFFsHelpfulActionsOnlyAfterTheFirstSearchGivesUp) {
  const auto l = testing::load_text(landmark_trap_task(12));
  ASSERT_TRUE(l.ok()) << l.errors;
  GreedyOptions fd;
  fd.landmark_preferred = false;
  fd.id_order = true;
  const SearchResult helpful = greedy_search(l.problem(), {}, fd);
  ASSERT_EQ(helpful.outcome, SearchOutcome::Found) << helpful.reason;
  const SearchResult achievers = greedy_search(l.problem(), {}, GreedyOptions{});
  ASSERT_EQ(achievers.outcome, SearchOutcome::Found) << achievers.reason;
  // The first search gets 20% of the work, too little to get out of the dead branch; the
  // helpful stage enough.
  SolveOptions o;
  o.use_pabt = false;
  o.exhaustive_work = 0;
  o.search_work = achievers.work;
  o.agenda_share = 0.8;
  o.helpful_share = 0.8;
  ASSERT_GT(0.8 * static_cast<double>(o.search_work), 1.05 * static_cast<double>(helpful.work));
  const Result r = solve(l.problem(), o);
  ASSERT_EQ(r.status, Status::Solved) << r.reason;
  EXPECT_EQ(r.method, "search-gbfs-ff-helpful");
  EXPECT_EQ(r.plan_length, 3u);
  o.helpful_share = 0.0;
  const Result without = solve(l.problem(), o);
  EXPECT_NE(without.method, "search-gbfs-ff-helpful");
  // With the budget to finish, the first search's plan, with or without the stage.
  o = SolveOptions{};
  o.use_pabt = false;
  o.search_work = 4 * achievers.work;
  o.helpful_share = 0.0;
  const Result first = solve(l.problem(), o);
  o.helpful_share = SolveOptions{}.helpful_share;
  const Result same = solve(l.problem(), o);
  ASSERT_EQ(first.status, Status::Solved) << first.reason;
  EXPECT_EQ(first.method, "search-gbfs-ff");
  EXPECT_EQ(same.method, "search-gbfs-ff");
  EXPECT_EQ(same.plan_length, first.plan_length);
  EXPECT_EQ(same.stats.nodes, first.stats.nodes);
  EXPECT_EQ(same.stats.search_work, first.stats.search_work);
}

// The helpful stage is LAMA-first's search (no type-based or novelty queue) and gets a third of
// the work, not a tenth: on hiking's ptesting-2-4-8 it needs 829 M work of the 2.5 G and the
// first search had left it 250 M (bench/RESULTS.md, "Hiking: the helpful stage's share").
// LAMA-first's configuration, the helpful stage's (with disjunctive landmarks: the stage before).
GreedyOptions lama_first(bool disjunctive) {
  GreedyOptions fd;
  fd.landmark_preferred = false;
  fd.id_order = true;
  fd.type_based = false;
  fd.novelty = false;
  fd.disjunctive_landmarks = disjunctive;
  return fd;
}

TEST(LandmarkTrap, TheHelpfulStageGetsAThirdOfTheWork) {
  const auto l = testing::load_text(landmark_trap_task(14));
  ASSERT_TRUE(l.ok()) << l.errors;
  const SearchResult helpful = greedy_search(l.problem(), {}, lama_first(false));
  ASSERT_EQ(helpful.outcome, SearchOutcome::Found) << helpful.reason;
  const SearchResult achievers = greedy_search(l.problem(), {}, GreedyOptions{});
  ASSERT_EQ(achievers.outcome, SearchOutcome::Found) << achievers.reason;
  // A budget of which a tenth is too little for the helpful search and a third enough, while
  // the first search stops (at its stall or its limit) before its plan.
  SolveOptions o;
  o.use_pabt = false;
  o.exhaustive_work = 0;
  o.search_work = static_cast<std::uint64_t>(static_cast<double>(helpful.work) / 0.25);
  const auto share = [&](double f) { return f * static_cast<double>(o.search_work); };
  ASSERT_GT(static_cast<double>(achievers.work), share(1.0 - o.agenda_share));
  ASSERT_LT(share(0.1), 0.8 * static_cast<double>(helpful.work));
  ASSERT_GT(share(o.helpful_share), 1.2 * static_cast<double>(helpful.work));
  const Result r = solve(l.problem(), o);
  ASSERT_EQ(r.status, Status::Solved) << r.reason;
  EXPECT_EQ(r.method, "search-gbfs-ff-helpful");
  EXPECT_EQ(r.plan_length, 3u);
}

// Before the helpful stage, LAMA-first's configuration with disjunctive landmarks gets a short
// probe of its own (SolveOptions::disjunctive_share): childsnack pfile11-2 needs 18 M work with
// them (bench/RESULTS.md, "IPC: the last FD-under-1-s misses"). It runs first, on its share only.
TEST(LandmarkTrap, TheDisjunctiveStageRunsBeforeTheHelpfulOneOnItsShare) {
  const auto l = testing::load_text(landmark_trap_task(12));
  ASSERT_TRUE(l.ok()) << l.errors;
  const SearchResult disjunctive = greedy_search(l.problem(), {}, lama_first(true));
  ASSERT_EQ(disjunctive.outcome, SearchOutcome::Found) << disjunctive.reason;
  const SearchResult achievers = greedy_search(l.problem(), {}, GreedyOptions{});
  ASSERT_EQ(achievers.outcome, SearchOutcome::Found) << achievers.reason;
  // The first search gets a fifth of four times its work: too little.
  SolveOptions o;
  o.use_pabt = false;
  o.exhaustive_work = 0;
  o.search_work = 4 * achievers.work;
  o.agenda_share = 0.8;
  o.helpful_share = 0.7;
  o.disjunctive_share = 1.05 * static_cast<double>(disjunctive.work) / static_cast<double>(o.search_work);
  ASSERT_LT(o.disjunctive_share, 0.2);
  const Result r = solve(l.problem(), o);
  ASSERT_EQ(r.status, Status::Solved) << r.reason;
  EXPECT_EQ(r.method, "search-gbfs-ff-disjunctive");
  EXPECT_EQ(r.plan_length, 3u);
  // Too little for it: the helpful stage after it, on its own share.
  o.disjunctive_share *= 0.5;
  const Result after = solve(l.problem(), o);
  ASSERT_EQ(after.status, Status::Solved) << after.reason;
  EXPECT_EQ(after.method, "search-gbfs-ff-helpful");
  EXPECT_GT(after.stats.search_work, r.stats.search_work);
  o.disjunctive_share = 0.0;
  const Result without = solve(l.problem(), o);
  EXPECT_EQ(without.method, "search-gbfs-ff-helpful");
}

// The first search's CPU net is split as its work is (1 - agenda_share of it): where its work
// runs slower than counted, the net stopped it, not its budget, and the stages after it got no
// time (childsnack pfile11-2 at 9.6 s of 10). In a dead region of 2^40 states no budget of work
// ends the first search within the net; the search without preferred operators after it still
// finds the plan.
TEST(TrapTask, TheFirstSearchLeavesTheLaterStagesTheirShareOfTheNet) {
  const auto l = testing::load_text(trap_task(40));
  ASSERT_TRUE(l.ok()) << l.errors;
  SolveOptions o;
  o.use_pabt = false;
  o.greedy = ff_queues(true);
  o.exhaustive_work = 0;
  o.limits.max_seconds = 0.5;
  o.search.max_seconds = 0.5;
  const Result r = solve(l.problem(), o);
  ASSERT_EQ(r.status, Status::Solved) << r.reason;
  EXPECT_EQ(r.method, "search-gbfs-ff-unpreferred");
  EXPECT_EQ(r.plan_length, 3u);
  EXPECT_GE(r.stats.time_limits, 1u);
  // Nothing after it: the reason names its net, 40% of the 0.5 s.
  o.unpreferred_share = 0.0;
  o.agenda_share = 0.6;
  const Result alone = solve(l.problem(), o);
  ASSERT_EQ(alone.status, Status::GaveUp);
  const std::string key = "search time limit ";
  const std::size_t at = alone.reason.find(key);
  ASSERT_NE(at, std::string::npos) << alone.reason;
  EXPECT_LT(std::stod(alone.reason.substr(at + key.size())), 0.21) << alone.reason;
}

}  // namespace
}  // namespace btforge::planner
