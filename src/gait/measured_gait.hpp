// Measured walking (reference_data/gait/experimental/, its README: subject 1 of Falisse et al. 2019,
// 11 trials, mean and SD over 100 samples of one cycle from right heel strike) and the agreement of
// a predicted gait with it, as D'Hondt et al. (2024, Fig 3 and its table of RMSE and correlations)
// report it:
//   RMSE = sqrt(mean_i (s_i - m_i)^2) and NCC = sum (s_i - s̄)(m_i - m̄) / sqrt(sum (s_i - s̄)^2 sum (m_i - m̄)^2)
//   (the normalised cross-correlation at zero lag, i.e. Pearson's r), over the measured stance
//   samples (0 .. toe-off - 1; toe-off the first sample whose vertical GRF is under 1 % BW) and
//   over the swing samples, the simulated curve linearly interpolated at the same percent of its
//   own cycle (both start at right initial contact).
// What is compared with what (compare_with_measured):
//   * hip flexion, knee, ankle and subtalar angles (deg) of the right leg; the measured ankle is
//     that of a foot without a midtarsal joint (a gait2392-type model), so a four-segment model's
//     ankle angle, moment and power are expected to differ from it by what its midtarsal joint
//     takes;
//   * knee and ankle moments (N m/kg) and ankle power (W/kg): the measured absolute values over
//     the predicted model's body mass (the same subject), the predicted from id.sto / powers.sto;
//   * vertical and fore-aft GRF of the right foot in % of body weight (measured as given; its cycle
//     mean is 45.9 % BW, not 50 %, so its normalising weight is not the model's: RMSE carries that
//     offset, NCC does not);
//   * soleus, medial and lateral gastrocnemius, tibialis anterior and peroneus longus activations
//     against the EMG mean scaled so its peak equals the simulated activation's peak.
// Errors: InputError naming the file, column and value for a missing or malformed file.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace footbench {

struct MeasuredSeries {
  std::vector<double> mean, sd;  // one per sample
  std::vector<bool> present;     // false where the file's cell is empty
};

struct MeasuredGait {
  std::filesystem::path dir;
  std::vector<double> percent;  // gait cycle percent of each sample (0 .. 99)
  // By the files' column stems: angles "knee_angle" (deg), moments "knee_angle" (N m), powers (W),
  // grf "vertical" / "fore_aft" / "lateral" (% BW), emg "soleus", ... (arbitrary units).
  std::map<std::string, MeasuredSeries> angles_deg, moments_Nm, powers_W, grf_percent_bw, emg;
  int toe_off_sample = 0;
  double stride_length_m = 0;  // mean of the trials
};

// The folder in the source tree (FOOTBENCH_SOURCE_DIR/reference_data/gait/experimental).
std::filesystem::path default_measured_gait_dir();
MeasuredGait read_measured_gait(const std::filesystem::path& dir);

struct Agreement {
  double rmse = 0;
  std::optional<double> ncc;  // none when either curve is constant over the samples
  int samples = 0;
};
// Over the samples where mask[i] (all when mask is empty); fewer than 2 samples: samples = 0.
Agreement agreement(std::span<const double> simulated, std::span<const double> measured,
                    const std::vector<bool>& mask = {});

// A periodic curve y(t) sampled at times t (one cycle of period T from t[0]) at the given cycle
// percents, linearly interpolated (wrapping at the cycle's end).
std::vector<double> resample_cycle(std::span<const double> t, std::span<const double> y, double period,
                                   std::span<const double> percent);

// A predicted gait's folder (gait.mot, id.sto, powers.sto, grf.mot, activations.sto) against the
// measured mean: {"measured": dir, "notes": [...], "comparisons": [{"quantity", "unit",
// "simulated", "measured", "stance": {rmse, ncc}, "swing": {...}}]}. Quantities the model has no
// column for are left out and named in "not_compared".
// period_s: the stride time (the files' rows need not be evenly spaced).
nlohmann::json compare_with_measured(const std::filesystem::path& case_dir, const MeasuredGait& measured,
                                     double body_mass_kg, double period_s);

}  // namespace footbench
