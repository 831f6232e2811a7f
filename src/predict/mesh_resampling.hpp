// A half cycle's trajectories carried to another mesh: a solution at one mesh as the guess of the
// same problem at another (e.g. 25 intervals solved first, then 50; or the 50-interval solution
// for the 100-interval problem). Depends on predict/gait_problem.hpp (GaitTrajectories) and
// ocp/radau.hpp only.
#pragma once

#include "predict/gait_problem.hpp"

namespace footbench {

// The trajectories on N intervals of the same half cycle (the same t_f), read off the given
// solution's collocation polynomials at the new mesh and collocation times:
//   * states (q, qdot, a, F~_T, arm activations): the degree-3 polynomial of the old interval,
//     through its mesh point and its three collocation points (Radau IIA, Hairer & Wanner 1996), so
//     a state keeps its values where the two meshes share a time, and the last mesh point is the
//     old one;
//   * controls at the collocation points (qddot, dF~_T): the degree-2 polynomial through the old
//     interval's three;
//   * controls per interval (v_A, arm excitations): those of the old interval holding the new
//     interval's midpoint.
// Throws std::invalid_argument for N < 1 or a solution without intervals.
GaitTrajectories resample_mesh(const GaitTrajectories& solution, int N);

}  // namespace footbench
