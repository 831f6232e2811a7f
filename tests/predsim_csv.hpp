// PredSim's per-muscle and per-coordinate tables of the gait models (reference_data/gait/predsim/,
// its README names source, licence and columns), read as rows of column -> text (one header row,
// no quoting in these files). A missing or empty file is a test failure, not a skip.
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace footbench::test {

inline std::string predsim_csv_path(const std::string& name) {
  return std::string(FOOTBENCH_SOURCE_DIR) + "/reference_data/gait/predsim/" + name;
}

inline std::vector<std::map<std::string, std::string>> read_predsim_csv(const std::string& name) {
  std::ifstream in(predsim_csv_path(name));
  EXPECT_TRUE(in.good()) << "cannot open " << predsim_csv_path(name);
  std::vector<std::map<std::string, std::string>> rows;
  std::string line;
  auto split = [](const std::string& l) {
    std::vector<std::string> out;
    std::stringstream s(l);
    for (std::string cell; std::getline(s, cell, ',');) out.push_back(cell);
    return out;
  };
  if (!std::getline(in, line)) {
    ADD_FAILURE() << "empty table " << predsim_csv_path(name);
    return rows;
  }
  const std::vector<std::string> header = split(line);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const std::vector<std::string> cells = split(line);
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

}  // namespace footbench::test
