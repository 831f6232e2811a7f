// The CSV tables of ../shared/gait (test fixtures: per-muscle and per-coordinate data of spec
// gait.md), read as rows of column -> text (one header row, no quoting in these files).
#pragma once

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace footbench::test {

inline std::vector<std::map<std::string, std::string>> read_shared_gait_csv(const std::string& name) {
  std::ifstream in(std::string(FOOTBENCH_SHARED_DIR) + "/gait/" + name);
  std::vector<std::map<std::string, std::string>> rows;
  std::string line;
  auto split = [](const std::string& l) {
    std::vector<std::string> out;
    std::stringstream s(l);
    for (std::string cell; std::getline(s, cell, ',');) out.push_back(cell);
    return out;
  };
  if (!std::getline(in, line)) return rows;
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
