#include "gait/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "io/input_error.hpp"
#include "io/storage.hpp"
#include "signal/butterworth.hpp"
#include "signal/cubic_spline.hpp"
#include "signal/residual_analysis.hpp"

namespace footbench {
namespace {

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// The sampling of a cycle: even (every step within 1e-6 of the mean step: the formulas below
// are those of equal steps), or a pattern of steps that repeats every p samples (p <= 10, e.g.
// the mesh and collocation points of a Radau solution, p = 3), whose next step closes the cycle.
struct Sampling {
  Eigen::VectorXd time;
  bool even = true;
  double mean_step = 0;
  double closing_step = 0;  // from the last sample to the start of the next cycle
};

Sampling sampling_of(const Eigen::VectorXd& time) {
  Sampling s;
  s.time = time;
  const Eigen::Index n = time.size();
  s.mean_step = (time[n - 1] - time[0]) / static_cast<double>(n - 1);
  s.closing_step = s.mean_step;
  for (Eigen::Index i = 0; i + 1 < n; ++i)
    if (std::abs(time[i + 1] - time[i] - s.mean_step) > 1e-6 * s.mean_step) s.even = false;
  if (s.even) return s;
  auto step = [&](Eigen::Index i) { return time[i + 1] - time[i]; };
  for (Eigen::Index p = 2; p <= std::min<Eigen::Index>(10, (n - 1) / 2); ++p) {
    bool repeats = true;
    for (Eigen::Index i = 0; i + p + 1 < n && repeats; ++i)
      repeats = std::abs(step(i + p) - step(i)) <= 1e-6 * s.mean_step;
    if (repeats) {
      s.closing_step = step(n - 1 - p);
      break;
    }
  }
  return s;
}

// Does coordinate column x close one cycle (see the header)?
// The value one sample past the end (at the closing step), by the quadratic through the last
// three samples (error O(dt^3); a linear extrapolation is off by the curvature, a x (w dt)^2,
// which biased the ramp).
double next_after_end(const Eigen::VectorXd& x, const Sampling& s) {
  const Eigen::Index n = x.size();
  if (s.even) return 3 * x[n - 1] - 3 * x[n - 2] + x[n - 3];
  const double t0 = s.time[n - 3], t1 = s.time[n - 2], t2 = s.time[n - 1], t = t2 + s.closing_step;
  return x[n - 3] * (t - t1) * (t - t2) / ((t0 - t1) * (t0 - t2)) +
         x[n - 2] * (t - t0) * (t - t2) / ((t1 - t0) * (t1 - t2)) +
         x[n - 1] * (t - t0) * (t - t1) / ((t2 - t0) * (t2 - t1));
}

// The rate r of the ramp r t that a cycle's samples x_0..x_{m-1} carry on top of a periodic
// motion (drift of measured data, the forward translation): the samples continue past the end as
// x_k + r T. r makes the six samples across the seam, x_{m-3}, x_{m-2}, x_{m-1}, x_0 + rT,
// x_1 + rT, x_2 + rT, a quartic: their fifth divided difference vanishes (equal steps: the
// weights 1, -5, 10, -10, 5, -1), so a periodic motion gets r = O(dt^5) and the periodic part no
// seam (an extrapolation of the end alone leaves a jump of O(dt^3), which the second derivative
// sees divided by dt^2).
double seam_ramp_rate(const Eigen::VectorXd& x, double period, const Sampling& s) {
  const Eigen::Index m = x.size();
  if (s.even) {
    const double d = -x[m - 3] + 5 * x[m - 2] - 10 * x[m - 1] + 10 * x[0] - 5 * x[1] + x[2];
    // d + r T (10 - 5 + 1) = 0.
    return -d / (6 * period);
  }
  const double tau[6] = {s.time[m - 3], s.time[m - 2], s.time[m - 1],
                         s.time[0] + period, s.time[1] + period, s.time[2] + period};
  const double y[6] = {x[m - 3], x[m - 2], x[m - 1], x[0], x[1], x[2]};
  double sum = 0, first = 0;
  for (int k = 0; k < 6; ++k) {
    double w = 1;
    for (int j = 0; j < 6; ++j)
      if (j != k) w /= tau[k] - tau[j];
    sum += w * y[k];
    if (k >= 3) first += w;
  }
  return -sum / (period * first);
}

// Whether the samples are one cycle: the end continues into the start in value and in slope.
// `duplicate_end`: the last sample repeats the first (a cycle from 0 to 100 %), else it is the
// one before it (0 to 100 % - dt). The value may miss by a few steps (measured cycles drift;
// the miss is taken out as a ramp); the slope must agree to a step, which a half cycle of a
// symmetric motion (same value, reversed slope) does not.
bool closes(const Eigen::VectorXd& x, bool duplicate_end, const Sampling& s) {
  const Eigen::Index n = x.size();
  double largest_step = 0;
  for (Eigen::Index i = 0; i + 1 < n; ++i) largest_step = std::max(largest_step, std::abs(x[i + 1] - x[i]));
  const double value_gap = duplicate_end ? std::abs(x[n - 1] - x[0]) : std::abs(next_after_end(x, s) - x[0]);
  const double slope_gap =
      s.even ? std::abs((x[n - 1] - x[n - 2]) - (x[1] - x[0]))
             : s.mean_step * std::abs((x[n - 1] - x[n - 2]) / (s.time[n - 1] - s.time[n - 2]) -
                                      (x[1] - x[0]) / (s.time[1] - s.time[0]));
  return value_gap <= 5 * largest_step + 1e-12 && slope_gap <= largest_step + 1e-12;
}

// Whether the last sample repeats the first, by majority over the coordinates (the forward one
// excluded): nearer the first sample itself than one step past it.
bool ends_on_the_first_sample(const Eigen::MatrixXd& q, const Model& model, const std::string& forward,
                              const Sampling& s) {
  int votes = 0, voters = 0;
  const Eigen::Index n = q.rows();
  for (Eigen::Index c = 0; c < q.cols(); ++c) {
    if (model.coordinates[static_cast<std::size_t>(c)].name == forward) continue;
    const Eigen::VectorXd x = q.col(c);
    const double closed = std::abs(x[n - 1] - x[0]), open = std::abs(next_after_end(x, s) - x[0]);
    if (closed == open) continue;  // e.g. a constant
    ++voters;
    votes += closed < open;
  }
  return voters > 0 && 2 * votes > voters;
}

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// Sampling limits (see the header).
void check_sampling(const std::string& file, const Eigen::VectorXd& time) {
  const Eigen::Index n = time.size();
  const double duration = time[n - 1] - time[0];
  if (!(duration >= kMinTrajectoryDuration_s && duration <= kMaxTrajectoryDuration_s))
    throw InputError(file, "time", number(time[0]) + " to " + number(time[n - 1]) + " s",
                     "a trajectory must last " + number(kMinTrajectoryDuration_s) + " to " +
                         number(kMaxTrajectoryDuration_s) + " s (are the times in seconds?)");
  const double mean_step = duration / static_cast<double>(n - 1);
  if (!(mean_step >= kMinTrajectoryStep_s && mean_step <= kMaxTrajectoryStep_s))
    throw InputError(file, "time", "mean step " + number(mean_step) + " s",
                     "samples must be " + number(kMinTrajectoryStep_s) + " to " +
                         number(kMaxTrajectoryStep_s) + " s apart (10 Hz to 10 kHz)");
  std::vector<double> steps(static_cast<std::size_t>(n - 1));
  for (Eigen::Index i = 0; i + 1 < n; ++i) steps[static_cast<std::size_t>(i)] = time[i + 1] - time[i];
  std::vector<double> sorted = steps;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
  const double median = sorted[sorted.size() / 2];
  for (std::size_t i = 0; i < steps.size(); ++i)
    if (steps[i] > 5 * median)
      throw InputError(file, "time", number(time[static_cast<Eigen::Index>(i)]) + " to " +
                                         number(time[static_cast<Eigen::Index>(i) + 1]) + " s",
                       "a gap: this step is more than 5 times the median step (" + number(median) +
                           " s); a trajectory must be sampled without gaps");
}

// Values in the model's ranges (see the header); `raw` is the file's column (degrees or rad).
void check_values(const std::string& file, const Coordinate& co, const Eigen::VectorXd& si,
                  bool degrees) {
  const std::string flag = degrees ? "inDegrees=yes" : "inDegrees=no";
  for (Eigen::Index i = 0; i < si.size(); ++i) {
    const double v = si[i];
    if (co.is_translation) {
      if (std::abs(v) > kMaxTranslation_m)
        throw InputError(file, co.name, number(v) + " m",
                         "a translation beyond " + number(kMaxTranslation_m) + " m is not a walk");
      continue;
    }
    if (!(co.range_max > co.range_min)) continue;  // no range to check against
    const double margin = std::max(kRangeMargin_rad, 0.5 * (co.range_max - co.range_min));
    if (v < co.range_min - margin || v > co.range_max + margin) {
      const double shown = degrees ? v * 180.0 / std::numbers::pi : v;
      throw InputError(
          file, co.name, number(shown) + (degrees ? " deg" : " rad") + " at row " + std::to_string(i + 1),
          "far outside the model's range " + number(co.range_min) + " to " + number(co.range_max) +
              " rad (" + number(co.range_min * 180 / std::numbers::pi) + " to " +
              number(co.range_max * 180 / std::numbers::pi) + " deg) with " + flag +
              (degrees ? "" : ": are the values in degrees? then the header must say inDegrees=yes"));
    }
  }
}

// The number of samples after which the motion repeats, if the file holds more than one cycle:
// the shift k (a third to two thirds of the file) for which every coordinate but the horizontal
// pelvis translations repeats best, if that is to within 5 % of its range. 0 when none.
Eigen::Index repeat_shift(const Eigen::MatrixXd& q, const Model& model, const TrajectoryOptions& o) {
  const Eigen::Index n = q.rows();
  std::vector<Eigen::Index> cols;
  std::vector<double> span;
  for (Eigen::Index c = 0; c < q.cols(); ++c) {
    const std::string& name = model.coordinates[static_cast<std::size_t>(c)].name;
    if (name == o.forward_coordinate || name == o.lateral_coordinate) continue;
    const double r = q.col(c).maxCoeff() - q.col(c).minCoeff();
    if (r <= 1e-9) continue;
    cols.push_back(c);
    span.push_back(r);
  }
  if (cols.empty()) return 0;
  Eigen::Index best = 0;
  double best_mismatch = 0.05;  // the largest accepted, as a share of each coordinate's range
  for (Eigen::Index k = n / 3; k <= 2 * n / 3; ++k) {
    double mismatch = 0;
    for (std::size_t j = 0; j < cols.size() && mismatch <= best_mismatch; ++j)
      for (Eigen::Index i = 0; i + k < n; ++i)
        mismatch = std::max(mismatch, std::abs(q(i + k, cols[j]) - q(i, cols[j])) / span[j]);
    if (mismatch <= best_mismatch) {
      best = k;
      best_mismatch = mismatch;
    }
  }
  return best;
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
  for (const std::string& line : table.description)
    if (line.rfind("footbench gait predict:", 0) == 0) t.from_prediction = true;
  const bool degrees = table.in_degrees.value_or(false);
  if (!table.in_degrees)
    throw InputError(t.file, "inDegrees", "(missing)",
                     "say inDegrees=yes or inDegrees=no: rotations cannot be read without it");
  const std::size_t nc = model.coordinates.size();
  t.q.resize(n, static_cast<Eigen::Index>(nc));
  std::vector<std::string> missing;
  double largest_rotation = 0;  // |value| as written, over the unlocked rotations
  int rotation_columns = 0;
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
    else check_values(t.file, co, v, degrees);
    if (!co.locked && !co.is_translation) {
      largest_rotation = std::max(largest_rotation, table.data.col(*col).cwiseAbs().maxCoeff());
      ++rotation_columns;
    }
    t.q.col(static_cast<Eigen::Index>(c)) = v;
  }
  if (!missing.empty())
    throw InputError(t.file, "columns", join(missing),
                     "no column for these coordinates of " + model.file +
                         " (lock them with --set 'coordinates[NAME].locked=true', or hold every "
                         "missing coordinate at its default with --missing default)");
  check_sampling(t.file, t.time);
  if (degrees && rotation_columns >= 3 && largest_rotation <= std::numbers::pi)
    throw InputError(t.file, "inDegrees", "yes",
                     "no rotation in the file exceeds " + number(largest_rotation) +
                         " (in degrees: a body that hardly moves); the values look like radians: "
                         "then the header must say inDegrees=no");
  if (options.periodic != Periodicity::kNo)
    if (const Eigen::Index k = repeat_shift(t.q, model, options); k > 0)
      throw InputError(t.file, "rows", std::to_string(n),
                       "holds more than one gait cycle (the motion repeats after " + std::to_string(k) +
                           " samples, at t = " + number(t.time[k]) +
                           " s): cut it to one cycle, or analyse it as a non-periodic trajectory "
                           "with --periodic no");
  for (std::size_t k = 1; k < table.columns.size(); ++k)
    if (model.coordinate_index(table.columns[k]) < 0) t.unused_columns.push_back(table.columns[k]);
  return t;
}

Eigen::VectorXd sample_weights(const CoordinateTrajectory& t) {
  const Eigen::Index n = t.time.size();
  Eigen::VectorXd w = Eigen::VectorXd::Zero(n);
  if (n == 1) w[0] = 1;
  if (n < 2) return w;
  if (t.periodic && t.cycle_samples >= 2) {
    const Eigen::Index m = t.cycle_samples;
    for (Eigen::Index i = 0; i < m; ++i) {
      const double before = i == 0 ? t.time[m - 1] - t.period_s : t.time[i - 1];
      const double after = i == m - 1 ? t.time[0] + t.period_s : t.time[i + 1];
      w[i] = 0.5 * (after - before);
    }
  } else {
    for (Eigen::Index i = 0; i + 1 < n; ++i) {
      w[i] += 0.5 * (t.time[i + 1] - t.time[i]);
      w[i + 1] += 0.5 * (t.time[i + 1] - t.time[i]);
    }
  }
  return w / w.sum();
}

namespace {

// Periodic as asked, or (auto) when every coordinate but the horizontal pelvis translations
// closes the cycle.
bool trajectory_is_periodic(const CoordinateTrajectory& t, const Model& model, const TrajectoryOptions& options,
                            bool duplicate_end, const Sampling& sampling) {
  bool periodic = options.periodic == Periodicity::kYes;
  if (options.periodic == Periodicity::kAuto) {
    periodic = true;
    for (Eigen::Index c = 0; c < t.q.cols(); ++c)
      if (model.coordinates[c].name != options.forward_coordinate &&
          model.coordinates[c].name != options.lateral_coordinate && !closes(t.q.col(c), duplicate_end, sampling))
        periodic = false;
  }
  return periodic;
}

// Whether the fixed-cutoff filter applies (a prediction's cycle at its collocation points, uneven
// steps, is smooth: not filtered); if it does, the samples and the cutoff are checked.
bool fixed_filter_applies(const CoordinateTrajectory& t, const TrajectoryOptions& options) {
  const bool fixed_filter = !options.filter_auto && options.filter_cutoff_hz > 0 &&
                            !(t.from_prediction && !t.evenly_sampled);
  if (fixed_filter) {
    if (!t.evenly_sampled)
      throw InputError(t.file, "time", "uneven steps",
                       "a Butterworth filter needs evenly spaced samples: resample the file evenly, or do not "
                       "filter it (gait analyze --filter auto or none)");
    if (!(options.filter_cutoff_hz >= 1.0 && options.filter_cutoff_hz < 0.45 * t.sample_rate_hz))
      throw InputError("command line", "--filter", number(options.filter_cutoff_hz) + " Hz",
                       "must lie between 1 Hz (below it the filter removes the gait cycle itself) and "
                       "0.45 times the sampling rate of " + t.file + " (" +
                           number(0.45 * t.sample_rate_hz) + " Hz)");
  }
  return fixed_filter;
}

// Low-pass of the columns of x at their cutoffs (t.filter_cutoff_hz; with --filter auto chosen
// here by Winter's residual analysis), with the filter `lowpass` (periodic or not).
template <typename Lowpass>
void filter_columns(CoordinateTrajectory& t, const Model& model, const TrajectoryOptions& options,
                    const Eigen::VectorXd& knots, Eigen::MatrixXd& x, Lowpass lowpass) {
  for (Eigen::Index c = 0; c < x.cols(); ++c) {
    if (model.coordinates[static_cast<std::size_t>(c)].locked) {
      t.filter_cutoff_hz[static_cast<std::size_t>(c)] = 0;
      continue;
    }
    auto one = [&](const Eigen::VectorXd& v, double fc) -> Eigen::VectorXd {
      return lowpass(knots, Eigen::MatrixXd(v), fc).col(0);
    };
    if (options.filter_auto) {
      if (!t.evenly_sampled || t.from_prediction) continue;
      const auto ra = signal::residual_analysis(x.col(c), t.sample_rate_hz, one);
      t.filter_cutoff_hz[static_cast<std::size_t>(c)] = ra.cutoff_hz.value_or(0.0);
    }
    const double fc = t.filter_cutoff_hz[static_cast<std::size_t>(c)];
    if (fc > 0) x.col(c) = one(x.col(c), fc);
  }
}

// Periodic: m samples of one cycle (the last one dropped when it repeats the first), filtered
// and splined with periodic ends after each coordinate's closure mismatch is taken out as a
// linear ramp (its rate added back to the speed).
void spline_one_cycle(CoordinateTrajectory& t, const Model& model, const TrajectoryOptions& options,
                      bool duplicate_end, const Sampling& sampling, double dt, std::ostringstream& method) {
  const Eigen::Index n = t.time.size(), nc = t.q.cols();
  const Eigen::Index m = duplicate_end ? n - 1 : n;
  t.cycle_samples = m;
  t.period_s = sampling.even ? dt * static_cast<double>(m)
                             : t.time[n - 1] - t.time[0] + (duplicate_end ? 0.0 : sampling.closing_step);
  // Knots: the m samples and the cycle's end at t_0 + T with the first value (after the ramp
  // is taken out).
  Eigen::VectorXd knots(m + 1);
  knots.head(m) = t.time.head(m);
  knots[m] = t.time[0] + t.period_s;
  Eigen::MatrixXd periodic_part(m + 1, nc);
  Eigen::VectorXd ramp_rate(nc);
  for (Eigen::Index c = 0; c < nc; ++c) {
    const Eigen::VectorXd x = t.q.col(c).head(m);
    ramp_rate[c] = seam_ramp_rate(x, t.period_s, sampling);
    for (Eigen::Index i = 0; i < m; ++i) periodic_part(i, c) = x[i] - ramp_rate[c] * (t.time[i] - t.time[0]);
    periodic_part(m, c) = periodic_part(0, c);
  }
  filter_columns(t, model, options, knots, periodic_part,
                 [](const Eigen::VectorXd& k, const Eigen::MatrixXd& v, double fc) {
                   return signal::lowpass_zero_phase_periodic(k, v, fc);
                 });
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
}

// Not periodic: every sample, filtered and splined with not-a-knot ends.
void spline_open_trajectory(CoordinateTrajectory& t, const Model& model, const TrajectoryOptions& options,
                            std::ostringstream& method) {
  const Eigen::Index n = t.time.size(), nc = t.q.cols();
  Eigen::MatrixXd x = t.q;
  filter_columns(t, model, options, t.time, x, [](const Eigen::VectorXd& k, const Eigen::MatrixXd& v, double fc) {
    return signal::lowpass_zero_phase(k, v, fc);
  });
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

// The residual analysis' outcome, for the method text: how many coordinates were low-passed and
// the range of their cutoffs.
std::string filtered_columns_text(const CoordinateTrajectory& t, Eigen::Index nc) {
  int filtered = 0;
  double lo = HUGE_VAL, hi = 0;
  for (double fc : t.filter_cutoff_hz)
    if (fc > 0) {
      ++filtered;
      lo = std::min(lo, fc);
      hi = std::max(hi, fc);
    }
  std::ostringstream f;
  if (filtered == 0) f << "no coordinate has noise to remove: none filtered";
  else
    f << filtered << " of " << nc << " coordinates low-passed (2nd-order Butterworth forward and "
      << "backward) at " << lo << " to " << hi << " Hz, the others not filtered";
  return f.str();
}

}  // namespace

void differentiate(CoordinateTrajectory& t, const Model& model, const TrajectoryOptions& options) {
  const Eigen::Index n = t.time.size(), nc = t.q.cols();
  const double dt = (t.time[n - 1] - t.time[0]) / static_cast<double>(n - 1);
  const Sampling sampling = sampling_of(t.time);
  const bool duplicate_end = ends_on_the_first_sample(t.q, model, options.forward_coordinate, sampling);
  const bool periodic = trajectory_is_periodic(t, model, options, duplicate_end, sampling);
  t.periodic = periodic;
  t.qdot.resize(n, nc);
  t.qddot.resize(n, nc);
  t.sample_rate_hz = 1.0 / dt;
  t.evenly_sampled = true;
  for (Eigen::Index i = 0; i + 1 < n; ++i)
    if (std::abs(t.time[i + 1] - t.time[i] - dt) > 0.01 * dt) t.evenly_sampled = false;
  const bool fixed_filter = fixed_filter_applies(t, options);
  // The cutoff of each coordinate (0: not filtered).
  t.filter_cutoff_hz.assign(static_cast<std::size_t>(nc), fixed_filter ? options.filter_cutoff_hz : 0.0);
  std::ostringstream method;
  if (options.filter_auto) {
    method << "cutoffs chosen per coordinate by Winter's residual analysis ("
           << (t.from_prediction ? "none: a solution of footbench gait predict, smooth by construction"
               : t.evenly_sampled  ? "@FILTERED@"
                                   : "none: the samples are not evenly spaced")
           << "), then ";
  } else if (fixed_filter) {
    method << "2nd-order Butterworth low-pass at " << options.filter_cutoff_hz
           << " Hz forward and backward, then ";
  }
  if (periodic)
    spline_one_cycle(t, model, options, duplicate_end, sampling, dt, method);
  else
    spline_open_trajectory(t, model, options, method);
  // A locked coordinate does not move.
  for (Eigen::Index c = 0; c < nc; ++c)
    if (model.coordinates[c].locked) {
      t.q.col(c).setConstant(model.coordinates[c].default_value);
      t.qdot.col(c).setZero();
      t.qddot.col(c).setZero();
    }
  std::string text = method.str();
  if (const auto at = text.find("@FILTERED@"); at != std::string::npos) text.replace(at, 10, filtered_columns_text(t, nc));
  t.method = text;
}

}  // namespace footbench
