// Coordinate moment from a tabulated moment-angle curve: tau = M_table(q) [N m], q [rad], monotone
// cubic Hermite (PCHIP, laws/monotone_table.hpp). This is how a lumped passive moment such as the
// midtarsal ligament moment M_lig(q_mtj) of D'Hondt et al. 2024, lumped midtarsal moment
// (3dpredictsim f_getMtjLigamentMoment_exp5*, sampled on 500 points over [-30, 30] deg) is
// represented.
// No monotonicity is required of the moment. Defaults: extrapolation "linear" on both sides (the
// 3dpredictsim CasADi bspline extrapolates; how exactly was not checked, D'Hondt et al. 2024,
// lumped midtarsal moment).
// Built from vectors (e.g. by sampling the D'Hondt et al. 2024 midtarsal ligaments ligaments) or,
// through the registry, from a CSV file named by the text parameter `table` (header
// angle_rad,moment_Nm).
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "laws/tabulated_law.hpp"

namespace footbench {

struct TabulatedCoordinateMoment {
  static constexpr const char* kName = "TabulatedCoordinateMoment";
  static constexpr const char* kSummary = "tabulated moment-angle curve (PCHIP)";
  static constexpr std::array<ParamSpec, 0> kParams{};
  static constexpr TextParamSpec kTextParams[] = {
      {"table", nullptr, kTableMeaning},
      {"extrapolation_below", "linear", kBelowMeaning},
      {"extrapolation_above", "linear", kAboveMeaning},
  };
  static constexpr LawTableKind kTableKind = LawTableKind::kMomentAngle;

  std::shared_ptr<const MonotoneCubicTable> curve;  // moment [N m] vs angle [rad]

  TabulatedCoordinateMoment(std::vector<double> angle_rad, std::vector<double> moment_nm,
                            Extrapolation below = Extrapolation::kLinear,
                            Extrapolation above = Extrapolation::kLinear,
                            std::string source = "<moment-angle table>")
      : curve(make_law_curve(LawTable{std::move(source), {}, std::move(angle_rad), std::move(moment_nm), {}},
                             kTableKind, below, above)) {}

  explicit TabulatedCoordinateMoment(std::shared_ptr<const MonotoneCubicTable> c) : curve(std::move(c)) {}

  static TabulatedCoordinateMoment make(const ParamValues& /*p*/, const TextValues& text,
                                        const std::string& file, const std::string& key) {
    return TabulatedCoordinateMoment(load_law_curve(text, kTableKind, file, key));
  }

  // Moment [N m] at coordinate value q [rad].
  template <typename T>
  T moment(const T& q) const {
    return (*curve)(q);
  }
};

}  // namespace footbench
