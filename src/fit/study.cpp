#include "fit/study.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <set>

#include "io/input_error.hpp"
#include "io/toml_reader.hpp"
#include "model/load_model.hpp"
#include "report/report.hpp"

namespace footbench::fit {
namespace {

constexpr const char* kCommandLine = "command line";

std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

}  // namespace

std::filesystem::path StudySettings::model_path() const {
  return model_file.empty() ? default_model_path() : model_file;
}

std::filesystem::path StudySettings::reference_path() const {
  return reference_dir.empty() ? default_reference_data_dir() : reference_dir;
}

RunSettings StudySettings::run_settings() const {
  RunSettings r;
  r.model_file = model_path();
  r.model_overrides = model_overrides;
  r.solve = solve;
  r.threads = threads;
  return r;
}

Model load_edited_model(const StudySettings& settings, const ModelEdits& edits) {
  std::vector<std::string> o = settings.model_overrides;
  o.insert(o.end(), edits.every_case.begin(), edits.every_case.end());
  o.insert(o.end(), edits.nominal_fascia_cases.begin(), edits.nominal_fascia_cases.end());
  return load_model(settings.model_path(), o);
}

CandidateLaws check_candidate_laws(const StudySettings& settings, const std::vector<LawChoice>& laws) {
  const Model base = load_model(settings.model_path(), settings.model_overrides);
  check_law_choices(base, laws);
  CandidateLaws c;
  c.edits = law_choice_edits(base, laws);
  load_edited_model(settings, c.edits);
  c.nominal_fascia_law = base.plantar_fascia() ? base.plantar_fascia()->law_spec.name : "";
  return c;
}

std::vector<std::filesystem::path> experiment_files(const std::vector<std::string>& names) {
  std::vector<std::string> list = names;
  if (list.empty()) list = {"ker1987", "yawar2021", "welte2018"};
  std::vector<std::filesystem::path> out;
  for (const std::string& n : list) {
    if (n.ends_with(".toml")) {
      out.emplace_back(n);
      continue;
    }
    const std::filesystem::path p = experiment_path(n);
    if (!std::filesystem::exists(p))
      throw InputError(kCommandLine, "--experiments", quote(n),
                       "no experiment of that name in " + default_experiments_dir().string() +
                           " (ker1987, yawar2021, welte2018 or a .toml file)");
    out.push_back(p);
  }
  return out;
}

std::vector<Target> resolve_targets(const std::vector<Experiment>& experiments,
                                    const std::vector<std::string>& tokens) {
  const std::string key = "--target";
  std::vector<Target> out;
  auto make = [&](const Experiment& e, const ExperimentCase& c, const std::string& token) {
    if (c.reference == "none")
      throw InputError(kCommandLine, key, quote(token),
                       "case " + e.name + "/" + c.name + " has no reference curve to fit to");
    Target t{token, e.name, c.name, c.reference};
    for (const Target& o : out)
      if (o.label() == t.label())
        throw InputError(kCommandLine, key, quote(token), "target " + t.label() + " given twice");
    out.push_back(t);
  };
  for (const std::string& token : tokens) {
    if (token.empty()) throw InputError(kCommandLine, key, "\"\"", "empty target");
    // EXPERIMENT/CASE
    const auto slash = token.find('/');
    if (slash != std::string::npos) {
      const std::string en = token.substr(0, slash), cn = token.substr(slash + 1);
      const Experiment* e = nullptr;
      for (const Experiment& x : experiments)
        if (x.name == en) e = &x;
      if (!e) {
        std::string names;
        for (const Experiment& x : experiments) names += (names.empty() ? "" : ", ") + x.name;
        throw InputError(kCommandLine, key, quote(token),
                         "unknown experiment \"" + en + "\" (known: " + names + ")");
      }
      const ExperimentCase* c = e->find_case(cn);
      if (!c) {
        std::string names;
        for (const ExperimentCase& x : e->cases) names += (names.empty() ? "" : ", ") + x.name;
        throw InputError(kCommandLine, key, quote(token),
                         "experiment " + en + " has no case \"" + cn + "\" (cases: " + names + ")");
      }
      make(*e, *c, token);
      continue;
    }
    // A case name in exactly one experiment.
    std::vector<std::pair<const Experiment*, const ExperimentCase*>> found;
    for (const Experiment& e : experiments)
      if (const ExperimentCase* c = e.find_case(token)) found.emplace_back(&e, c);
    if (found.size() > 1)
      throw InputError(kCommandLine, key, quote(token),
                       "case name found in several experiments; write EXPERIMENT/CASE");
    if (found.size() == 1) {
      make(*found[0].first, *found[0].second, token);
      continue;
    }
    // A reference curve: the first case compared with it.
    bool done = false;
    for (const Experiment& e : experiments) {
      for (const ExperimentCase& c : e.cases)
        if (c.reference == token) {
          make(e, c, token);
          done = true;
          break;
        }
      if (done) break;
    }
    if (!done) {
      std::string known;
      for (const Experiment& e : experiments)
        for (const ExperimentCase& c : e.cases)
          if (c.reference != "none") known += (known.empty() ? "" : ", ") + e.name + "/" + c.name;
      throw InputError(kCommandLine, key, quote(token),
                       "no case or reference curve of that name (cases with a curve: " + known + ")");
    }
  }
  if (out.empty()) throw InputError(kCommandLine, key, "", "at least one target is needed");
  return out;
}

Experiment reduce_to_targets(const Experiment& e, const std::vector<Target>& targets) {
  std::set<std::string> keep;
  for (const Target& t : targets)
    if (t.experiment == e.name) keep.insert(t.case_name);
  // Dependencies: the displacement reference case, the whole normalisation group.
  for (bool grew = true; grew;) {
    grew = false;
    for (const ExperimentCase& c : e.cases) {
      if (!keep.count(c.name)) continue;
      if (!c.displacement_reference_case.empty() && keep.insert(c.displacement_reference_case).second)
        grew = true;
      if (!c.normalisation_group.empty())
        for (const ExperimentCase& o : e.cases)
          if (o.normalisation_group == c.normalisation_group && keep.insert(o.name).second) grew = true;
    }
  }
  Experiment r = e;
  r.cases.clear();
  for (const ExperimentCase& c : e.cases)
    if (keep.count(c.name)) r.cases.push_back(c);
  return r;
}

TargetSet::TargetSet(const StudySettings& settings, const std::vector<Experiment>& experiments,
                     const std::vector<Target>& targets)
    : settings_(settings), targets_(targets) {
  base_model_ = std::make_shared<const Model>(
      load_model(settings_.model_path(), settings_.model_overrides));
  nominal_fascia_law_ = base_model_->plantar_fascia() ? base_model_->plantar_fascia()->law_spec.name : "";
  for (const Experiment& e : experiments) {
    bool used = false;
    for (const Target& t : targets_) used |= t.experiment == e.name;
    if (used) reduced_.push_back(reduce_to_targets(e, targets_));
  }
  for (const Target& t : targets_) {
    ForceDeformationCurve c =
        find_loading_reference(settings_.reference_path(), t.reference).loading_branch();
    const auto [lo, hi] = std::minmax_element(c.deformation.begin(), c.deformation.end());
    const double s = *hi - *lo;
    if (!(s > 0))
      throw InputError(t.reference, "loading branch", "",
                       "deformation range must be > 0 to normalise the objective");
    experimental_.push_back(std::move(c));
    scale_.push_back(s);
  }
}

Evaluation TargetSet::evaluate(const ModelEdits& edits, std::vector<ExperimentResult>* results) const {
  const auto t0 = std::chrono::steady_clock::now();
  Evaluation ev;
  ev.targets.resize(targets_.size());
  for (std::size_t i = 0; i < targets_.size(); ++i) {
    ev.targets[i].target = targets_[i].label();
    ev.targets[i].scale = scale_[i];
    ev.targets[i].unit = experimental_[i].deformation_unit;
  }
  const RunSettings rs = settings_.run_settings();
  if (results) results->clear();
  for (const Experiment& base : reduced_) {
    std::string error;
    ExperimentResult er;
    try {
      er = run_experiment(apply_edits(base, nominal_fascia_law_, edits), rs);
    } catch (const std::exception& e) {
      error = e.what();
    }
    for (const CaseResult& cr : er.cases) {
      ++ev.sweeps;
      ev.load_points += static_cast<int>(cr.points.size());
      ev.failed_points += static_cast<int>(cr.points.size()) - cr.converged_count();
      for (const PointResult& p : cr.points) ev.substeps += p.substeps;
    }
    for (std::size_t i = 0; i < targets_.size(); ++i) {
      if (targets_[i].experiment != base.name) continue;
      TargetEvaluation& te = ev.targets[i];
      try {
        if (!error.empty()) throw std::runtime_error(error);
        const CaseResult* cr = er.find_case(targets_[i].case_name);
        te.points = static_cast<int>(cr->points.size());
        te.failed_points = te.points - cr->converged_count();
        const LoadingBranchAgreement a = compare_loading_branch(simulated_curve(er, *cr), experimental_[i]);
        te.compared = true;
        te.rms = a.rms, te.max_abs = a.max_abs, te.mean = a.mean;
        te.overlap_points = a.overlap_points;
        te.term = (a.rms / te.scale) * (a.rms / te.scale);
      } catch (const std::exception& e) {
        te.compared = false;
        te.error = e.what();
        te.term = kPenaltyTerm;
        ev.penalised = true;
      }
    }
    if (results && error.empty()) results->push_back(std::move(er));
  }
  for (const TargetEvaluation& te : ev.targets) ev.objective += te.term;
  ev.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return ev;
}

std::filesystem::path write_synthetic_reference(const std::filesystem::path& dir,
                                                const std::string& curve_id,
                                                const std::string& experiment,
                                                const ForceDeformationCurve& curve,
                                                const std::string& provenance,
                                                double body_weight_N) {
  std::vector<double> f, d;
  for (std::size_t i = 0; i < curve.force.size(); ++i) {
    if (!d.empty() && (curve.deformation[i] < d.back() || curve.force[i] <= f.back())) continue;
    f.push_back(curve.force[i]);
    d.push_back(curve.deformation[i]);
  }
  if (f.size() < 2)
    throw InputError(curve.name, "curve", "", "a synthetic reference needs >= 2 increasing points");
  const std::string u = curve.deformation_unit, fu = curve.force_unit;
  const std::string id = curve_id + "_loading";
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / (id + ".csv");
  std::ofstream out(file, std::ios::binary);
  if (!out) throw InputError(file.string(), "file", "", "cannot be opened for writing");
  out << "# format: footbench-reference-1\n"
      << "# id: " << id << "\n"
      << "# curve: " << curve_id << "\n"
      << "# experiment: " << experiment << "\n"
      << "# source: synthetic: simulated by footbench (" << provenance << ")\n"
      << "# digitised_from: none: written by fit::write_synthetic_reference\n"
      << "# source_series: 1\n"
      << "# figure: none (synthetic curve)\n"
      << "# condition: " << curve.name << "\n"
      << "# branch: loading\n"
      << "# x_column: deformation_" << u << "\n"
      << "# x_description: simulated deformation (" << u << ") as the report compares it\n"
      << "# y_column: force_" << fu << "\n"
      << "# y_description: simulated force (" << fu << ") as the report compares it\n"
      << "# force_scale: 1\n"
      << "# deformation_scale: 1\n"
      << "# deformation_offset_" << u << ": 0\n"
      << "# scaling_source: none: synthetic curve, written as compared\n";
  if (fu == "bw") out << "# body_weight_N: " << number(body_weight_N) << "\n";
  out << "# model_quantity: the measure of case " << curve.name << "\n"
      << "# points: " << f.size() << "\n"
      << "# tolerance_rms_" << u << ": TBD\n"
      << "# tolerance_max_" << u << ": TBD\n"
      << "# tolerance_reason: TBD: synthetic curve\n"
      << "deformation_" << u << ",force_" << fu << "\n";
  char buf[64];
  for (std::size_t i = 0; i < f.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.17g,%.17g\n", d[i], f[i]);
    out << buf;
  }
  return file;
}

}  // namespace footbench::fit
