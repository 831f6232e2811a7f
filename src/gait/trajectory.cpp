#include "gait/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "io/input_error.hpp"
#include "io/storage.hpp"
#include "signal/butterworth.hpp"
#include "signal/cubic_spline.hpp"

namespace footbench {
namespace {

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// Does coordinate column x close one cycle (see the header)?
// The value one sample past the end, by the quadratic through the last three samples (error
// O(dt^3); a linear extrapolation is off by the curvature, a x (w dt)^2, which biased the ramp).
double next_after_end(const Eigen::VectorXd& x) {
  const Eigen::Index n = x.size();
  return 3 * x[n - 1] - 3 * x[n - 2] + x[n - 3];
}

// The rate r of the ramp r t that a cycle's samples x_0..x_{m-1} carry on top of a periodic
// motion (drift of measured data, the forward translation): the samples continue past the end as
// x_k + r T. r makes the six samples across the seam, x_{m-3}, x_{m-2}, x_{m-1}, x_0 + rT,
// x_1 + rT, x_2 + rT, a quartic: their fifth difference (1, -5, 10, -10, 5, -1) vanishes, so a
// periodic motion gets r = O(dt^5) and the periodic part no seam (an extrapolation of the end
// alone leaves a jump of O(dt^3), which the second derivative sees divided by dt^2).
double seam_ramp_rate(const Eigen::VectorXd& x, double period) {
  const Eigen::Index m = x.size();
  const double d = -x[m - 3] + 5 * x[m - 2] - 10 * x[m - 1] + 10 * x[0] - 5 * x[1] + x[2];
  // d + r T (10 - 5 + 1) = 0.
  return -d / (6 * period);
}

// Whether the samples are one cycle: the end continues into the start in value and in slope.
// `duplicate_end`: the last sample repeats the first (a cycle from 0 to 100 %), else it is the
// one before it (0 to 100 % - dt). The value may miss by a few steps (measured cycles drift;
// the miss is taken out as a ramp); the slope must agree to a step, which a half cycle of a
// symmetric motion (same value, reversed slope) does not.
bool closes(const Eigen::VectorXd& x, bool duplicate_end) {
  const Eigen::Index n = x.size();
  double largest_step = 0;
  for (Eigen::Index i = 0; i + 1 < n; ++i) largest_step = std::max(largest_step, std::abs(x[i + 1] - x[i]));
  const double value_gap = duplicate_end ? std::abs(x[n - 1] - x[0]) : std::abs(next_after_end(x) - x[0]);
  const double slope_gap = std::abs((x[n - 1] - x[n - 2]) - (x[1] - x[0]));
  return value_gap <= 5 * largest_step + 1e-12 && slope_gap <= largest_step + 1e-12;
}

// Whether the last sample repeats the first, by majority over the coordinates (the forward one
// excluded): nearer the first sample itself than one step past it.
bool ends_on_the_first_sample(const Eigen::MatrixXd& q, const Model& model, const std::string& forward) {
  int votes = 0, voters = 0;
  const Eigen::Index n = q.rows();
  for (Eigen::Index c = 0; c < q.cols(); ++c) {
    if (model.coordinates[static_cast<std::size_t>(c)].name == forward) continue;
    const Eigen::VectorXd x = q.col(c);
    const double closed = std::abs(x[n - 1] - x[0]), open = std::abs(next_after_end(x) - x[0]);
    if (closed == open) continue;  // e.g. a constant
    ++voters;
    votes += closed < open;
  }
  return voters > 0 && 2 * votes > voters;
}

}  // namespace

CoordinateTrajectory read_coordinate_trajectory(const std::filesystem::path& file, const Model& model,
                                                const TrajectoryOptions& options) {
  const StorageTable table = read_storage(file, file.string());
  CoordinateTrajectory t;
  t.file = file.string();
  const Eigen::Index n = table.rows();
  if (n < 8)
    throw InputError(t.file, "rows", std::to_string(n),
                     "a trajectory needs at least 8 samples to be filtered and differentiated");
  t.time = table.time();
  const bool degrees = table.in_degrees.value_or(false);
  if (!table.in_degrees)
    throw InputError(t.file, "inDegrees", "(missing)",
                     "say inDegrees=yes or inDegrees=no: rotations cannot be read without it");
  const std::size_t nc = model.coordinates.size();
  t.q.resize(n, static_cast<Eigen::Index>(nc));
  std::vector<std::string> missing;
  for (std::size_t c = 0; c < nc; ++c) {
    const Coordinate& co = model.coordinates[c];
    const auto col = table.find_column(co.name);
    if (!col) {
      if (co.locked || options.hold_missing_at_default) {
        t.q.col(static_cast<Eigen::Index>(c)).setConstant(co.default_value);
        if (!co.locked) t.held_at_default.push_back(co.name);
        continue;
      }
      missing.push_back(co.name);
      continue;
    }
    Eigen::VectorXd v = table.data.col(*col);
    if (degrees && !co.is_translation) v *= std::numbers::pi / 180.0;
    if (co.locked) v.setConstant(co.default_value);  // a lock holds the coordinate
    t.q.col(static_cast<Eigen::Index>(c)) = v;
  }
  if (!missing.empty())
    throw InputError(t.file, "columns", join(missing),
                     "no column for these coordinates of " + model.file +
                         " (lock them with --set 'coordinates[NAME].locked=true', or hold every "
                         "missing coordinate at its default with --missing default)");
  for (std::size_t k = 1; k < table.columns.size(); ++k)
    if (model.coordinate_index(table.columns[k]) < 0) t.unused_columns.push_back(table.columns[k]);
  return t;
}

void differentiate(CoordinateTrajectory& t, const Model& model, const TrajectoryOptions& options) {
  const Eigen::Index n = t.time.size(), nc = t.q.cols();
  const double dt = (t.time[n - 1] - t.time[0]) / static_cast<double>(n - 1);
  bool periodic = options.periodic == Periodicity::kYes;
  const bool duplicate_end = ends_on_the_first_sample(t.q, model, options.forward_coordinate);
  if (options.periodic == Periodicity::kAuto) {
    periodic = true;
    for (Eigen::Index c = 0; c < nc; ++c)
      if (model.coordinates[c].name != options.forward_coordinate &&
          model.coordinates[c].name != options.lateral_coordinate && !closes(t.q.col(c), duplicate_end))
        periodic = false;
  }
  t.periodic = periodic;
  t.qdot.resize(n, nc);
  t.qddot.resize(n, nc);
  std::ostringstream method;
  if (options.filter_cutoff_hz > 0)
    method << "2nd-order Butterworth low-pass at " << options.filter_cutoff_hz
           << " Hz forward and backward, then ";
  if (periodic) {
    // m samples of one cycle (the last one dropped when it repeats the first), period m dt.
    const Eigen::Index m = duplicate_end ? n - 1 : n;
    t.period_s = dt * static_cast<double>(m);
    // Knots: the m samples and the cycle's end at t_0 + T with the first value (after the ramp
    // is taken out).
    Eigen::VectorXd knots(m + 1);
    knots.head(m) = t.time.head(m);
    knots[m] = t.time[0] + t.period_s;
    Eigen::MatrixXd periodic_part(m + 1, nc);
    Eigen::VectorXd ramp_rate(nc);
    for (Eigen::Index c = 0; c < nc; ++c) {
      const Eigen::VectorXd x = t.q.col(c).head(m);
      ramp_rate[c] = seam_ramp_rate(x, t.period_s);
      for (Eigen::Index i = 0; i < m; ++i) periodic_part(i, c) = x[i] - ramp_rate[c] * (t.time[i] - t.time[0]);
      periodic_part(m, c) = periodic_part(0, c);
    }
    if (options.filter_cutoff_hz > 0)
      periodic_part = signal::lowpass_zero_phase_periodic(knots, periodic_part, options.filter_cutoff_hz);
    for (Eigen::Index c = 0; c < nc; ++c) {
      const signal::CubicSpline s(knots, periodic_part.col(c), signal::SplineEnds::kPeriodic);
      for (Eigen::Index i = 0; i < n; ++i) {
        const auto v = s.evaluate(t.time[i]);
        t.q(i, c) = v.value + ramp_rate[c] * (t.time[i] - t.time[0]);
        t.qdot(i, c) = v.first_derivative + ramp_rate[c];
        t.qddot(i, c) = v.second_derivative;
      }
    }
    method << "a periodic cubic spline over one cycle of " << t.period_s
           << " s (each coordinate's closure mismatch taken out as a linear ramp and its rate "
              "added back to the speed)";
  } else {
    Eigen::MatrixXd x = t.q;
    if (options.filter_cutoff_hz > 0) x = signal::lowpass_zero_phase(t.time, x, options.filter_cutoff_hz);
    for (Eigen::Index c = 0; c < nc; ++c) {
      const signal::CubicSpline s(t.time, x.col(c), signal::SplineEnds::kNotAKnot);
      for (Eigen::Index i = 0; i < n; ++i) {
        const auto v = s.evaluate(t.time[i]);
        t.q(i, c) = v.value;
        t.qdot(i, c) = v.first_derivative;
        t.qddot(i, c) = v.second_derivative;
      }
    }
    method << "a cubic spline with not-a-knot ends (not periodic: the trajectory does not close "
              "one cycle)";
  }
  // A locked coordinate does not move.
  for (Eigen::Index c = 0; c < nc; ++c)
    if (model.coordinates[c].locked) {
      t.q.col(c).setConstant(model.coordinates[c].default_value);
      t.qdot.col(c).setZero();
      t.qddot.col(c).setZero();
    }
  t.method = method.str();
}

}  // namespace footbench
