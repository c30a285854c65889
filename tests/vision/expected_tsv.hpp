#pragma once
// Reads the `expected.tsv` beside the real test data (tests/data/*/): one case a line, its name
// then its facelet string; lines starting with '#' are comments.

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace bimanip::vision::test {

struct ExpectedCube {
  std::string name, facelets;
};

inline std::vector<ExpectedCube> read_expected_tsv(const std::string& path) {
  std::ifstream in(path);
  std::vector<ExpectedCube> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    ExpectedCube row;
    fields >> row.name >> row.facelets;
    rows.push_back(row);
  }
  return rows;
}

}  // namespace bimanip::vision::test
