#include "gait/measured_gait.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "io/input_error.hpp"
#include "io/storage.hpp"

namespace footbench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::optional<double>>> rows;  // empty cell -> nullopt
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

Csv read_csv(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string(), "file", file.string(), "cannot be opened");
  Csv csv;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    std::vector<std::string> cells = split(line);
    if (csv.header.empty()) {
      csv.header = cells;
      continue;
    }
    if (cells.size() != csv.header.size())
      throw InputError(file.string(), "line " + std::to_string(line_no), std::to_string(cells.size()) + " cells",
                       "must have " + std::to_string(csv.header.size()) + " like the header");
    std::vector<std::optional<double>> row;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const std::string& s = cells[c];
      if (s.find_first_not_of(" \t") == std::string::npos) {
        row.emplace_back();
        continue;
      }
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(s.c_str(), &end);
      if (end == s.c_str() || *end != '\0' || errno != 0 || !std::isfinite(v))
        throw InputError(file.string(), "line " + std::to_string(line_no) + ", column " + csv.header[c], s,
                         "must be a finite number or empty");
      row.emplace_back(v);
    }
    csv.rows.push_back(std::move(row));
  }
  if (csv.header.empty() || csv.rows.empty())
    throw InputError(file.string(), "rows", "0", "the file has no header or no data rows");
  return csv;
}

// Series "<stem>_mean_<unit>" / "<stem>_sd_<unit>" of a csv, by stem.
std::map<std::string, MeasuredSeries> series_of(const Csv& csv, const fs::path& file) {
  std::map<std::string, MeasuredSeries> out;
  for (std::size_t c = 0; c < csv.header.size(); ++c) {
    const std::string& h = csv.header[c];
    const std::size_t at = h.find("_mean_");
    if (at == std::string::npos) continue;
    const std::string stem = h.substr(0, at), unit = h.substr(at + 6);
    const std::string sd_name = stem + "_sd_" + unit;
    const auto sd = std::find(csv.header.begin(), csv.header.end(), sd_name);
    if (sd == csv.header.end()) throw InputError(file.string(), "column", sd_name, "is missing (beside " + h + ")");
    const std::size_t s = static_cast<std::size_t>(sd - csv.header.begin());
    MeasuredSeries m;
    for (const auto& row : csv.rows) {
      m.present.push_back(row[c].has_value());
      m.mean.push_back(row[c].value_or(0.0));
      m.sd.push_back(row[s].value_or(0.0));
    }
    out[stem] = std::move(m);
  }
  return out;
}

std::vector<double> percent_column(const Csv& csv, const fs::path& file) {
  if (csv.header.front() != "gait_cycle_percent")
    throw InputError(file.string(), "column 1", csv.header.front(), "must be gait_cycle_percent");
  std::vector<double> p;
  for (const auto& row : csv.rows) {
    if (!row[0]) throw InputError(file.string(), "gait_cycle_percent", "(empty)", "must be a number");
    p.push_back(*row[0]);
  }
  return p;
}

json agreement_json(const Agreement& a) {
  if (a.samples == 0) return nullptr;
  return {{"rmse", a.rmse}, {"ncc", a.ncc ? json(*a.ncc) : json(nullptr)}, {"samples", a.samples}};
}

}  // namespace

fs::path default_measured_gait_dir() {
  return fs::path(FOOTBENCH_SOURCE_DIR) / "reference_data" / "gait" / "experimental";
}

MeasuredGait read_measured_gait(const fs::path& dir) {
  MeasuredGait g;
  g.dir = dir;
  const auto load = [&](const char* name, std::map<std::string, MeasuredSeries>& into) {
    const fs::path f = dir / name;
    const Csv csv = read_csv(f);
    const std::vector<double> pct = percent_column(csv, f);
    if (g.percent.empty()) g.percent = pct;
    else if (pct != g.percent)
      throw InputError(f.string(), "gait_cycle_percent", std::to_string(pct.size()) + " samples",
                       "must be the samples of the angles file");
    into = series_of(csv, f);
  };
  load("falisse2019_s1_angles.csv", g.angles_deg);
  load("falisse2019_s1_moments.csv", g.moments_Nm);
  load("falisse2019_s1_powers.csv", g.powers_W);
  load("falisse2019_s1_grf.csv", g.grf_percent_bw);
  load("falisse2019_s1_emg.csv", g.emg);
  // The EMG file names its unit "1" (arbitrary): its stems end before "_mean_1".
  const auto v = g.grf_percent_bw.find("vertical");
  if (v == g.grf_percent_bw.end())
    throw InputError((dir / "falisse2019_s1_grf.csv").string(), "column", "vertical_mean_percent_bw", "is missing");
  g.toe_off_sample = static_cast<int>(g.percent.size());
  for (std::size_t i = 1; i < v->second.mean.size(); ++i)
    if (v->second.mean[i] < 1.0) {
      g.toe_off_sample = static_cast<int>(i);
      break;
    }
  const fs::path tf = dir / "falisse2019_s1_trials.csv";
  const Csv trials = read_csv(tf);
  const auto col = std::find(trials.header.begin(), trials.header.end(), "stride_length_m");
  if (col == trials.header.end()) throw InputError(tf.string(), "column", "stride_length_m", "is missing");
  double sum = 0;
  int n = 0;
  for (const auto& row : trials.rows)
    if (const auto& x = row[static_cast<std::size_t>(col - trials.header.begin())]) sum += *x, ++n;
  g.stride_length_m = n ? sum / n : 0.0;
  return g;
}

