// Tick tables for every node kind, Running and halting, against a scripted World that records
// every call the executor makes.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <map>
#include <string>
#include <vector>

#include "btforge/bt/executor.hpp"

namespace btforge::bt {
namespace {

constexpr Status S = Status::Success;
constexpr Status F = Status::Failure;
constexpr Status R = Status::Running;

// Conditions return condition[id]; actions return result[id] on start and on resume, or the
// next entry of script[id] when one is queued. Every call is logged as "start 0", "resume 1",
// "halt 2", "eval 0", "advance".
class ScriptedWorld : public World {
 public:
  std::map<LeafId, bool> condition;
  std::map<LeafId, Status> result;
  std::map<LeafId, std::vector<Status>> script;
  std::vector<std::string> log;

  bool evaluate(LeafId id) override {
    log.push_back("eval " + std::to_string(id));
    return condition[id];
  }
  Status start(LeafId id) override {
    log.push_back("start " + std::to_string(id));
    return next(id);
  }
  Status resume(LeafId id) override {
    log.push_back("resume " + std::to_string(id));
    return next(id);
  }
  void halt(LeafId id) override { log.push_back("halt " + std::to_string(id)); }
  void advance() override { log.push_back("advance"); }

  // The calls since the last take(), without "advance".
  std::vector<std::string> take() {
    std::vector<std::string> out;
    for (auto& entry : log)
      if (entry != "advance") out.push_back(entry);
    log.clear();
    return out;
  }

