#pragma once
// The bad-file corpora's manifests (tests/model/bad*/EXPECTED.tsv): one row per file, tab
// separated: file, line, column, a fragment of the first error's message.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace btforge::model::testing {

struct Expected {
  std::string file;
  int line = 0;
  int column = 0;
  std::string fragment;
};

inline std::vector<Expected> read_manifest(const std::string& path) {
  std::ifstream in(path);
  std::vector<Expected> out;
  std::string row;
  while (std::getline(in, row)) {
    if (row.empty() || row[0] == '#') continue;
    std::vector<std::string> cols;
    std::stringstream ss(row);
    std::string col;
    while (std::getline(ss, col, '\t')) cols.push_back(col);
    if (cols.size() != 4) {
      ADD_FAILURE() << "malformed manifest row: " << row;
      continue;
    }
    out.push_back(Expected{cols[0], std::stoi(cols[1]), std::stoi(cols[2]), cols[3]});
  }
  return out;
}

}  // namespace btforge::model::testing
