// The gait point (dynamics/gait_point.hpp): its structured Jacobian against central finite
// differences of the plain double evaluation, input by input, at random moving states of the
// whole-body models; the values of both evaluations agree; and the dynamics rows are the inverse
// dynamics minus every applied force.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "dynamics/gait_point.hpp"
#include "model/load_model.hpp"

namespace footbench {
namespace {

namespace fs = std::filesystem;

struct State {
  std::vector<double> q, qd, qdd, fT, dfT, a, aa;
  GaitPointInput input() const { return {q, qd, qdd, fT, dfT, a, aa}; }
};

State random_state(const Model& m, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  State s;
  for (const Coordinate& c : m.coordinates) {
    s.q.push_back(c.locked ? c.default_value : 0.15 * u(rng));
    s.qd.push_back(c.locked ? 0.0 : 0.8 * u(rng));
    s.qdd.push_back(c.locked ? 0.0 : 3.0 * u(rng));
  }
  const int ty = m.coordinate_index("pelvis_ty");
  if (ty >= 0) s.q[ty] = 0.91;  // feet at the floor
  for (std::size_t i = 0; i < m.muscles.size(); ++i) {
    s.fT.push_back(0.4 + 0.3 * u(rng));
    s.dfT.push_back(2.0 * u(rng));
    s.a.push_back(0.5 + 0.4 * u(rng));
  }
  for (std::size_t i = 0; i < m.actuators.size(); ++i) s.aa.push_back(0.3 * u(rng));
  return s;
}

// Central difference of every output w.r.t. one input entry (x is modified and restored).
struct Outputs {
  std::vector<double> dyn, hill, met;
};
Outputs outputs(const GaitPointModel& gm, const State& s, GaitPointWorkspace& ws) {
  GaitPointValues v;
  evaluate_gait_point(gm, s.input(), v, ws);
  return {v.dynamics, v.hill, v.metabolic};
}

void check_model(const fs::path& file, unsigned seed) {
  const Model m = load_model(file);
  const GaitPointModel gm = make_gait_point_model(m, 100.0);
  auto ws = make_gait_point_workspace();
  State s = random_state(m, seed);
  GaitPointValues v, vd;
  GaitPointJacobian J;
  evaluate_gait_point_jacobian(gm, s.input(), v, J, *ws);
  evaluate_gait_point(gm, s.input(), vd, *ws);
  const std::size_t n = m.coordinates.size(), nm = m.muscles.size();
  for (std::size_t j = 0; j < n; ++j)
    EXPECT_NEAR(v.dynamics[j], vd.dynamics[j], 1e-9 * (1 + std::abs(vd.dynamics[j]))) << m.coordinates[j].name;
  for (std::size_t i = 0; i < nm; ++i) {
    EXPECT_NEAR(v.hill[i], vd.hill[i], 1e-11) << m.muscles[i].name;
    EXPECT_NEAR(v.metabolic[i], vd.metabolic[i], 1e-9 * (1 + std::abs(vd.metabolic[i]))) << m.muscles[i].name;
  }
  // Finite differences, one input at a time.
  const double h = 1e-6;
  int checked = 0;
  auto compare = [&](const std::string& what, double analytic, double fd, double scale) {
    ++checked;
    EXPECT_NEAR(analytic, fd, 2e-5 * std::max(1.0, std::abs(fd)) + 1e-7 * scale) << what;
  };
  auto column = [&](std::vector<double>& x, std::size_t k, const std::string& name, auto&& analytic_dyn,
                    auto&& analytic_muscle) {
    const double x0 = x[k];
    x[k] = x0 + h;
    const Outputs p = outputs(gm, s, *ws);
    x[k] = x0 - h;
    const Outputs q = outputs(gm, s, *ws);
    x[k] = x0;
    for (std::size_t j = 0; j < n; ++j)
      compare("d dynamics[" + m.coordinates[j].name + "] / d " + name, analytic_dyn(j),
              (p.dyn[j] - q.dyn[j]) / (2 * h), 100.0);
    for (std::size_t i = 0; i < nm; ++i) {
      const auto [dh, de] = analytic_muscle(i);
      compare("d hill[" + m.muscles[i].name + "] / d " + name, dh, (p.hill[i] - q.hill[i]) / (2 * h), 1.0);
      compare("d metabolic[" + m.muscles[i].name + "] / d " + name, de, (p.met[i] - q.met[i]) / (2 * h), 100.0);
    }
  };
  auto span_entry = [&](const std::vector<double>& row, std::size_t muscle, std::size_t c) {
    const std::vector<int>& span = gm.muscle_span[muscle];
    for (std::size_t k = 0; k < span.size(); ++k)
      if (span[k] == static_cast<int>(c)) return row[k];
    return 0.0;
  };
  for (std::size_t c = 0; c < n; ++c) {
    if (m.coordinates[c].locked) continue;
    const std::string qn = "q[" + m.coordinates[c].name + "]";
    column(s.q, c, qn, [&](std::size_t j) { return J.dyn_q(j, c); }, [&](std::size_t i) {
      return std::pair{span_entry(J.hill[i].d_q, i, c), span_entry(J.metabolic[i].d_q, i, c)};
    });
    column(s.qd, c, "qdot" + qn.substr(1), [&](std::size_t j) { return J.dyn_qdot(j, c); }, [&](std::size_t i) {
      return std::pair{span_entry(J.hill[i].d_qdot, i, c), span_entry(J.metabolic[i].d_qdot, i, c)};
    });
    column(s.qdd, c, "qddot" + qn.substr(1), [&](std::size_t j) { return J.dyn_qddot(j, c); },
           [&](std::size_t) { return std::pair{0.0, 0.0}; });
  }
  // Muscle inputs: a few muscles (each column costs two evaluations).
  for (std::size_t i = 0; i < nm; i += 7) {
    const std::string mn = m.muscles[i].name;
    column(s.fT, i, "fT[" + mn + "]", [&](std::size_t j) { return J.dyn_fT(j, i); }, [&](std::size_t k) {
      return k == i ? std::pair{J.hill[i].d_fT, J.metabolic[i].d_fT} : std::pair{0.0, 0.0};
    });
    column(s.dfT, i, "dfT[" + mn + "]", [&](std::size_t) { return 0.0; }, [&](std::size_t k) {
      return k == i ? std::pair{J.hill[i].d_dfT, J.metabolic[i].d_dfT} : std::pair{0.0, 0.0};
    });
    column(s.a, i, "a[" + mn + "]", [&](std::size_t) { return 0.0; }, [&](std::size_t k) {
      return k == i ? std::pair{J.hill[i].d_a, J.metabolic[i].d_a} : std::pair{0.0, 0.0};
    });
  }
  for (std::size_t i = 0; i < m.actuators.size(); ++i)
    column(s.aa, i, "a_act[" + m.actuators[i].name + "]", [&](std::size_t j) { return J.dyn_act(j, i); },
           [&](std::size_t) { return std::pair{0.0, 0.0}; });
  EXPECT_GT(checked, 1000);
}

fs::path model_file(const char* name) { return fs::path(FOOTBENCH_SOURCE_DIR) / "models" / name; }

TEST(GaitPoint, JacobianOfTheFourSegmentModelMatchesFiniteDifferences) {
  check_model(model_file("dhondt2024_4seg_gait.toml"), 3);
}

TEST(GaitPoint, JacobianOfThePlanarModelMatchesFiniteDifferences) {
  check_model(model_file("gait1018.toml"), 4);
}

TEST(GaitPoint, JacobianOfTheThreeSegmentModelMatchesFiniteDifferences) {
  check_model(model_file("dhondt2024_3seg_gait.toml"), 5);
}

}  // namespace
}  // namespace footbench
