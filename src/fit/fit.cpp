#include "fit/fit.hpp"
#include "util/git_revision.hpp"
#include "util/number_text.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include <nlopt.hpp>

#include "io/input_error.hpp"
#include "io/output_dir.hpp"
#include "io/toml_reader.hpp"
#include "report/report.hpp"

namespace footbench::fit {
namespace {

using nlohmann::json;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct AlgorithmName {
  const char* name;
  nlopt::algorithm id;
  bool global;
};
constexpr AlgorithmName kAlgorithms[] = {
    {"bobyqa", nlopt::LN_BOBYQA, false},     {"sbplx", nlopt::LN_SBPLX, false},
    {"neldermead", nlopt::LN_NELDERMEAD, false}, {"cobyla", nlopt::LN_COBYLA, false},
    {"crs2", nlopt::GN_CRS2_LM, true},       {"isres", nlopt::GN_ISRES, true},
    {"direct", nlopt::GN_DIRECT_L, true},    {"esch", nlopt::GN_ESCH, true},
};

const AlgorithmName& find_algorithm(const std::string& name) {
  for (const AlgorithmName& a : kAlgorithms)
    if (name == a.name) return a;
  std::string known;
  for (const AlgorithmName& a : kAlgorithms) known += (known.empty() ? "" : ", ") + std::string(a.name);
  throw InputError("command line", "--algorithm", quote(name), "unknown algorithm (known: " + known + ")");
}

const char* result_text(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return "SUCCESS";
    case nlopt::STOPVAL_REACHED: return "STOPVAL_REACHED";
    case nlopt::FTOL_REACHED: return "FTOL_REACHED";
    case nlopt::XTOL_REACHED: return "XTOL_REACHED";
    case nlopt::MAXEVAL_REACHED: return "MAXEVAL_REACHED";
    case nlopt::MAXTIME_REACHED: return "MAXTIME_REACHED";
    default: return "FAILURE";
  }
}

std::string fmt(double v, int digits = 4) {
  if (!std::isfinite(v)) return "–";
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

std::string fixed(double v, int digits = 3) { return fixed_text(v, digits); }

// Objective evaluations at physical parameter values, cached (NLopt re-evaluates its start point;
// the analysis re-uses the optimum).
class Objective {
 public:
  Objective(const TargetSet& targets, const Model& model, const std::vector<FitParameter>& params,
            const ModelEdits& base)
      : targets_(targets), model_(model), params_(params), base_(base) {}

  ModelEdits edits(const std::vector<double>& p) const {
    ModelEdits e = base_;
    for (std::size_t j = 0; j < params_.size(); ++j) add_parameter_edits(model_, params_[j], p[j], e);
    return e;
  }

  // J at p; `solved` tells whether it had to be computed.
  const Evaluation& operator()(const std::vector<double>& p, bool* solved = nullptr) {
    auto it = cache_.find(p);
    if (solved) *solved = it == cache_.end();
    if (it != cache_.end()) return it->second;
    Evaluation ev = targets_.evaluate(edits(p));
    sweeps += ev.sweeps, load_points += ev.load_points, substeps += ev.substeps;
    failed_points += ev.failed_points, penalised += ev.penalised;
    return cache_.emplace(p, std::move(ev)).first->second;
  }

  int sweeps = 0, load_points = 0, substeps = 0, failed_points = 0, penalised = 0;

 private:
  const TargetSet& targets_;
  const Model& model_;
  const std::vector<FitParameter>& params_;
  ModelEdits base_;
  std::map<std::vector<double>, Evaluation> cache_;
};

struct NloptData {
  Objective* objective;
  const std::vector<FitParameter>* params;
  FitResult* result;
  std::vector<double> best_p;
  double best_j = HUGE_VAL;
};

std::vector<double> physical(const std::vector<FitParameter>& params, const double* u) {
  std::vector<double> p(params.size());
  for (std::size_t j = 0; j < params.size(); ++j) {
    const double uj = std::clamp(u[j], 0.0, 1.0);  // BOBYQA may step out by round-off
    p[j] = params[j].lo + uj * (params[j].hi - params[j].lo);
  }
  return p;
}

double nlopt_objective(unsigned n, const double* u, double* grad, void* data) {
  (void)n;
  (void)grad;  // derivative-free algorithms only
  NloptData& d = *static_cast<NloptData*>(data);
  const std::vector<double> p = physical(*d.params, u);
  bool solved = false;
  const Evaluation& ev = (*d.objective)(p, &solved);
  if (solved) {
    ++d.result->evaluations;
    std::vector<double> row = p;
    row.push_back(ev.objective);
    d.result->history.push_back(row);
  }
  if (ev.objective < d.best_j) d.best_j = ev.objective, d.best_p = p;
  return ev.objective;
}

// Overlapping parts with the same parameter name set the same numbers twice.
void check_distinct(const std::vector<FitParameter>& params) {
  for (std::size_t i = 0; i < params.size(); ++i)
    for (std::size_t j = 0; j < i; ++j) {
      if (params[i].name != params[j].name) continue;
      const Part a = params[i].part, b = params[j].part;
      const bool ligament_a = a != Part::kPlantarFascia && a != Part::kContact;
      const bool ligament_b = b != Part::kPlantarFascia && b != Part::kContact;
      if (a == b || (ligament_a && ligament_b && (a == Part::kLigaments || b == Part::kLigaments)))
        throw InputError("command line", "--param", quote(params[i].text),
                         "sets the same parameter as --param " + params[j].text);
    }
}

// "--law plantar_fascia=PlantarFasciaNatali2010:k=3.1e8" per part that reproduces the fit, when
// the part's elements share one law.
std::vector<std::string> reproduce_laws(const FitRequest& req, const FitResult& r,
                                        const Model& model) {
  std::map<Part, std::pair<std::string, std::vector<std::string>>> by_part;
  for (const LawChoice& c : req.laws) {
    auto& e = by_part[c.part];
    e.first = c.law;
    for (const auto& [k, v] : c.parameters) e.second.push_back(k + "=" + law_value_text(v));
    for (const auto& [k, v] : c.text_parameters) e.second.push_back(k + "=" + v);
  }
  for (const ParameterReport& pr : r.parameters) {
    const FitParameter& p = pr.parameter;
    auto& e = by_part[p.part];
    if (e.first.empty()) {
      const std::vector<std::string> laws = part_laws(model, p.part, req.laws);
      const bool uniform = std::all_of(laws.begin(), laws.end(), [&](const std::string& l) { return l == laws[0]; });
      if (!uniform) return {};
      e.first = laws[0];
    }
    // A fitted value replaces a value the law choice gave.
    std::erase_if(e.second, [&](const std::string& s) { return s.rfind(p.name + "=", 0) == 0; });
    e.second.push_back(p.name + "=" + law_value_text(pr.fitted));
  }
  std::vector<std::string> out;
  for (const auto& [part, e] : by_part) {
    std::string s = std::string(to_string(part)) + "=" + e.first;
    for (std::size_t i = 0; i < e.second.size(); ++i) s += (i ? "," : ":") + e.second[i];
    out.push_back(s);
  }
  return out;
}

}  // namespace

int algorithm_id(const std::string& name) { return static_cast<int>(find_algorithm(name).id); }

std::vector<std::string> algorithm_names() {
  std::vector<std::string> out;
  for (const AlgorithmName& a : kAlgorithms) out.emplace_back(a.name);
  return out;
}

namespace {

// The candidate at the start and at both bounds must load: a bad table or parameter is a named
// error now, not a penalty in every evaluation.
void check_corners_load(const StudySettings& settings, const Objective& objective,
                        const std::vector<FitParameter>& params) {
  const std::size_t n = params.size();
  for (int corner = 0; corner < 3; ++corner) {
    std::vector<double> p(n);
    for (std::size_t j = 0; j < n; ++j)
      p[j] = corner == 0 ? params[j].start : corner == 1 ? params[j].lo : params[j].hi;
    load_edited_model(settings, objective.edits(p));
  }
}

// NLopt in the scaled parameters u in [0, 1] from `u0` (physical `start`): the start's evaluation,
// the optimiser's outcome and its time go into `r`; returns the best point evaluated.
std::vector<double> optimise(const FitRequest& req, const AlgorithmName& algorithm, Objective& objective,
                             const std::vector<FitParameter>& params, const std::vector<double>& start,
                             const std::vector<double>& u0, FitResult& r) {
  const std::size_t n = params.size();
  NloptData data{&objective, &params, &r, start, HUGE_VAL};
  nlopt::srand(req.options.seed);
  nlopt::opt opt(algorithm.id, static_cast<unsigned>(n));
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  opt.set_min_objective(nlopt_objective, &data);
  opt.set_maxeval(req.options.max_evals);
  opt.set_xtol_abs(req.options.xtol_scaled);
  if (req.options.ftol_abs > 0) opt.set_ftol_abs(req.options.ftol_abs);
  if (!algorithm.global) opt.set_initial_step(req.options.initial_step);
  const auto t_opt = std::chrono::steady_clock::now();
  {
    bool solved = false;
    r.start = objective(start, &solved);  // also NLopt's first point (then cached)
    if (solved) {
      ++r.evaluations;
      std::vector<double> row = start;
      row.push_back(r.start.objective);
      r.history.push_back(row);
    }
    data.best_j = r.start.objective;
  }
  std::vector<double> u = u0;
  double f_opt = 0;
  try {
    r.nlopt_result = result_text(opt.optimize(u, f_opt));
  } catch (const nlopt::roundoff_limited&) {
    r.nlopt_result = "ROUNDOFF_LIMITED (best point kept)";
  } catch (const nlopt::forced_stop&) {
    r.nlopt_result = "FORCED_STOP (best point kept)";
  } catch (const std::invalid_argument& e) {
    throw InputError("command line", "--algorithm", quote(req.options.algorithm),
                     std::string("NLopt rejected the problem: ") + e.what());
  } catch (const std::exception& e) {
    r.nlopt_result = std::string("FAILURE: ") + e.what() + " (best point kept)";
  }
  r.optimiser_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_opt).count();
  return data.best_p;
}

// Each parameter at the optimum, scaled, and whether it sits at a bound (the analysis fills in
// the rest).
std::vector<ParameterReport> parameter_reports(const std::vector<FitParameter>& params,
                                               const std::vector<double>& best,
                                               const std::vector<double>& u0) {
  std::vector<ParameterReport> out(params.size());
  for (std::size_t j = 0; j < params.size(); ++j) {
    ParameterReport& pr = out[j];
    pr.parameter = params[j];
    pr.fitted = best[j];
    const double width = params[j].hi - params[j].lo;
    pr.scaled_start = u0[j];
    pr.scaled_fitted = (best[j] - params[j].lo) / width;
    pr.at_bound = pr.scaled_fitted < 1e-3 || pr.scaled_fitted > 1 - 1e-3;
    pr.curvature_scaled = pr.curvature = pr.relative_change_for_10pct = kNaN;
    pr.relative_change_for_10pct_profile = kNaN;
  }
  return out;
}

// The analysis' evaluations of the objective, counted when they had to be solved.
struct AnalysisObjective {
  Objective& objective;
  int solves = 0;
  Evaluation operator()(const std::vector<double>& p) {
    bool solved = false;
    const Evaluation& ev = objective(p, &solved);
    solves += solved;
    return ev;
  }
};

// Curvature of J in each scaled parameter by central differences of step h, and for 2..4
// parameters the scaled Hessian.
void curvature_analysis(double h, const std::vector<FitParameter>& params, AnalysisObjective& eval,
                        FitResult& r) {
  const std::size_t n = params.size();
  // Stencil centre: the optimum, moved inside [h, 1 - h] when it sits at a bound.
  std::vector<double> c(n);
  for (std::size_t j = 0; j < n; ++j) c[j] = std::clamp(r.parameters[j].scaled_fitted, h, 1 - h);
  auto at = [&](const std::vector<double>& du) {
    std::vector<double> uu(n);
    for (std::size_t j = 0; j < n; ++j) uu[j] = c[j] + du[j];
    return eval(physical(params, uu.data())).objective;
  };
  const double f0 = at(std::vector<double>(n, 0.0));
  std::vector<double> fp(n), fm(n);
  for (std::size_t j = 0; j < n; ++j) {
    std::vector<double> du(n, 0.0);
    du[j] = h;
    fp[j] = at(du);
    du[j] = -h;
    fm[j] = at(du);
    ParameterReport& pr = r.parameters[j];
    const double width = params[j].hi - params[j].lo;
    pr.curvature_scaled = (fp[j] - 2 * f0 + fm[j]) / (h * h);
    pr.curvature = pr.curvature_scaled / (width * width);
    if (r.best.objective > 0 && pr.curvature > 0 && pr.fitted != 0)
      pr.relative_change_for_10pct =
          std::sqrt(0.2 * r.best.objective / pr.curvature) / std::abs(pr.fitted);
  }
  if (n >= 2 && n <= 4) {
    r.hessian_scaled.assign(n, std::vector<double>(n, 0.0));
    for (std::size_t i = 0; i < n; ++i) {
      r.hessian_scaled[i][i] = r.parameters[i].curvature_scaled;
      for (std::size_t j = 0; j < i; ++j) {
        auto corner = [&](double si, double sj) {
          std::vector<double> du(n, 0.0);
          du[i] = si * h, du[j] = sj * h;
          return at(du);
        };
        const double hij =
            (corner(1, 1) - corner(1, -1) - corner(-1, 1) + corner(-1, -1)) / (4 * h * h);
        r.hessian_scaled[i][j] = r.hessian_scaled[j][i] = hij;
      }
    }
  }
}

// One-parameter profile about the optimum (may leave [lo, hi], never the law's range), and the
// relative change that raises J by 10 % from the fit J - J* = b d + c d^2 to it.
void profile_parameter(const std::vector<double>& profile, const std::vector<FitParameter>& params,
                       const std::vector<double>& best, std::size_t j, AnalysisObjective& eval,
                       FitResult& r) {
  ParameterReport& pr = r.parameters[j];
  for (double d : profile) {
    ProfilePoint pp;
    pp.relative_change = d;
    pp.value = best[j] * (1 + d);
    const FitParameter& fp_j = params[j];
    const bool ok = pp.value <= fp_j.law_max && pp.value >= fp_j.law_min;
    if (!ok) {
      pp.objective = kNaN;
    } else {
      std::vector<double> p = best;
      p[j] = pp.value;
      const Evaluation& ev = eval(p);
      pp.objective = ev.objective;
      pp.penalised = ev.penalised;
    }
    pr.profile.push_back(pp);
  }
  // Least squares of J - J* = b d + c d^2 over the usable profile points.
  double s2 = 0, s3 = 0, s4 = 0, t1 = 0, t2 = 0;
  int used = 0;
  for (const ProfilePoint& pp : pr.profile) {
    if (!std::isfinite(pp.objective) || pp.penalised) continue;
    const double d = pp.relative_change, y = pp.objective - r.best.objective;
    s2 += d * d, s3 += d * d * d, s4 += d * d * d * d, t1 += d * y, t2 += d * d * y;
    ++used;
  }
  const double det = s2 * s4 - s3 * s3;
  if (used >= 2 && det > 0) {
    const double c2 = (s2 * t2 - s3 * t1) / det;
    if (c2 > 0 && r.best.objective > 0)
      pr.relative_change_for_10pct_profile = std::sqrt(0.1 * r.best.objective / c2);
  }
}

// What the fit could not deliver: targets not compared at the optimum, the fitted model's failed
// points, an optimiser failure.
void add_fit_shortfalls(const std::vector<ExperimentResult>* best_results, FitResult& r) {
  for (const TargetEvaluation& te : r.best.targets)
    if (!te.compared) r.shortfalls.push_back({"fit target " + te.target + " at the fitted parameters", te.error});
  if (best_results)
    for (const ExperimentResult& er : *best_results)
      for (const CaseResult& cr : er.cases)
        for (const PointResult& p : cr.points)
          if (!p.converged)
            r.shortfalls.push_back({"fitted " + er.experiment.name + "/" + cr.experiment_case->name + " at " +
                                        number_text(p.load) + " N",
                                    p.status});
  if (r.nlopt_result.starts_with("FAILURE")) r.shortfalls.push_back({"optimiser", r.nlopt_result});
}

}  // namespace

