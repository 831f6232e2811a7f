#include "signal/residual_analysis.hpp"

#include <cmath>

namespace footbench::signal {

ResidualAnalysis residual_analysis(
    const Eigen::VectorXd& x, double fs,
    const std::function<Eigen::VectorXd(const Eigen::VectorXd&, double)>& lowpass) {
  ResidualAnalysis r;
  for (double fc = 1.0; fc <= 0.4 * fs + 1e-9; fc += 0.5) r.cutoffs_hz.push_back(fc);
  const std::size_t n = r.cutoffs_hz.size();
  if (n < 4 || x.size() < 2) return r;
  for (double fc : r.cutoffs_hz) {
    const Eigen::VectorXd d = x - lowpass(x, fc);
    r.residuals.push_back(std::sqrt(d.squaredNorm() / static_cast<double>(x.size())));
  }
  // Least-squares line R = a + b fc over the upper half.
  const std::size_t first = n / 2;
  double sf = 0, sr = 0, sff = 0, sfr = 0;
  const double m = static_cast<double>(n - first);
  for (std::size_t k = first; k < n; ++k) {
    sf += r.cutoffs_hz[k];
    sr += r.residuals[k];
    sff += r.cutoffs_hz[k] * r.cutoffs_hz[k];
    sfr += r.cutoffs_hz[k] * r.residuals[k];
  }
  const double den = m * sff - sf * sf;
  const double b = (m * sfr - sf * sr) / den;
  r.noise_rms = (sr - b * sf) / m;
  if (!(r.noise_rms > 0)) return r;
  for (std::size_t k = 0; k < first; ++k)
    if (r.residuals[k] <= r.noise_rms) {
      r.cutoff_hz = r.cutoffs_hz[k];
      break;
    }
  return r;
}

}  // namespace footbench::signal