Agreement agreement(std::span<const double> s, std::span<const double> m, const std::vector<bool>& mask) {
  Agreement a;
  const std::size_t n = std::min(s.size(), m.size());
  double ms = 0, mm = 0;
  int k = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (mask.empty() || (i < mask.size() && mask[i])) ms += s[i], mm += m[i], ++k;
  if (k < 2) return a;
  ms /= k;
  mm /= k;
  double se = 0, sss = 0, smm = 0, ssm = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!(mask.empty() || (i < mask.size() && mask[i]))) continue;
    se += (s[i] - m[i]) * (s[i] - m[i]);
    sss += (s[i] - ms) * (s[i] - ms);
    smm += (m[i] - mm) * (m[i] - mm);
    ssm += (s[i] - ms) * (m[i] - mm);
  }
  a.samples = k;
  a.rmse = std::sqrt(se / k);
  if (sss > 0 && smm > 0) a.ncc = ssm / std::sqrt(sss * smm);
  return a;
}

std::vector<double> resample_cycle(std::span<const double> t, std::span<const double> y, double period,
                                   std::span<const double> percent) {
  std::vector<double> out;
  const std::size_t n = std::min(t.size(), y.size());
  if (n == 0 || !(period > 0)) return out;
  for (double pc : percent) {
    double x = std::fmod(pc / 100.0 * period, period);
    if (x < 0) x += period;
    x += t[0];
    // The interval [t_k, t_{k+1}] holding x; past the last sample, towards t_0 + period.
    std::size_t k = 0;
    while (k + 1 < n && t[k + 1] <= x) ++k;
    const double t0 = t[k], t1 = k + 1 < n ? t[k + 1] : t[0] + period;
    const double y0 = y[k], y1 = k + 1 < n ? y[k + 1] : y[0];
    const double w = t1 > t0 ? (x - t0) / (t1 - t0) : 0.0;
    out.push_back(y0 + w * (y1 - y0));
  }
  return out;
}

namespace {

// What a comparison with the measured walking says about itself.
json comparison_header(const MeasuredGait& meas) {
  return {{"measured", meas.dir.string()},
          {"toe_off_percent", meas.percent.empty() ? 0.0 : meas.percent[static_cast<std::size_t>(meas.toe_off_sample)]},
          {"stance", "measured samples 0 to " + std::to_string(meas.toe_off_sample - 1) +
                         " (right toe-off: the first sample with vertical GRF under 1 % BW)"},
          {"ncc", "normalised cross-correlation at zero lag (Pearson's r)"},
          {"notes",
           json::array({"the simulated curve is interpolated at the measured samples' percent of its own cycle "
                        "(both from right initial contact)",
                        "measured ankle: a foot without a midtarsal joint (gait2392-type model)",
                        "measured moments and powers over the predicted model's body mass (the same subject)",
                        "GRF in % BW; the measured cycle mean is 45.9 % BW (its normalising weight is not the "
                        "model's)",
                        "EMG mean scaled so that its peak equals the simulated activation's peak"})}};
}

const MeasuredSeries* find_series(const std::map<std::string, MeasuredSeries>& s, const std::string& k) {
  const auto it = s.find(k);
  return it == s.end() ? nullptr : &it->second;
}

// The rows of a comparison: per quantity the agreement in stance and in swing, and what could not
// be compared.
class Comparison {
 public:
  Comparison(const MeasuredGait& meas, double period) : meas_(meas), period_(period) {
    stance_.resize(meas.percent.size());
    swing_.resize(meas.percent.size());
    for (std::size_t i = 0; i < meas.percent.size(); ++i) {
      stance_[i] = static_cast<int>(i) < meas.toe_off_sample;
      swing_[i] = !stance_[i];
    }
  }

