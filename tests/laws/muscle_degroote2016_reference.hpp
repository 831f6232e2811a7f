// D'Hondt et al. 2024 model parameters and De Groote et al. 2016, static solution reference values
// of the 13 foot muscles, shared by the static (muscle_degroote2016_test.cpp) and dynamic
// (muscle_degroote2016_dynamics_test.cpp) muscle tests.
#pragma once

#include <gtest/gtest.h>

#include <cmath>

#include "law_test_util.hpp"
#include "laws/muscle_degroote2016.hpp"

namespace footbench::test {

struct MuscleRow {
  const char* name;
  double fmax, l_opt, l_ts, alpha0, kT;  // D'Hondt et al. 2024 model
  double l_mt;                            // m, De Groote et al. 2016, static solution (5 decimals)
  const char* f_a0;                       // N at a = 0
  const char* f_a1;                       // N at a = 0.01
  const char* lm_a1;                      // lM~ at a = 0.01
};

// D'Hondt et al. 2024 model parameters and De Groote et al. 2016, static solution reference pose
// values.
inline const MuscleRow kRows[] = {
    {"med_gas", 1870, 0.057094579516889093, 0.37111476685977907, 0.29670597, 17.5, 0.40819, "7.56", "17.82", "0.681"},
    {"lat_gas", 820, 0.060872633872223796, 0.36143126361632877, 0.13962634, 17.5, 0.40528, "4.13", "9.39", "0.700"},
    {"soleus", 4259, 0.047795690079289015, 0.23897845039644508, 0.43633231, 17.5, 0.27855, "69.32", "100.69", "0.892"},
    {"tib_post", 1588, 0.03007614982125675, 0.30076149821256748, 0.20943951, 35, 0.33509, "99.02", "110.17", "1.078"},
    {"flex_dig", 310, 0.032528894336432572, 0.3826928745462656, 0.12217305, 35, 0.41553, "8.81", "11.29", "0.955"},
    {"flex_hal", 322, 0.040939342380689712, 0.36178953731772306, 0.17453293, 35, 0.40031, "6.92", "9.60", "0.917"},
    {"tib_ant", 905, 0.094345736880558417, 0.21468468698331153, 0.08726646, 35, 0.29246, "9.97", "17.57", "0.821"},
    {"per_brev", 435, 0.054843010022573954, 0.17659449227268811, 0.08726646, 35, 0.23122, "14.14", "18.18", "0.981"},
    {"per_long", 943, 0.049481366757543062, 0.3483892149255583, 0.17453293, 35, 0.39970, "36.78", "44.71", "1.008"},
    {"per_tert", 180, 0.087921771231252943, 0.11129338130538348, 0.2268928, 35, 0.19833, "6.74", "8.44", "1.007"},
    {"ext_dig", 512, 0.097084679876892038, 0.32837465252478187, 0.13962634, 35, 0.42141, "13.51", "18.20", "0.951"},
    {"ext_hal", 162, 0.10509291329032745, 0.2887688157977466, 0.10471976, 35, 0.38877, "4.07", "5.57", "0.944"},
    {"FDB", 600, 0.023, 0.123, 0.3491, 35, 0.14612, "25.48", "30.45", "1.028"},
};

inline HillParameters params(const MuscleRow& r) {
  HillParameters p;
  p.max_isometric_force = r.fmax;
  p.optimal_fiber_length = r.l_opt;
  p.tendon_slack_length = r.l_ts;
  p.pennation_at_optimal = r.alpha0;
  p.max_contraction_velocity = 10.0 * r.l_opt;
  p.tendon_stiffness = r.kT;
  p.passive_shift = 0.9;
  return p;
}

// De Groote et al. 2016, static solution: F_T from a static Hill solution at the tabulated l_MT, at
// a = 0 and 0.01. solve_fT(p, l_mt, a) returns the normalised tendon force. The l_MT column is
// rounded to 5 decimals (+-5e-6 m), so the tolerance is |dF_T/dl_MT| * 5e-6 m + 0.005 N (the F_T
// rounding);
// dF_T/dl_MT is computed here by central differences of the solver (step 1e-6 m) and ranges from
// 250 N/m (ext_hal) to 16000 N/m (tib_post), i.e. 0.001 to 0.08 N.
template <typename Solve>
void expect_reference_tendon_forces(const Solve& solve_fT) {
  for (const MuscleRow& r : kRows) {
    const HillParameters p = params(r);
    for (double a : {0.0, 0.01}) {
      auto force = [&](double l_mt) { return solve_fT(p, l_mt, a) * p.max_isometric_force; };
      const double f = force(r.l_mt);
      const double dfdl = (force(r.l_mt + 1e-6) - force(r.l_mt - 1e-6)) / 2e-6;
      const char* printed = a == 0.0 ? r.f_a0 : r.f_a1;
      EXPECT_NEAR(f, printed_value(printed), std::abs(dfdl) * 5e-6 + 0.005)
          << r.name << " a = " << a << " (spec " << printed << " N, dF/dl_MT " << dfdl << " N/m)";
    }
  }
}

}  // namespace footbench::test
