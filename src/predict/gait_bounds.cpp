#include "predict/gait_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "io/input_error.hpp"
#include "io/toml_reader.hpp"
#include "multibody/kinematics.hpp"

namespace footbench {
namespace {

struct DefaultBounds {
  double q[2], qdot[2], qddot[2];
};

std::map<std::string, DefaultBounds> read_default_bounds(const std::filesystem::path& path) {
  std::map<std::string, DefaultBounds> out;
  if (path.empty()) return out;
  const std::string file = path.string();
  const toml::table doc = parse_toml_file(path, file);
  const TableReader root(doc, file, "", {"format", "source", "coordinates"});
  if (root.get_string("format") != "footbench-coordinate-bounds-1")
    root.fail("format", "must be \"footbench-coordinate-bounds-1\"");
  for (const TableEntry& e : root.get_table_array("coordinates")) {
    const TableReader r(*e.table, file, e.path, {"name", "unit", "q", "qdot", "qddot", "source"});
    const std::string name = r.get_string("name");
    DefaultBounds b{};
    const char* keys[3] = {"q", "qdot", "qddot"};
    double* dst[3] = {b.q, b.qdot, b.qddot};
    for (int k = 0; k < 3; ++k) {
      const std::vector<double> v = r.get_floats(keys[k], 2);
      if (!(v[0] <= v[1])) r.fail(keys[k], "lower bound must not exceed the upper bound");
      dst[k][0] = v[0];
      dst[k][1] = v[1];
    }
    if (out.count(name)) r.fail("name", "coordinate listed twice");
    out[name] = b;
  }
  return out;
}

}  // namespace

double pelvis_height_rule(const Model& m) {
  std::vector<double> q(m.coordinates.size());
  for (std::size_t c = 0; c < q.size(); ++c) q[c] = m.coordinates[c].default_value;
  Kinematics<double> kin;
  calc_kinematics(m, std::span<const double>(q), kin);
  const int pelvis = m.require_body("pelvis"), calcn = m.require_body("calcn_r");
  return kin.X_W[pelvis].p_W_B.y() - kin.X_W[calcn].p_W_B.y() + 0.025;
}

std::vector<OcpCoordinateBounds> coordinate_bounds(const Model& m, const CoordinateBoundRules& r) {
  const std::map<std::string, DefaultBounds> defaults = read_default_bounds(r.default_bounds_file);
  std::vector<OcpCoordinateBounds> out(m.coordinates.size());
  for (std::size_t c = 0; c < m.coordinates.size(); ++c) {
    const Coordinate& co = m.coordinates[c];
    OcpCoordinateBounds& b = out[c];
    const auto it = defaults.find(co.name);
    if (it != defaults.end()) {
      b.q_lo = it->second.q[0], b.q_hi = it->second.q[1];
      b.qdot_lo = it->second.qdot[0], b.qdot_hi = it->second.qdot[1];
      b.qddot_lo = it->second.qddot[0], b.qddot_hi = it->second.qddot[1];
      b.source = "csv";
    } else {
      const double w = co.range_max - co.range_min;
      b.q_lo = co.range_min, b.q_hi = co.range_max;
      b.qdot_lo = -r.qdot_range_factor * w, b.qdot_hi = r.qdot_range_factor * w;
      b.qddot_lo = -r.qddot_range_factor * w, b.qddot_hi = r.qddot_range_factor * w;
      b.source = "osim_range";
    }
    if (co.name == r.tilt_coordinate && r.pelvis_tilt_lower) {
      b.q_lo = *r.pelvis_tilt_lower;
      b.source += "+settings_lower";
    }
    if (co.name == r.vertical_coordinate) {
      if (r.pelvis_ty) b.q_lo = r.pelvis_ty->first, b.q_hi = r.pelvis_ty->second;
      const double h = r.pelvis_height_guess > 0 ? r.pelvis_height_guess : pelvis_height_rule(m);
      b.q_lo = r.pelvis_height_factors.first * h;
      b.q_hi = r.pelvis_height_factors.second * h;
      b.source = "IG_pelvis_y_rule";
    }
    if (co.name == r.forward_coordinate && r.half_cycle) {
      b.q_hi /= 2;
      b.source += "_upper_halved";
    }
    if (co.locked) {
      b.q_lo = b.q_hi = co.default_value;
      b.qdot_lo = b.qdot_hi = b.qddot_lo = b.qddot_hi = 0;
      b.source = "locked";
    }
    auto scale = [](double lo, double hi) {
      const double s = std::max(std::abs(lo), std::abs(hi));
      return s > 0 ? s : 1.0;
    };
    b.q_scale = scale(b.q_lo, b.q_hi);
    b.qdot_scale = scale(b.qdot_lo, b.qdot_hi);
    b.qddot_scale = scale(b.qddot_lo, b.qddot_hi);
  }
  return out;
}

}  // namespace footbench