FitResult run_fit(const FitRequest& req, std::vector<ExperimentResult>* best_results) {
  const auto t0 = std::chrono::steady_clock::now();
  const AlgorithmName& algorithm = find_algorithm(req.options.algorithm);
  if (req.parameters.empty()) throw InputError("command line", "--param", "", "at least one parameter is needed");
  if (req.options.max_evals < 1)
    throw InputError("command line", "--max-evals", std::to_string(req.options.max_evals), "must be >= 1");
  const std::vector<Target> targets = resolve_targets(req.experiments, req.target_tokens);
  const TargetSet set(req.settings, req.experiments, targets);
  const Model& model = set.base_model();
  check_law_choices(model, req.laws);
  std::vector<FitParameter> params = req.parameters;
  for (FitParameter& p : params) check_fit_parameter(model, req.laws, p);
  check_distinct(params);

  FitResult r;
  r.algorithm = algorithm.name;
  Objective objective(set, model, params, law_choice_edits(model, req.laws));
  const std::size_t n = params.size();
  check_corners_load(req.settings, objective, params);

  // Start.
  std::vector<double> start(n), u0(n);
  for (std::size_t j = 0; j < n; ++j) {
    start[j] = params[j].start;
    u0[j] = (params[j].start - params[j].lo) / (params[j].hi - params[j].lo);
  }
  const std::vector<double> best = optimise(req, algorithm, objective, params, start, u0, r);
  r.best = objective(best);
  r.fitted_edits = objective.edits(best);

  // Analysis.
  AnalysisObjective eval{objective};
  r.parameters = parameter_reports(params, best, u0);
  r.reproduce_laws = reproduce_laws(req, r, model);
  if (req.options.analyse) {
    curvature_analysis(req.options.curvature_step, params, eval, r);
    for (std::size_t j = 0; j < n; ++j) profile_parameter(req.options.profile, params, best, j, eval, r);
  }
  // The fitted model's results (one more run: CSVs and the check that the fit repeats).
  if (best_results) {
    set.evaluate(r.fitted_edits, best_results);
    ++eval.solves;
  }
  r.analysis_evaluations = eval.solves;
  r.penalised_evaluations = objective.penalised;
  r.sweeps = objective.sweeps;
  r.load_points = objective.load_points;
  r.substeps = objective.substeps;
  r.failed_points = objective.failed_points;
  add_fit_shortfalls(best_results, r);
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

namespace {

json evaluation_json(const Evaluation& ev) {
  json t = json::array();
  for (const TargetEvaluation& te : ev.targets) {
    json j = {{"target", te.target}, {"compared", te.compared}, {"scale", te.scale},
              {"term", te.term}, {"points", te.points}, {"failed_points", te.failed_points},
              {"unit", te.unit}};
    if (te.compared) {
      j["rms"] = te.rms, j["max_abs"] = te.max_abs, j["mean"] = te.mean;
      j["overlap_points"] = te.overlap_points;
    } else {
      j["error"] = te.error;
    }
    t.push_back(j);
  }
  return {{"objective", ev.objective}, {"penalised", ev.penalised}, {"targets", t},
          {"sweeps", ev.sweeps}, {"load_points", ev.load_points}, {"substeps", ev.substeps},
          {"failed_points", ev.failed_points}, {"wall_time_s", ev.wall_time_s}};
}

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

}  // namespace

json fit_json(const FitRequest& req, const FitResult& r) {
  json params = json::array();
  for (const ParameterReport& pr : r.parameters) {
    json prof = json::array();
    for (const ProfilePoint& pp : pr.profile)
      prof.push_back({{"relative_change", pp.relative_change}, {"value", pp.value},
                      {"objective", number_or_null(pp.objective)}, {"penalised", pp.penalised}});
    params.push_back({{"name", pr.parameter.label()}, {"law", pr.parameter.law},
                      {"unit", pr.parameter.unit}, {"given", pr.parameter.text},
                      {"start", pr.parameter.start}, {"lo", pr.parameter.lo}, {"hi", pr.parameter.hi},
                      {"fitted", pr.fitted}, {"relative_change_from_start", pr.fitted / pr.parameter.start - 1},
                      {"scaled_start", pr.scaled_start}, {"scaled_fitted", pr.scaled_fitted},
                      {"at_bound", pr.at_bound},
                      {"curvature_scaled", number_or_null(pr.curvature_scaled)},
                      {"curvature", number_or_null(pr.curvature)},
                      {"relative_change_for_10pct_objective", number_or_null(pr.relative_change_for_10pct)},
                      {"relative_change_for_10pct_objective_profile",
                       number_or_null(pr.relative_change_for_10pct_profile)},
                      {"profile", prof}});
  }
  json laws = json::array();
  for (const LawChoice& c : req.laws) laws.push_back(c.text);
  json history = json::array();
  for (const auto& h : r.history) history.push_back(h);
  return {{"format", "footbench-fit-1"},
          {"git_revision", git_revision()},
          {"model", req.settings.model_path().string()},
          {"model_overrides", req.settings.model_overrides},
          {"reference_dir", req.settings.reference_path().string()},
          {"targets", req.target_tokens},
          {"laws", laws},
          {"objective_definition",
           "J = sum over targets of (rms_i / s_i)^2; rms_i = RMS deformation difference at matched "
           "force over the experimental loading branch, s_i = deformation range of that branch; "
           "a target that cannot be compared contributes " + fixed(kPenaltyTerm, 0)},
          {"algorithm", r.algorithm},
          {"options",
           {{"max_evals", req.options.max_evals}, {"xtol_scaled", req.options.xtol_scaled},
            {"ftol_abs", req.options.ftol_abs}, {"initial_step", req.options.initial_step},
            {"seed", req.options.seed}, {"curvature_step", req.options.curvature_step},
            {"profile", req.options.profile}}},
          {"nlopt_result", r.nlopt_result},
          {"parameters", params},
          {"hessian_scaled", r.hessian_scaled},
          {"start", evaluation_json(r.start)},
          {"fitted", evaluation_json(r.best)},
          {"fitted_model_overrides",
           {{"every_case", r.fitted_edits.every_case},
            {"nominal_fascia_cases", r.fitted_edits.nominal_fascia_cases}}},
          {"reproduce_laws", r.reproduce_laws},
          {"evaluations", r.evaluations},
          {"analysis_evaluations", r.analysis_evaluations},
          {"penalised_evaluations", r.penalised_evaluations},
          {"sweeps", r.sweeps},
          {"load_points", r.load_points},
          {"substeps", r.substeps},
          {"failed_points", r.failed_points},
          {"optimiser_time_s", r.optimiser_time_s},
          {"wall_time_s", r.wall_time_s},
          {"history", history},
          {"complete", r.shortfalls.empty()},
          {"shortfalls", shortfalls_json(r.shortfalls)}};
}

std::string fit_markdown(const FitRequest& req, const FitResult& r) {
  std::ostringstream md;
  md << "# footbench fit\n\n";
  md << "Targets:";
  for (const TargetEvaluation& te : r.best.targets) md << " `" << te.target << "`";
  md << ". Algorithm " << r.algorithm << " (NLopt), at most " << req.options.max_evals
     << " evaluations, xtol " << fmt(req.options.xtol_scaled) << " in the scaled parameters, seed "
     << req.options.seed << "; NLopt result: " << r.nlopt_result << ".\n\n";
  const double change = r.start.objective > 0 ? r.best.objective / r.start.objective - 1 : kNaN;
  md << "Objective J = Σ (rms_i / s_i)²: start " << fmt(r.start.objective, 5) << " → fitted "
     << fmt(r.best.objective, 5) << " (" << (std::isfinite(change) ? fixed(100 * change, 1) + " %" : "–")
     << ").\n\n";
  md << "| parameter | law | unit | start | lo | hi | fitted | change | at bound | d²J/du² | Δp/p for +10 % J (curvature) | Δp/p for +10 % J (profile fit) |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ParameterReport& pr : r.parameters) {
    const FitParameter& p = pr.parameter;
    md << "| " << p.label() << " | " << p.law << " | " << p.unit << " | " << fmt(p.start, 6) << " | "
       << fmt(p.lo, 4) << " | " << fmt(p.hi, 4) << " | " << fmt(pr.fitted, 6) << " | "
       << fixed(100 * (pr.fitted / p.start - 1), 2) << " % | " << (pr.at_bound ? "yes" : "no")
       << " | " << fmt(pr.curvature_scaled) << " | "
       << (std::isfinite(pr.relative_change_for_10pct) ? fixed(100 * pr.relative_change_for_10pct, 2) + " %"
                                                       : "–")
       << " | "
       << (std::isfinite(pr.relative_change_for_10pct_profile)
               ? fixed(100 * pr.relative_change_for_10pct_profile, 2) + " %"
               : "–")
       << " |\n";
  }
  md << "\n| target | s_i | unit | start RMS | start max | fitted RMS | fitted max | start term | fitted term | failed points (start / fitted) |\n"
     << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < r.best.targets.size(); ++i) {
    const TargetEvaluation& a = r.start.targets[i];
    const TargetEvaluation& b = r.best.targets[i];
    auto rms = [](const TargetEvaluation& t) { return t.compared ? fixed(t.rms) : "not compared"; };
    auto mx = [](const TargetEvaluation& t) { return t.compared ? fixed(t.max_abs) : "–"; };
    md << "| " << b.target << " | " << fixed(b.scale) << " | " << b.unit << " | " << rms(a) << " | "
       << mx(a) << " | " << rms(b) << " | " << mx(b) << " | " << fmt(a.term) << " | " << fmt(b.term)
       << " | " << a.failed_points << " / " << b.failed_points << " |\n";
  }
  if (!r.parameters.empty() && !r.parameters[0].profile.empty()) {
    md << "\nProfiles (J with one parameter moved from its fitted value, the others fixed):\n\n| parameter |";
    for (const ProfilePoint& pp : r.parameters[0].profile)
      md << " " << (pp.relative_change > 0 ? "+" : "") << fixed(100 * pp.relative_change, 0) << " % |";
    md << " fitted |\n|---|";
    for (std::size_t k = 0; k <= r.parameters[0].profile.size(); ++k) md << "---|";
    md << "\n";
    for (const ParameterReport& pr : r.parameters) {
      md << "| " << pr.parameter.label() << " |";
      for (const ProfilePoint& pp : pr.profile)
        md << " " << fmt(pp.objective) << (pp.penalised ? " (penalised)" : "") << " |";
      md << " " << fmt(r.best.objective) << " |\n";
    }
  }
  if (!r.hessian_scaled.empty()) {
    md << "\nSecond derivatives d²J/du_i du_j (scaled parameters):\n\n";
    for (const auto& row : r.hessian_scaled) {
      md << "    ";
      for (double v : row) md << fmt(v) << "  ";
      md << "\n";
    }
  }
  md << "\nCost: " << r.evaluations << " objective evaluations by the optimiser + "
     << r.analysis_evaluations << " for the analysis; " << r.sweeps << " equilibrium sweeps, "
     << r.load_points << " load points solved (+ " << r.substeps << " bisection sub-steps), "
     << r.failed_points << " failed points, " << r.penalised_evaluations
     << " penalised evaluations; optimiser " << fixed(r.optimiser_time_s, 1) << " s, total "
     << fixed(r.wall_time_s, 1) << " s.\n";
  if (!r.reproduce_laws.empty()) {
    md << "\nThe fitted model, compared with every experiment: `footbench validate";
    for (const std::string& l : r.reproduce_laws) md << " --law " << l;
    md << "`\n";
  }
  return md.str();
}

void write_fit(const std::filesystem::path& dir, const FitRequest& req, const FitResult& r,
               const std::vector<ExperimentResult>& best_results) {
  std::filesystem::create_directories(dir);
  write_output_file(dir / "fit.md", fit_markdown(req, r) + shortfalls_markdown(r.shortfalls));
  write_output_file(dir / "fit.json", json_file_text(fit_json(req, r)));
  for (const ExperimentResult& er : best_results) write_case_csvs(er, dir / "fitted");
}

}  // namespace footbench::fit