 private:
  Status next(LeafId id) {
    auto it = script.find(id);
    if (it != script.end() && !it->second.empty()) {
      Status s = it->second.front();
      it->second.erase(it->second.begin());
      return s;
    }
    auto r = result.find(id);
    return r == result.end() ? S : r->second;
  }
};

Tree actions(NodeKind kind, int n, std::int32_t threshold = 0) {
  std::vector<Tree> children;
  for (int k = 0; k < n; ++k) children.push_back(Tree::make_leaf(Node::action(k)));
  return Tree::make_control(kind, children, threshold);
}

using Strings = std::vector<std::string>;

TEST(Executor, SequenceTickTable) {
  // For every pair of child results: the Sequence returns the first that is not Success and
  // ticks no child after it.
  for (Status a : {S, F, R})
    for (Status b : {S, F, R}) {
      const Tree tree = actions(NodeKind::Sequence, 2);
      Executor ex(tree);
      ScriptedWorld w;
      w.result = {{0, a}, {1, b}};
      const Status expected = a != S ? a : b;
      EXPECT_EQ(ex.tick(w), expected) << to_string(a) << "," << to_string(b);
      const Strings calls = a != S ? Strings{"start 0"} : Strings{"start 0", "start 1"};
      EXPECT_EQ(w.take(), calls);
      EXPECT_EQ(ex.last_status()[0], expected);
      EXPECT_EQ(ex.last_status()[2], a != S ? Status::Idle : b);
    }
}

TEST(Executor, FallbackTickTable) {
  for (Status a : {S, F, R})
    for (Status b : {S, F, R}) {
      const Tree tree = actions(NodeKind::Fallback, 2);
      Executor ex(tree);
      ScriptedWorld w;
      w.result = {{0, a}, {1, b}};
      const Status expected = a != F ? a : b;
      EXPECT_EQ(ex.tick(w), expected) << to_string(a) << "," << to_string(b);
      const Strings calls = a != F ? Strings{"start 0"} : Strings{"start 0", "start 1"};
      EXPECT_EQ(w.take(), calls);
    }
}

TEST(Executor, ParallelTickTableAllThresholds) {
  // Table 1 of the thesis: Success when >= M succeed, Failure when > N-M fail, else Running;
  // every child is ticked; children still running when the Parallel finishes are halted.
  const int n = 3;
  for (std::int32_t threshold : {0, 1, 2, 3}) {
    const int m = threshold == 0 ? n : threshold;
    for (int code = 0; code < 27; ++code) {
      std::vector<Status> child = {std::array<Status, 3>{S, F, R}[code % 3],
                                   std::array<Status, 3>{S, F, R}[code / 3 % 3],
                                   std::array<Status, 3>{S, F, R}[code / 9]};
      const int successes = static_cast<int>(std::count(child.begin(), child.end(), S));
      const int failures = static_cast<int>(std::count(child.begin(), child.end(), F));
      const Status expected = successes >= m ? S : failures > n - m ? F : R;
      const Tree tree = actions(NodeKind::Parallel, n, threshold);
      Executor ex(tree);
      ScriptedWorld w;
      for (int k = 0; k < n; ++k) w.result[k] = child[k];
      SCOPED_TRACE("M=" + std::to_string(m) + " children " + std::string(to_string(child[0])) + "," +
                   std::string(to_string(child[1])) + "," + std::string(to_string(child[2])));
      EXPECT_EQ(ex.tick(w), expected);
      Strings calls = {"start 0", "start 1", "start 2"};
      if (expected != R)
        for (int k = 0; k < n; ++k)
          if (child[k] == R) calls.push_back("halt " + std::to_string(k));
      EXPECT_EQ(w.take(), calls);
    }
  }
}

TEST(Executor, ConditionsAreEvaluatedNeverStarted) {
  const Tree tree = Tree::make_control(NodeKind::Sequence,
                                       {Tree::make_leaf(Node::condition(0)), Tree::make_leaf(Node::condition(1))});
  Executor ex(tree);
  ScriptedWorld w;
  w.condition = {{0, true}, {1, false}};
  EXPECT_EQ(ex.tick(w), F);
  EXPECT_EQ(w.take(), (Strings{"eval 0", "eval 1"}));
  w.condition[1] = true;
  EXPECT_EQ(ex.tick(w), S);
  EXPECT_EQ(w.take(), (Strings{"eval 0", "eval 1"}));
}

TEST(Executor, RunningActionIsResumedThenStartedAfreshOnceFinished) {
  const Tree tree = Tree::make_leaf(Node::action(0));
  Executor ex(tree);
  ScriptedWorld w;
  w.script[0] = {R, R, S, R};
  EXPECT_EQ(ex.tick(w), R);
  EXPECT_EQ(ex.tick(w), R);
  EXPECT_EQ(ex.tick(w), S);
  EXPECT_EQ(ex.tick(w), R);
  EXPECT_EQ(w.take(), (Strings{"start 0", "resume 0", "resume 0", "start 0"}));
}

TEST(Executor, TickAdvancesTheWorldOncePerTick) {
  const Tree tree = actions(NodeKind::Sequence, 3);
  Executor ex(tree);
  ScriptedWorld w;
  ex.tick(w);
  ex.tick(w);
  EXPECT_EQ(std::count(w.log.begin(), w.log.end(), "advance"), 2);
  EXPECT_EQ(w.log.back(), "advance");
}

TEST(Executor, ActionNoLongerReachedIsHalted) {
  // s( c0 a0 ): a0 runs while c0 holds; once c0 fails a0 is halted, after the tick's ticking.
  const Tree tree =
      Tree::make_control(NodeKind::Sequence, {Tree::make_leaf(Node::condition(0)), Tree::make_leaf(Node::action(0))});
  Executor ex(tree);
  ScriptedWorld w;
  w.condition[0] = true;
  w.result[0] = R;
  EXPECT_EQ(ex.tick(w), R);
  EXPECT_EQ(ex.tick(w), R);
  EXPECT_EQ(w.take(), (Strings{"eval 0", "start 0", "eval 0", "resume 0"}));
  w.condition[0] = false;
  EXPECT_EQ(ex.tick(w), F);
  EXPECT_EQ(w.take(), (Strings{"eval 0", "halt 0"}));
  EXPECT_EQ(ex.last_status()[2], Status::Idle);
  // Reached again: started, not resumed.
  w.condition[0] = true;
  EXPECT_EQ(ex.tick(w), R);
  EXPECT_EQ(w.take(), (Strings{"eval 0", "start 0"}));
}

TEST(Executor, FallbackHaltsLowerPriorityActionWhenHigherOneSucceeds) {
  // f( c0 a0 ): the goal becomes true while a0 runs -> a0 halted.
  const Tree tree =
      Tree::make_control(NodeKind::Fallback, {Tree::make_leaf(Node::condition(0)), Tree::make_leaf(Node::action(0))});
  Executor ex(tree);
  ScriptedWorld w;
  w.result[0] = R;
  EXPECT_EQ(ex.tick(w), R);
  w.condition[0] = true;
  EXPECT_EQ(ex.tick(w), S);
  EXPECT_EQ(w.take(), (Strings{"eval 0", "start 0", "eval 0", "halt 0"}));
}

TEST(Executor, SwitchingBetweenRunningActionsHaltsTheOldOne) {
  // f( s(c0 a0) a1 ): a1 runs; when c0 becomes true a0 starts and a1 is halted.
  const Tree tree = Tree::make_control(
      NodeKind::Fallback,
      {Tree::make_control(NodeKind::Sequence, {Tree::make_leaf(Node::condition(0)), Tree::make_leaf(Node::action(0))}),
       Tree::make_leaf(Node::action(1))});
  Executor ex(tree);
  ScriptedWorld w;
  w.result = {{0, R}, {1, R}};
  EXPECT_EQ(ex.tick(w), R);
  EXPECT_EQ(w.take(), (Strings{"eval 0", "start 1"}));
  w.condition[0] = true;
  EXPECT_EQ(ex.tick(w), R);
  EXPECT_EQ(w.take(), (Strings{"eval 0", "start 0", "halt 1"}));
}

TEST(Executor, SequenceWithMemoryResumesFromRunningChild) {
  const Tree tree = actions(NodeKind::SequenceMemory, 3);
  Executor ex(tree);
  ScriptedWorld w;
  w.script[1] = {R, S};
  w.script[2] = {R, S};
  EXPECT_EQ(ex.tick(w), R);
  EXPECT_EQ(w.take(), (Strings{"start 0", "start 1"}));
  EXPECT_EQ(ex.tick(w), R);  // a0 is not ticked again
  EXPECT_EQ(w.take(), (Strings{"resume 1", "start 2"}));
  EXPECT_EQ(ex.last_status()[1], Status::Idle);
  EXPECT_EQ(ex.tick(w), S);
  EXPECT_EQ(w.take(), (Strings{"resume 2"}));
  // Finished with Success: starts over.
  EXPECT_EQ(ex.tick(w), S);
  EXPECT_EQ(w.take(), (Strings{"start 0", "start 1", "start 2"}));
}

TEST(Executor, SequenceWithMemoryStartsOverAfterFailure) {
  const Tree tree = actions(NodeKind::SequenceMemory, 3);
  Executor ex(tree);
  ScriptedWorld w;
  w.script[1] = {R, F};
  EXPECT_EQ(ex.tick(w), R);
  EXPECT_EQ(ex.tick(w), F);
  EXPECT_EQ(w.take(), (Strings{"start 0", "start 1", "resume 1"}));
  EXPECT_EQ(ex.tick(w), S);
  EXPECT_EQ(w.take(), (Strings{"start 0", "start 1", "start 2"}));
}

TEST(Executor, MemorylessSequenceReticksFromFirstChild) {
  const Tree tree = actions(NodeKind::Sequence, 2);
  Executor ex(tree);
  ScriptedWorld w;
  w.script[1] = {R, S};
  EXPECT_EQ(ex.tick(w), R);
  EXPECT_EQ(ex.tick(w), S);
  EXPECT_EQ(w.take(), (Strings{"start 0", "start 1", "start 0", "resume 1"}));
}

TEST(Executor, FallbackWithMemoryResumesFromRunningChild) {
  const Tree tree = actions(NodeKind::FallbackMemory, 3);
  Executor ex(tree);
  ScriptedWorld w;
  w.result = {{0, F}, {1, R}, {2, S}};
  EXPECT_EQ(ex.tick(w), R);
  EXPECT_EQ(w.take(), (Strings{"start 0", "start 1"}));
  w.result[1] = F;
  EXPECT_EQ(ex.tick(w), S);  // a0 not ticked again; a1 fails, a2 succeeds
  EXPECT_EQ(w.take(), (Strings{"resume 1", "start 2"}));
  EXPECT_EQ(ex.tick(w), S);  // finished: starts over from a0
  EXPECT_EQ(w.take(), (Strings{"start 0", "start 1", "start 2"}));
}

TEST(Executor, MemoryIsResetWhenTheMemoryNodeIsHalted) {
  // s( c0 sm( a0 a1 ) ): sm remembers a1; c0 fails -> sm not reached -> a1 halted, memory gone.
  const Tree tree = Tree::make_control(NodeKind::Sequence,
                                       {Tree::make_leaf(Node::condition(0)), actions(NodeKind::SequenceMemory, 2)});
  Executor ex(tree);
  ScriptedWorld w;
  w.condition[0] = true;
  w.result[1] = R;
  EXPECT_EQ(ex.tick(w), R);
  EXPECT_EQ(ex.tick(w), R);
  EXPECT_EQ(w.take(), (Strings{"eval 0", "start 0", "start 1", "eval 0", "resume 1"}));
  w.condition[0] = false;
  EXPECT_EQ(ex.tick(w), F);
  EXPECT_EQ(w.take(), (Strings{"eval 0", "halt 1"}));
  w.condition[0] = true;
  EXPECT_EQ(ex.tick(w), R);
  EXPECT_EQ(w.take(), (Strings{"eval 0", "start 0", "start 1"}));
}

TEST(Executor, MemoryIsResetWhenAParallelHaltsIt) {
  // p1( a0 sm( a1 a2 ) ): a0 runs, then succeeds while sm waits on a2 -> sm halted and reset.
  const Tree tree =
      Tree::make_control(NodeKind::Parallel,
                         {Tree::make_leaf(Node::action(0)),
                          Tree::make_control(NodeKind::SequenceMemory,
                                             {Tree::make_leaf(Node::action(1)), Tree::make_leaf(Node::action(2))})},
                         1);
  Executor ex(tree);
  ScriptedWorld w;
  w.script[0] = {R, S};
  w.result[2] = R;
  EXPECT_EQ(ex.tick(w), R);
  EXPECT_EQ(w.take(), (Strings{"start 0", "start 1", "start 2"}));
  EXPECT_EQ(ex.tick(w), S);
  EXPECT_EQ(w.take(), (Strings{"resume 0", "resume 2", "halt 2"}));
  EXPECT_EQ(ex.tick(w), S);
  EXPECT_EQ(w.take(), (Strings{"start 0", "start 1", "start 2", "halt 2"}));
}

TEST(Executor, ParallelHaltsRunningChildrenWhenItFinishesAndRestartsThem) {
  const Tree tree = actions(NodeKind::Parallel, 2, 1);
  Executor ex(tree);
  ScriptedWorld w;
  w.script[0] = {R, S};
  w.result[1] = R;
  EXPECT_EQ(ex.tick(w), R);
  EXPECT_EQ(ex.tick(w), S);
  EXPECT_EQ(w.take(), (Strings{"start 0", "start 1", "resume 0", "resume 1", "halt 1"}));
  EXPECT_EQ(ex.last_status()[2], Status::Idle);
  w.result[0] = R;
  EXPECT_EQ(ex.tick(w), R);
  EXPECT_EQ(w.take(), (Strings{"start 0", "start 1"}));  // halted ones start afresh
}

TEST(Executor, ParallelFailsWhenMoreThanNMinusMFail) {
  const Tree tree = actions(NodeKind::Parallel, 3, 2);  // fails when 2 fail
  Executor ex(tree);
  ScriptedWorld w;
  w.result = {{0, F}, {1, R}, {2, R}};
  EXPECT_EQ(ex.tick(w), R);
  w.result[2] = F;
  EXPECT_EQ(ex.tick(w), F);
  EXPECT_EQ(w.take(), (Strings{"start 0", "start 1", "start 2", "start 0", "resume 1", "resume 2", "halt 1"}));
}

TEST(Executor, HaltedByParallelIsReportedAsRunningToIdle) {
  // The halt must not overwrite the status the action had, or traces would never see the halted
  // action leave Running.
  const Tree tree = actions(NodeKind::Parallel, 2, 1);
  Executor ex(tree);
  ScriptedWorld w;
  w.script[0] = {R, S};
  w.result[1] = R;
  std::vector<std::string> changes;
  ex.on_status_change = [&](std::int32_t node, Status before, Status now) {
    changes.push_back(std::to_string(node) + ":" + std::string(to_string(before)) + "->" + std::string(to_string(now)));
  };
  ex.tick(w);
  EXPECT_EQ(changes, (Strings{"0:idle->running", "1:idle->running", "2:idle->running"}));
  changes.clear();
  ex.tick(w);
  EXPECT_EQ(changes, (Strings{"0:running->success", "1:running->success", "2:running->idle"}));
  EXPECT_EQ(std::count(w.log.begin(), w.log.end(), "halt 1"), 1);  // halted exactly once
}

TEST(Executor, NestedParallelsHaltEachActionOnce) {
  // p1( a0 p1( a1 a2 ) ) with a0 and a2 running, a1 succeeding: the inner Parallel halts a2.
  std::vector<Tree> inner_children = {Tree::make_leaf(Node::action(1)), Tree::make_leaf(Node::action(2))};
  const Tree nested = Tree::make_control(
      NodeKind::Parallel, {Tree::make_leaf(Node::action(0)), Tree::make_control(NodeKind::Parallel, inner_children, 1)},
      1);
  Executor ex(nested);
  ScriptedWorld w;
  w.result = {{0, R}, {1, S}, {2, R}};
  EXPECT_EQ(ex.tick(w), S);
  EXPECT_EQ(w.take(), (Strings{"start 0", "start 1", "start 2", "halt 2", "halt 0"}));
}

TEST(Executor, HaltAllHaltsRunningActionsAndForgetsMemory) {
  const Tree tree = actions(NodeKind::SequenceMemory, 2);
  Executor ex(tree);
  ScriptedWorld w;
  w.result[1] = R;
  ex.tick(w);
  w.take();
  ex.halt_all(w);
  EXPECT_EQ(w.take(), (Strings{"halt 1"}));
  EXPECT_EQ(ex.tick(w), R);
  EXPECT_EQ(w.take(), (Strings{"start 0", "start 1"}));
}

TEST(Executor, ResetForgetsStateWithoutCallingTheWorld) {
  const Tree tree = actions(NodeKind::SequenceMemory, 2);
  Executor ex(tree);
  ScriptedWorld w;
  w.result[1] = R;
  ex.tick(w);
  w.take();
  ex.reset();
  EXPECT_TRUE(w.take().empty());
  EXPECT_EQ(ex.visits(), 0u);
  ex.tick(w);
  EXPECT_EQ(w.take(), (Strings{"start 0", "start 1"}));
}

TEST(Executor, CountsVisits) {
  const Tree tree = actions(NodeKind::Sequence, 3);
  Executor ex(tree);
  ScriptedWorld w;
  w.result[1] = F;
  ex.tick(w);  // root, a0, a1
  ex.tick(w);
  EXPECT_EQ(ex.visits(), 6u);
}

TEST(Executor, EmptyTreeFails) {
  const Tree tree;
  Executor ex(tree);
  ScriptedWorld w;
  EXPECT_EQ(ex.tick(w), F);
}

}  // namespace
}  // namespace btforge::bt
