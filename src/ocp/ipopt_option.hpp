// An IPOPT option's value as footbench carries it (a study's `ipopt` table, --ipopt NAME=VALUE,
// IpoptOptions::extra): a string, an integer or a number. The solve passes it in the type IPOPT
// registered the option with (ocp/ipopt_solver.hpp: an integer for a Number option is that
// number; a number for an Integer option must be integral).
#pragma once

#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace footbench::ocp {

using IpoptOptionValue = std::variant<std::string, int, double>;
// Options by name, applied in order (a later one with the same name wins).
using IpoptOptionList = std::vector<std::pair<std::string, IpoptOptionValue>>;

}  // namespace footbench::ocp
