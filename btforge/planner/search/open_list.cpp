#include "btforge/planner/search/open_list.hpp"

namespace btforge::planner {

int AlternatingOpenList::add_queue(bool preferred) {
  subs_.emplace_back();
  subs_.back().preferred = preferred;
  return static_cast<int>(subs_.size()) - 1;
}

int AlternatingOpenList::add_type_queue() {
  subs_.emplace_back();
  subs_.back().typed = true;
  return static_cast<int>(subs_.size()) - 1;
}

void AlternatingOpenList::push(int queue, std::int64_t key, OpenEntry e) {
  Sub& s = subs_[bt::to_index(queue)];
  ++size_;
  ++s.count;
  if (!s.typed) {
    s.heap.push({key, seq_++, e});
    return;
  }
  auto& bucket = s.buckets[key];
  if (bucket.empty()) {
    s.key_pos[key] = s.keys.size();
    s.keys.push_back(key);
  }
  bucket.push_back(e);
}

int AlternatingOpenList::next_queue() const {
  int best = -1;
  for (std::size_t i = 0; i < subs_.size(); ++i)
    if (subs_[i].count > 0 && (best < 0 || subs_[i].priority < subs_[bt::to_index(best)].priority))
      best = static_cast<int>(i);
  return best;
}

OpenEntry AlternatingOpenList::pop() {
  Sub& s = subs_[bt::to_index(next_queue())];
  ++s.priority;
  --s.count;
  --size_;
  if (!s.typed) {
    const OpenEntry e = s.heap.top().e;
    s.heap.pop();
    return e;
  }
  const std::size_t k = static_cast<std::size_t>(rng_() % s.keys.size());
  const std::int64_t key = s.keys[k];
  auto& bucket = s.buckets[key];
  const std::size_t j = static_cast<std::size_t>(rng_() % bucket.size());
  const OpenEntry e = bucket[j];
  bucket[j] = bucket.back();
  bucket.pop_back();
  if (bucket.empty()) {
    // Swap-remove the key, keeping key_pos in step.
    const std::int64_t last = s.keys.back();
    s.keys[k] = last;
    s.key_pos[last] = k;
    s.keys.pop_back();
    s.key_pos.erase(key);
    s.buckets.erase(key);
  }
  return e;
}

void AlternatingOpenList::boost(int amount) {
  for (Sub& s : subs_)
    if (s.preferred) s.priority -= amount;
}

}  // namespace btforge::planner
