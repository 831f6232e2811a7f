// An NLP iterate on disk, e.g. written every so many iterations from the solver's hook during a
// long solve, and read back as a warm start or to resume the solve. Text, one value a line in the
// shortest form that reads back to the same double:
//   # footbench NLP iterate
//   # <free comment lines>
//   n = <count>
//   <x_0>
//   ...
// and, for a solve that can be resumed where it stopped (IPOPT's state at that iteration, in the
// problem's unscaled terms), after x:
//   mu = <barrier parameter>
//   z_lower = <n>      then n values: the multipliers of the variables' lower bounds
//   z_upper = <n>      then n values: of the upper bounds
//   lambda = <m>       then m values: of the constraints
//   objective_scaling = <IPOPT's factor on the objective>
//   constraint_scaling = <m>   then m values: IPOPT's factors on the constraint rows
// All or none. The file is replaced atomically (written next to it, then renamed), so an
// interrupted write leaves the previous iterate intact.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace footbench::ocp {

// IPOPT's state beyond x at an iteration (ocp/ipopt_solver.hpp IpoptOptions::resume_from).
struct SolverState {
  double mu = 0;                             // barrier parameter (IPOPT's scaled problem)
  std::vector<double> z_lower, z_upper;      // n each, >= 0
  std::vector<double> lambda;                // m
  // IPOPT's scaling of the problem (gradient-based: computed at the solve's starting point), so
  // that the resumed solve works on the same scaled problem, with the same mu and tolerances.
  double objective_scaling = 1;              // > 0
  std::vector<double> constraint_scaling;    // m, > 0
};

struct NlpIterate {
  std::vector<double> x;
  bool has_state = false;  // the multipliers and mu below are given
  SolverState state;
};

// Throws std::runtime_error naming the file if it cannot be written.
void write_iterate(const std::filesystem::path& path, const NlpIterate& iterate,
                   const std::string& comment = "");
void write_iterate(const std::filesystem::path& path, std::span<const double> x,
                   const std::string& comment = "");

// Throws InputError (io/input_error.hpp) naming the file, the line and the value for a missing
// header, a count other than expected_size (if >= 0) or expected_constraints (for lambda, if
// >= 0), a missing, extra or non-finite value, an incomplete state (not all of mu, z_lower,
// z_upper, lambda and the scaling), a negative bound multiplier, a mu or scaling factor that is not
// positive.
NlpIterate read_iterate_file(const std::filesystem::path& path, int expected_size = -1,
                             int expected_constraints = -1);
// For an iterate read without its problem's constraint count (read_iterate_file with
// expected_constraints < 0): throws the InputError read_iterate_file would have thrown if it holds
// a solver state whose lambda has another count than `constraints`.
void check_constraint_count(const NlpIterate& iterate, const std::filesystem::path& path, int constraints);
// x only (any state in the file is read and checked, then dropped).
std::vector<double> read_iterate(const std::filesystem::path& path, int expected_size = -1);

}  // namespace footbench::ocp
