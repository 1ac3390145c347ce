#pragma once
// The open list of the greedy search (btforge/planner/search/search.cpp), after Fast Downward's alternation
// open list as LAMA uses it: several sub-queues, each ordered by its own key, popped in turn;
// every pop goes to the non-empty sub-queue with the lowest priority counter, which the pop then
// raises by one. Boosting lowers the counters of the preferred sub-queues (those holding only
// successors by preferred operators) by an amount, so after progress they are popped that many
// times in a row. A type-based sub-queue (Xie, Müller, Holte and Imai 2014) files entries in
// buckets by a type key and pops a uniformly random entry of a uniformly random bucket: it
// explores plateaus the heuristic ordering never leaves. Seeded, so a search is reproducible.
// Which sub-queues a greedy search has is the table open_lists() in
// btforge/planner/search/search.cpp builds from its GreedyOptions.
#include <cstdint>
#include <queue>
#include <random>
#include <unordered_map>
#include <vector>

#include "btforge/model/grounding.hpp"

namespace btforge::planner {

// A lazy search's entry: the state is made by applying `action` to state `parent` when popped.
struct OpenEntry {
  std::int32_t parent = -1;
  model::ActionId action = -1;
  bool operator==(const OpenEntry& o) const { return parent == o.parent && action == o.action; }
};

class AlternatingOpenList {
 public:
  explicit AlternatingOpenList(std::uint64_t seed = 0) : rng_(seed) {}

  // A sub-queue popped in ascending key, first in first out among equal keys; its index.
  int add_queue(bool preferred);
  // A type-based sub-queue: `key` is the type; its index.
  int add_type_queue();

  void push(int queue, std::int64_t key, OpenEntry e);
  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }
  // From the non-empty sub-queue with the lowest counter (the first of equal ones). Not empty().
  OpenEntry pop();
  // The sub-queue the next pop() takes from, -1 when empty.
  int next_queue() const;
  void boost(int amount);

 private:
  // 24 bytes: a search may hold tens of millions of these.
  struct Keyed {
    std::int64_t key;
    std::uint32_t seq;
    OpenEntry e;
    bool operator>(const Keyed& o) const { return key != o.key ? key > o.key : seq > o.seq; }
  };
  struct Sub {
    bool preferred = false;
    bool typed = false;
    int priority = 0;
    std::priority_queue<Keyed, std::vector<Keyed>, std::greater<>> heap;
    // Type-based: the buckets, and each non-empty bucket's key once in `keys`.
    std::unordered_map<std::int64_t, std::vector<OpenEntry>> buckets;
    std::vector<std::int64_t> keys;
    std::unordered_map<std::int64_t, std::size_t> key_pos;
    std::size_t count = 0;
  };
  std::vector<Sub> subs_;
  std::size_t size_ = 0;
  std::uint32_t seq_ = 0;  // wraps only after 2^32 pushes (100 GB of entries)
  std::mt19937_64 rng_;
};

}  // namespace btforge::planner