  // `column` of `table` times `scale` against the measured mean `m` times `mscale` (scaled to
  // the simulated peak when `scale_to_peak`), at the measured samples.
  void add(const std::string& quantity, const std::string& unit, const StorageTable& table,
           const std::string& column, double scale, const MeasuredSeries* m, const std::string& mcol,
           double mscale, bool scale_to_peak) {
    if (!m || !table.find_column(column)) {
      not_compared.push_back(quantity + " (" + column + " / " + mcol + ")");
      return;
    }
    const Eigen::VectorXd t = table.time(), y = table.column(column) * scale;
    std::vector<double> sim = resample_cycle(std::span<const double>(t.data(), static_cast<std::size_t>(t.size())),
                                             std::span<const double>(y.data(), static_cast<std::size_t>(y.size())),
                                             period_, meas_.percent);
    std::vector<double> mv(m->mean.size());
    for (std::size_t i = 0; i < mv.size(); ++i) mv[i] = m->mean[i] * mscale;
    if (scale_to_peak) {
      double mp = 0;
      for (std::size_t i = 0; i < mv.size(); ++i)
        if (m->present[i]) mp = std::max(mp, mv[i]);
      const double sp = sim.empty() ? 0.0 : *std::max_element(sim.begin(), sim.end());
      for (double& v : mv) v = mp > 0 ? v * sp / mp : 0.0;
    }
    std::vector<bool> st = stance_, sw = swing_;
    for (std::size_t i = 0; i < mv.size(); ++i)
      if (!m->present[i]) st[i] = sw[i] = false;
    rows.push_back({{"quantity", quantity},
                    {"unit", unit},
                    {"simulated", column},
                    {"measured", mcol},
                    {"stance", agreement_json(agreement(sim, mv, st))},
                    {"swing", agreement_json(agreement(sim, mv, sw))}});
  }

  json rows = json::array(), not_compared = json::array();

 private:
  const MeasuredGait& meas_;
  double period_;
  std::vector<bool> stance_, swing_;
};

void compare_activations(Comparison& c, const fs::path& act_file, const MeasuredGait& meas) {
  const StorageTable act = read_storage(act_file);
  const std::vector<std::pair<std::string, std::string>> emg{{"soleus_r", "soleus"},
                                                             {"med_gas_r", "gastrocnemius_medialis"},
                                                             {"gastroc_r", "gastrocnemius_medialis"},
                                                             {"lat_gas_r", "gastrocnemius_lateralis"},
                                                             {"tib_ant_r", "tibialis_anterior"},
                                                             {"per_long_r", "peroneus_longus"}};
  for (const auto& [muscle, e] : emg) {
    if (!act.find_column(muscle + "/activation")) continue;  // gait1018 has gastroc_r, not med_gas_r
    c.add(muscle + " activation", "1", act, muscle + "/activation", 1.0, find_series(meas.emg, e),
          e + "_mean_1 (scaled)", 1.0, true);
  }
}

}  // namespace

json compare_with_measured(const fs::path& case_dir, const MeasuredGait& meas, double mass, double period) {
  json out = comparison_header(meas);
  Comparison c(meas, period);
  const StorageTable mot = read_storage(case_dir / "gait.mot");
  for (const char* joint : {"hip_flexion", "knee_angle", "ankle_angle", "subtalar_angle"})
    c.add(std::string(joint) + " angle", "deg", mot, std::string(joint) + "_r", 1.0,
          find_series(meas.angles_deg, joint), std::string(joint) + "_mean_deg", 1.0, false);
  const fs::path id_file = case_dir / "id.sto", pw_file = case_dir / "powers.sto", grf_file = case_dir / "grf.mot",
                 act_file = case_dir / "activations.sto";
  if (fs::exists(id_file)) {
    const StorageTable id = read_storage(id_file);
    for (const char* joint : {"knee_angle", "ankle_angle"})
      c.add(std::string(joint) + " moment", "N m/kg", id, std::string(joint) + "_r_moment", 1.0 / mass,
            find_series(meas.moments_Nm, joint), std::string(joint) + "_mean_Nm", 1.0 / mass, false);
  } else {
    c.not_compared.push_back("moments (no id.sto)");
  }
  if (fs::exists(pw_file)) {
    const StorageTable pw = read_storage(pw_file);
    c.add("ankle power", "W/kg", pw, "ankle_angle_r_power_W", 1.0 / mass, find_series(meas.powers_W, "ankle_angle"),
          "ankle_angle_mean_W", 1.0 / mass, false);
  } else {
    c.not_compared.push_back("ankle power (no powers.sto)");
  }
  if (fs::exists(grf_file)) {
    const StorageTable grf = read_storage(grf_file);
    const double bw = mass * 9.80665;
    c.add("vertical GRF", "% BW", grf, "ground_force_r_vy", 100.0 / bw, find_series(meas.grf_percent_bw, "vertical"),
          "vertical_mean_percent_bw", 1.0, false);
    c.add("fore-aft GRF", "% BW", grf, "ground_force_r_vx", 100.0 / bw, find_series(meas.grf_percent_bw, "fore_aft"),
          "fore_aft_mean_percent_bw", 1.0, false);
  } else {
    c.not_compared.push_back("GRF (no grf.mot)");
  }
  if (fs::exists(act_file)) compare_activations(c, act_file, meas);
  else c.not_compared.push_back("activations (no activations.sto)");
  c.not_compared.push_back("midtarsal and MTP angles (the measured model has no midtarsal joint and no MTP column)");
  out["comparisons"] = c.rows;
  out["not_compared"] = c.not_compared;
  return out;
}

}  // namespace footbench
