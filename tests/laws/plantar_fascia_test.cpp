// Plantar fascia laws (laws/plantar_fascia_*.hpp, path_force_none.hpp) against spec
// docs/laws.md, hand-computed values, and Jet derivatives.
#include <gtest/gtest.h>

#include "laws/registry.hpp"
#include "law_test_util.hpp"

namespace footbench {
namespace {

using test::expect_derivative_matches_fd;

constexpr double kSlack = 0.146;  // m, PF slack length (D'Hondt et al. 2024 plantar fascia)
constexpr double kArea = 70e-6;   // m^2, A0 = 70 mm^2

PathForceLaw law(const std::string& name) { return make_path_force_law(name, {}, "t", "pf"); }

double force_at_strain(const PathForceLaw& l, double strain, double area = kArea) {
  return path_force(l, kSlack * (1.0 + strain), kSlack, area);
}

// docs/laws.md reference table, A0 = 70 mm^2, l_s = 0.146 m. Tolerance: half a unit of the last
// printed digit (0.005 N for two decimals, 0.05 N for "490.0"). One entry differs from the reference table:
// linear at 0.5 % is 121.5945 N (E A0 strain S = 24500 N * 0.005 * 0.99261), which rounds to
// 121.59; the table prints 121.60 (rounded twice, via 121.595). We test 121.59.
TEST(PlantarFascia, ForcesMatchSpecTableNataliGefenSongLinear) {
  struct Row {
    double strain;
    const char* natali;
    const char* gefen;
    const char* song;
    const char* linear;
  };
  const Row rows[] = {
      {0.0025, "35.91", "4.31", "0.66", "47.61"},     {0.005, "106.81", "15.89", "2.66", "121.59"},
      {0.01, "231.22", "40.43", "10.66", "245.00"},   {0.02, "516.87", "99.19", "42.63", "490.0"},
      {0.03, "871.78", "168.47", "95.92", "735.0"},   {0.04, "1315.09", "243.44", "170.53", "980.0"},
      {0.05, "1871.30", "321.49", "266.45", "1225.0"},
  };
  const PathForceLaw natali = law("PlantarFasciaNatali2010"), gefen = law("PlantarFasciaGefen2002"),
                     song = law("PlantarFasciaSong2011"), linear = law("PlantarFasciaLinear");
  for (const Row& r : rows) {
    const std::string at = "strain " + std::to_string(r.strain);
    EXPECT_MATCHES_PRINTED(force_at_strain(natali, r.strain), r.natali, "Natali " + at);
    EXPECT_MATCHES_PRINTED(force_at_strain(gefen, r.strain), r.gefen, "Gefen " + at);
    EXPECT_MATCHES_PRINTED(force_at_strain(song, r.strain), r.song, "Song " + at);
    EXPECT_MATCHES_PRINTED(force_at_strain(linear, r.strain), r.linear, "linear " + at);
  }
}

// docs/laws.md: Natali at 3 % strain with A0 = 24 / 70 / 140 / 210 mm^2 (printed to 0.1 N). The
// the table's 2615.4 is 3 x the rounded 871.8; the force is 3 x 871.782 = 2615.347 -> we test 2615.3.
TEST(PlantarFascia, NataliAtThreePercentScalesWithCrossSection) {
  const PathForceLaw natali = law("PlantarFasciaNatali2010");
  const std::pair<double, const char*> cases[] = {
      {24e-6, "298.9"}, {70e-6, "871.8"}, {140e-6, "1743.6"}, {210e-6, "2615.3"}};
  for (const auto& [area, printed] : cases)
    EXPECT_MATCHES_PRINTED(force_at_strain(natali, 0.03, area), printed,
                           "area " + std::to_string(area));
}

// Gefen fascia polynomial at slack: the printed coefficients sum to 0.1 MPa, cancelled by the
// -0.100 MPa offset; Horner error ~1e-3 Pa times 70 mm^2 times the step (0.12) -> |F| << 1e-6 N.
TEST(PlantarFascia, GefenPolynomialIsZeroAtSlackLength) {
  const PathForceLaw gefen = law("PlantarFasciaGefen2002");
  EXPECT_NEAR(path_force(gefen, kSlack, kSlack, kArea), 0.0, 1e-6);
  const auto& g = std::get<PlantarFasciaGefen2002>(gefen);
  EXPECT_NEAR(g.stress(1.0), 0.0, 1e-2);  // Pa
}

// Laws on A0 scale linearly with area; Song, Ker and None ignore the area argument.
TEST(PlantarFascia, AreaDependenceIsAsDocumented) {
  for (const char* name : {"PlantarFasciaNatali2010", "PlantarFasciaGefen2002", "PlantarFasciaLinear",
                           "PlantarFasciaTanh", "PlantarFasciaCheng2008"}) {
    const PathForceLaw l = law(name);
    EXPECT_NEAR(force_at_strain(l, 0.02, 210e-6), 3.0 * force_at_strain(l, 0.02, 70e-6),
                1e-12 * force_at_strain(l, 0.02, 210e-6))
        << name;
  }
  for (const char* name : {"PlantarFasciaSong2011", "PlantarFasciaKer1987", "PathForceNone"}) {
    const PathForceLaw l = law(name);
    EXPECT_EQ(force_at_strain(l, 0.02, 24e-6), force_at_strain(l, 0.02, 210e-6)) << name;
  }
}

// Hand values (independent evaluation of the docs/laws.md equations: Cheng by a numerical
// derivative of W, Ker as a power sum), printed to 4 significant digits -> half-unit tolerance.
TEST(PlantarFascia, TanhChengKerMatchHandValues) {
  struct Row {
    double strain;
    const char* tanh_law;
    const char* cheng;
    const char* ker;
  };
  const Row rows[] = {
      {0.0025, "1.244", "59.88", "0.9342"},
      {0.01, "58.41", "274.6", "9.013"},
      {0.03, "491.2", "744.2", "38.04"},
      {0.05, "980.0", "1123.5", "61.79"},
  };
  const PathForceLaw t = law("PlantarFasciaTanh"), c = law("PlantarFasciaCheng2008"),
                     k = law("PlantarFasciaKer1987");
  for (const Row& r : rows) {
    const std::string at = "strain " + std::to_string(r.strain);
    EXPECT_MATCHES_PRINTED(force_at_strain(t, r.strain), r.tanh_law, "tanh " + at);
    EXPECT_MATCHES_PRINTED(force_at_strain(c, r.strain), r.cheng, "Cheng " + at);
    EXPECT_MATCHES_PRINTED(force_at_strain(k, r.strain), r.ker, "Ker " + at);
  }
}

// Tanh toe-in far above dl0 = l_s/100: F -> k (dl - dl0), here at 20 % strain (tanh(20) = 1).
TEST(PlantarFascia, TanhLawBecomesLinearWithOffsetAboveToeIn) {
  const double k = 350e6 * kArea / kSlack, dl = 0.2 * kSlack;
  EXPECT_NEAR(force_at_strain(law("PlantarFasciaTanh"), 0.2), k * (dl - kSlack / 100.0), 1e-12 * k * dl);
}

// The analytic engineering stress of Cheng 2008 is dW/dlambda of its strain energy (Jet of W).
TEST(PlantarFascia, ChengStressIsEnergyDerivative) {
  const auto c = std::get<PlantarFasciaCheng2008>(law("PlantarFasciaCheng2008"));
  for (double lambda : {0.9, 1.0, 1.003, 1.02, 1.1}) {
    const double dw = test::jet_derivative([&](auto x) { return c.energy(x); }, lambda);
    EXPECT_NEAR(c.stress(lambda), dw, 1e-9 * std::max(1.0, std::abs(dw))) << lambda;
  }
  EXPECT_EQ(c.stress(1.0), 0.0);
}

TEST(PlantarFascia, ReleasedFasciaCarriesNoForce) {
  const PathForceLaw none = law("PathForceNone");
  for (double s : {-0.1, 0.0, 0.05}) EXPECT_EQ(force_at_strain(none, s), 0.0);
  EXPECT_EQ(test::jet_derivative([&](auto l) { return path_force(none, l, kSlack, kArea); }, 0.15), 0.0);
}

// dF/dl by Jet vs central differences at strains below slack, around every tanh step (centred
// near dl = o/g: 0.27 mm Natali, 0.33 mm Gefen, 0.1 mm Song/Ker, 0.24 mm linear, 0.2 mm Cheng,
// 0 tanh) and well above. Step 1e-8 m: the steepest scale is 1/g = 1e-4 m, so truncation
// (h/1e-4)^2 ~ 1e-8 relative; round-off 1e-16 * 2000 N / 1e-8 m = 2e-5 N/m against slopes of
// 1e2..1e5 N/m where the force is not negligible. rtol 1e-6, atol 1e-4 N/m (below slack the
// slopes are ~1e-6 N/m and only the absolute bound applies).
TEST(PlantarFascia, JetDerivativesMatchFiniteDifferencesInEveryRegion) {
  const double strains[] = {-0.02, -0.002, -0.0005, 0.0, 0.0003, 0.0007, 0.0016,
                            0.0019, 0.0023,  0.005,  0.02, 0.05};
  for (const std::string& name : path_force_law_names()) {
    if (name.rfind("Tabulated", 0) == 0 || name.rfind("Ligament", 0) == 0) continue;
    const PathForceLaw l = law(name);
    auto f = [&](auto length) { return path_force(l, length, kSlack, kArea); };
    for (double s : strains)
      expect_derivative_matches_fd(f, kSlack * (1.0 + s), 1e-8, 1e-6, 1e-4,
                                   name + " strain " + std::to_string(s));
  }
}

}  // namespace
}  // namespace footbench
