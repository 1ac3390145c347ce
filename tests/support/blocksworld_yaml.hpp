#pragma once
// The 4-operator Blocksworld as a YAML domain of `blocks` blocks, all on the table, goal
// on(b0, b1): grounding's counts are known in closed form (tests/model/grounding_test.cpp) and its
// speed is a benchmark (bench/bench_bt.cpp).
#include <string>

namespace btforge::model::testing {

inline std::string blocksworld_yaml(int blocks) {
  std::string objs, init = "hand_empty";
  for (int i = 0; i < blocks; ++i) {
    const std::string b = "b" + std::to_string(i);
    objs += (i ? ", " : "") + b;
    init += ", ontable(" + b + "), clear(" + b + ")";
  }
  return "domain: bw\ntypes:\n  block: [" + objs +
         "]\n"
         "predicates: {on: [block, block], ontable: [block], clear: [block], holding: [block], hand_empty: []}\n"
         "actions:\n"
         "  pickup: {params: {x: block}, pre: [hand_empty, clear(x), ontable(x)], add: [holding(x)],"
         " del: [hand_empty, clear(x), ontable(x)]}\n"
         "  putdown: {params: {x: block}, pre: [holding(x)], add: [ontable(x), clear(x), hand_empty],"
         " del: [holding(x)]}\n"
         "  stack: {params: {x: block, y: block}, pre: [holding(x), clear(y)],"
         " add: [on(x, y), clear(x), hand_empty], del: [holding(x), clear(y)]}\n"
         "  unstack: {params: {x: block, y: block}, pre: [hand_empty, clear(x), on(x, y)],"
         " add: [holding(x), clear(y)], del: [hand_empty, clear(x), on(x, y)]}\n"
         "init: [" +
         init + "]\ngoal: [on(b0, b1)]\n";
}

}  // namespace btforge::model::testing
