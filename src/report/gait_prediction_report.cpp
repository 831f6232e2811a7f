#include "report/gait_prediction_report.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <iomanip>
#include <numbers>
#include <sstream>
#include <thread>

#include "io/output_dir.hpp"
#include "io/sha256.hpp"
#include "io/storage.hpp"
#include "ocp/iterate_file.hpp"
#include "ocp/progress.hpp"
#include "ocp/radau.hpp"
#include "gait/gait_metrics.hpp"
#include "predict/gait_quantities.hpp"
#include "report/gait_analysis_report.hpp"
#include "util/git_revision.hpp"
#include "report/opensim_export.hpp"

namespace footbench {
namespace {

using nlohmann::json;
constexpr double kDeg = 180.0 / std::numbers::pi;

StorageTable make_table(const std::string& name, const Eigen::VectorXd& time,
                        std::vector<std::string> labels, std::vector<Eigen::VectorXd> columns) {
  StorageTable t;
  t.name = name;
  t.in_degrees = false;
  t.columns = {"time"};
  t.columns.insert(t.columns.end(), labels.begin(), labels.end());
  t.data.resize(time.size(), static_cast<Eigen::Index>(columns.size() + 1));
  t.data.col(0) = time;
  for (std::size_t k = 0; k < columns.size(); ++k) t.data.col(static_cast<Eigen::Index>(k + 1)) = columns[k];
  return t;
}

// A coordinate's column by name (-1 when the model has none).
int coordinate(const Model& m, const std::string& name) { return m.coordinate_index(name); }

double max_of(const Eigen::VectorXd& v) { return v.size() ? v.maxCoeff() : 0.0; }

json nullable(int c, double v) { return c < 0 ? json(nullptr) : json(v); }

json ipopt_options_json(const ocp::IpoptOptionList& options) {
  json j = json::object();
  for (const auto& [name, value] : options) std::visit([&, &n = name](const auto& v) { j[n] = v; }, value);
  return j;
}

json named_values(const std::vector<ocp::SolveResult::NamedValue>& values) {
  json list = json::array();
  for (const ocp::SolveResult::NamedValue& e : values)
    list.push_back({{"where", e.where}, {"value", e.value}});
  return list;
}

json termination_tests(const std::vector<ocp::SolveResult::TerminationTest>& tests) {
  json list = json::array();
  for (const ocp::SolveResult::TerminationTest& t : tests)
    list.push_back({{"option", t.option}, {"measure", t.measure}, {"value", t.value},
                    {"tolerance", t.tolerance}, {"met", t.met}});
  return list;
}

std::string now_utc() {
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return stamp;
}

}  // namespace

CollocationCycle collocation_cycle(const GaitOcp& ocp, const GaitTrajectories& h, const GaitCycle& cycle) {
  const Model& m = ocp.model();
  const GaitSymmetry& sym = ocp.symmetry();
  const int N = h.N;
  const int fwd = m.coordinate_index(ocp.settings().bounds.forward_coordinate);
  const double d = fwd >= 0 ? h.q_mesh(N, fwd) - h.q_mesh(0, fwd) : 0.0;
  const Eigen::Index nq = h.q_mesh.cols(), na = h.a_mesh.cols(), rows = 6 * static_cast<Eigen::Index>(N);
  const std::vector<double>& tau = ocp::radau3().tau;
  const double step = h.final_time / N;
  // Half cycle: per interval its mesh point and collocation points 1 and 2.
  Eigen::MatrixXd q(rows, nq), a(rows, na);
  Eigen::VectorXd time(rows);
  for (int k = 0; k < N; ++k)
    for (int r = 0; r < 3; ++r) {
      const Eigen::Index i = 3 * k + r;
      time[i] = step * (k + tau[static_cast<std::size_t>(r)]);
      time[i + 3 * N] = time[i] + h.final_time;
      q.row(i) = r == 0 ? h.q_mesh.row(k) : h.q_col.row(3 * k + r - 1);
      a.row(i) = r == 0 ? h.a_mesh.row(k) : h.a_col.row(3 * k + r - 1);
    }
  // Second half: the mirror image (the rule of mirror_half_cycle, predict/gait_prediction.hpp).
  for (Eigen::Index i = 0; i < 3 * N; ++i) {
    for (Eigen::Index c = 0; c < nq; ++c) {
      const int pc = sym.partner[static_cast<std::size_t>(c)];
      switch (sym.kind[static_cast<std::size_t>(c)]) {
        case Symmetry::kSwap: q(i + 3 * N, c) = q(i, pc); break;
        case Symmetry::kSame: q(i + 3 * N, c) = q(i, c); break;
        case Symmetry::kOpposite: q(i + 3 * N, c) = -q(i, c); break;
        case Symmetry::kForward: q(i + 3 * N, c) = q(i, c) + (c == fwd ? d : 0.0); break;
      }
    }
    for (Eigen::Index k = 0; k < na; ++k) a(i + 3 * N, k) = a(i, sym.muscle_partner[static_cast<std::size_t>(k)]);
  }
  // Started where the cycle starts (start_cycle_at): rotated by 3 rows per mesh row; the times
  // repeat every interval, so they stay.
  const Eigen::Index shift = 3 * static_cast<Eigen::Index>(cycle.shifted_by);
  CollocationCycle out;
  out.time = time;
  out.q.resize(rows, nq);
  out.a.resize(rows, na);
  for (Eigen::Index i = 0; i < rows; ++i) {
    out.q.row(i) = q.row((i + shift) % rows);
    out.a.row(i) = a.row((i + shift) % rows);
  }
  if (fwd >= 0) {
    for (Eigen::Index i = rows - shift; i < rows; ++i) out.q(i, fwd) += cycle.stride_length_m;
    out.q.col(fwd).array() -= out.q(0, fwd);
  }
  return out;
}

namespace {

// The solve: IPOPT's outcome, timings and settings as run, the guess and the NLP's size.
json solve_json(const GaitPrediction& p, const GaitRun& run) {
  const ocp::SolveResult& s = p.solve;
  const int threads = run.threads > 0 ? run.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return {
      {"study", p.gait_case.study},
      {"case", p.gait_case.name},
      {"description", p.gait_case.description},
      {"model", p.gait_case.model_file.string()},
      {"converged", s.converged},
      {"stopped", s.stopped},
      {"ipopt_status", s.status},
      {"ipopt_status_code", s.ipopt_status},
      {"iterate", s.converged ? "solution" : "last iterate (NOT converged): " + s.x_source},
      {"iterations", s.iterations},
      {"solve_time_s", s.solve_time_s},
      {"evaluation_time_s", s.evaluation_time_s},
      {"ipopt_time_s", s.ipopt_time_s},
      {"linear_algebra_time_s", s.linear_algebra_time_s},
      {"callback_time_s", s.callback_time_s},
      {"setup_time_s", p.setup_time_s},
      {"postprocess_time_s", p.postprocess_time_s},
      {"evaluations",
       {{"objective", s.evaluations.objective.calls}, {"gradient", s.evaluations.gradient.calls},
        {"constraints", s.evaluations.constraints.calls}, {"jacobian", s.evaluations.jacobian.calls},
        {"objective_s", s.evaluations.objective.seconds}, {"gradient_s", s.evaluations.gradient.seconds},
        {"constraints_s", s.evaluations.constraints.seconds},
        {"jacobian_s", s.evaluations.jacobian.seconds}, {"hessian", s.evaluations.hessian.calls},
        {"hessian_s", s.evaluations.hessian.seconds}}},
      {"hessian", s.hessian == ocp::HessianMode::kExact
                      ? "finite_difference (exact Jacobian differenced along the structure)"
                  : s.hessian == ocp::HessianMode::kLimitedMemoryNonlinear
                      ? "limited-memory (L-BFGS) over the " + std::to_string(p.ocp->nonlinear_variables()->size()) +
                            " variables that enter nonlinearly"
                      : std::string("limited-memory (L-BFGS)")},
      {"largest_dual_infeasibility", named_values(s.largest_dual_infeasibility)},
      {"largest_constraint_violation", named_values(s.largest_constraint_violation)},
      {"termination_tests", termination_tests(s.termination_tests)},
      {"objective_scaling", s.objective_scaling},
      {"linear_solver_ordering", s.ordering},
      {"limited_memory_aug_solver", s.limited_memory_aug_solver},
      {"ipopt_options", ipopt_options_json(p.gait_case.ipopt_options)},
      {"reproducible", ocp::mumps_ordering_is_deterministic(s.ordering)},
      {"threads", threads},
      {"blas_threads", ocp::blas_threads()},
      {"heap_keeps_freed_memory", ocp::heap_keeps_freed_memory()},
      {"guess", p.guess_description},
      {"mesh_intervals", p.half.N},
      {"variables", p.ocp->num_variables()},
      {"hessian_directions", p.ocp->hessian_directions()},
      {"constraints", p.ocp->num_constraints()},
      {"equalities", p.ocp->num_equalities()},
      {"inequalities", p.ocp->num_inequalities()},
      {"objective", s.objective},
      {"constraint_violation", s.constraint_violation}};
}

// The gait: the objective's terms, stride, stance, loads and the foot's peak figures.
json gait_json(const GaitPrediction& p) {
  const Model& m = *p.model;
  const GaitCycle& c = p.cycle;
  const GaitAnalysis& a = p.analysis;
  const int rows = static_cast<int>(c.time.size());
  const double mass = p.body_mass_kg;
  // Stance rows of the right foot (the analysis's rule).
  std::vector<bool> stance_r(static_cast<std::size_t>(rows));
  for (int i = 0; i < rows; ++i)
    stance_r[static_cast<std::size_t>(i)] = a.samples[static_cast<std::size_t>(i)].feet[0].force.y() > a.stance_threshold_N;
  const int ankle = coordinate(m, "ankle_angle_r"), mtp = coordinate(m, "mtp_angle_r"),
            mtj = coordinate(m, "mtj_angle_r");
  double peak_df = -HUGE_VAL;
  for (int i = 0; i < rows && ankle >= 0; ++i)
    if (stance_r[static_cast<std::size_t>(i)]) peak_df = std::max(peak_df, c.q(i, ankle) * kDeg);
  const bool mtj_free = mtj >= 0 && !m.coordinates[static_cast<std::size_t>(mtj)].locked;
  double peak_ankle_power = 0;
  for (int i = 0; i < rows && ankle >= 0; ++i)
    peak_ankle_power = std::max(peak_ankle_power,
                                a.samples[static_cast<std::size_t>(i)].tau_id[static_cast<std::size_t>(ankle)] * c.qdot(i, ankle) / mass);
  const double d = c.stride_length_m / 2, tf = c.stride_time_s / 2;
  const ObjectiveTerms& t = p.terms;
  const double J = t.total();
  json terms = json::object();
  for (const ObjectiveTerms::Term& term : t.terms) terms[term.name] = term.value;
  json shares = json::object();
  for (auto& [k, v] : terms.items()) shares[k] = J != 0 ? 100.0 * v.get<double>() / J : 0.0;
  return {
      {"objective_terms", terms},
      {"objective_terms_percent", shares},
      {"target_speed_m_per_s", p.gait_case.ocp.speed},
      {"half_cycle_time_s", tf},
      {"stride_time_s", c.stride_time_s},
      {"stride_length_m", c.stride_length_m},
      {"speed_m_per_s", tf > 0 ? d / tf : 0.0},
      {"cadence_steps_per_min", c.stride_time_s > 0 ? 120.0 / c.stride_time_s : 0.0},
      {"stance_percent_r", a.stance_percent[0]},
      {"stance_percent_l", a.stance_percent[1]},
      {"stance_threshold_N", a.stance_threshold_N},
      {"initial_contact_foot", c.initial_contact_foot},
      {"body_mass_kg", mass},
      {"mean_vertical_grf_N", a.mean_vertical_grf_N},
      {"mean_vertical_grf_bw", a.mean_vertical_grf_N / a.body_weight_N},
      {"pelvis_residual_rms_N", a.pelvis_residual_rms_N},
      {"cost_of_transport_J_per_kg_m", p.cost_of_transport},
      {"cot_predsim_J_per_kg_m", p.cost_of_transport_predsim},
      {"peak_ankle_dorsiflexion_stance_deg", nullable(ankle, peak_df)},
      {"peak_mtp_extension_deg", nullable(mtp, mtp >= 0 ? max_of(c.q.col(mtp)) * kDeg : 0.0)},
      {"midtarsal_range_deg",
       mtj_free ? json((c.q.col(mtj).maxCoeff() - c.q.col(mtj).minCoeff()) * kDeg) : json(nullptr)},
      {"peak_plantar_fascia_force_N",
       p.model->plantar_fasciae.empty() ? json(nullptr) : json(a.peak_plantar_fascia_force_N)},  // none: null
      {"peak_ankle_power_W_per_kg", nullable(ankle, peak_ankle_power)}};
}

}  // namespace

json gait_prediction_json(const GaitPrediction& p, const GaitRun& run) {
  const ocp::SolveResult& s = p.solve;
  json j = solve_json(p, run);
  j.update(gait_json(p));
  j["model_overrides"] = p.gait_case.command_line_overrides;
  j["laws"] = p.gait_case.laws;
  j["git_revision"] = git_revision();
  j["gait_quantities"] = gait_prediction_quantities(p);  // the paper's per-case quantities (gait/gait_metrics.hpp)
  // Solved first at a coarser mesh: that stage, and the whole from the guess.
  if (const std::optional<CoarseStage>& st = run.coarse_stage) {
    j["coarse_stage"] = {{"mesh_intervals", st->mesh_intervals}, {"converged", st->converged},
                         {"ipopt_status", st->status},       {"iterations", st->iterations},
                         {"solve_time_s", st->solve_time_s},  {"objective", st->objective},
                         {"folder", st->folder.string()}};
    j["total_iterations"] = st->iterations + s.iterations;
    j["total_solve_time_s"] = st->solve_time_s + s.solve_time_s;
  }
  return j;
}

std::string gait_prediction_markdown(const json& r) {
  std::ostringstream s;
  const auto num = [&](const char* key, int digits) {
    std::ostringstream v;
    if (r.contains(key) && r[key].is_number())
      v << std::fixed << std::setprecision(digits) << r[key].get<double>();
    else
      v << "n/a";
    return v.str();
  };
  s << "# gait predict " << r["study"].get<std::string>() << "/" << r["case"].get<std::string>() << "\n\n";
  s << r["description"].get<std::string>() << "\n\n";
  s << (r["converged"].get<bool>() ? "**Converged**" : "**NOT converged**") << ": IPOPT "
    << r["ipopt_status"].get<std::string>() << ", " << r["iterations"].get<int>() << " iterations, "
    << num("solve_time_s", 1) << " s (evaluations " << num("evaluation_time_s", 1) << " s, IPOPT "
    << num("ipopt_time_s", 1) << " s, of which linear systems " << num("linear_algebra_time_s", 1) << " s); "
    << r["hessian"].get<std::string>()
    << (r.value("limited_memory_aug_solver", std::string()).empty()
            ? std::string()
            : " (its linear systems: " + r["limited_memory_aug_solver"].get<std::string>() + ")")
    << "; MUMPS ordering "
    << r.value("linear_solver_ordering", std::string("?"))
    << (r.value("reproducible", false) ? " (reproducible)" : " (not reproducible from run to run)") << "; guess: "
    << r["guess"].get<std::string>() << ".\n\n";
  if (r.contains("coarse_stage")) {
    const json& st = r["coarse_stage"];
    const auto seconds = [](double v) {
      std::ostringstream t;
      t << std::fixed << std::setprecision(1) << v;
      return t.str();
    };
    s << "Started from the solution at " << st["mesh_intervals"].get<int>() << " mesh intervals ("
      << (st["converged"].get<bool>() ? "converged" : "NOT converged") << ", " << st["iterations"].get<int>()
      << " iterations, " << seconds(st["solve_time_s"].get<double>()) << " s, in `"
      << st["folder"].get<std::string>() << "`): from the guess, " << r["total_iterations"].get<int>()
      << " iterations and " << seconds(r["total_solve_time_s"].get<double>()) << " s in all.\n\n";
  }
  if (r.contains("ipopt_options") && !r["ipopt_options"].empty())
    s << "IPOPT options beyond footbench's: `" << r["ipopt_options"].dump() << "`.\n\n";
  s << "| quantity | value |\n|---|---|\n";
  const std::vector<std::pair<const char*, int>> rows = {
      {"objective", 4}, {"constraint_violation", 10}, {"stride_time_s", 4}, {"stride_length_m", 4},
      {"speed_m_per_s", 4}, {"stance_percent_r", 1}, {"stance_percent_l", 1},
      {"cost_of_transport_J_per_kg_m", 3}, {"cot_predsim_J_per_kg_m", 3},
      {"mean_vertical_grf_bw", 4}, {"peak_ankle_dorsiflexion_stance_deg", 1},
      {"peak_mtp_extension_deg", 1}, {"midtarsal_range_deg", 1}, {"peak_plantar_fascia_force_N", 0},
      {"peak_ankle_power_W_per_kg", 2}};
  for (const auto& [k, d] : rows) s << "| `" << k << "` | " << num(k, d) << " |\n";
  s << "\n## Objective terms (per metre walked)\n\n| term | value | share (%) |\n|---|---|---|\n";
  for (auto& [k, v] : r["objective_terms"].items()) {
    std::ostringstream line;
    line << std::setprecision(6) << v.get<double>() << " | " << std::fixed << std::setprecision(1)
         << r["objective_terms_percent"][k].get<double>();
    s << "| " << k << " | " << line.str() << " |\n";
  }
  const auto named = [&](const char* key, const char* title) {
    if (r["converged"].get<bool>() || !r.contains(key) || r[key].empty()) return;
    s << "\n## " << title << "\n\n| value | where |\n|---|---|\n";
    for (const json& e : r[key])
      s << "| " << std::setprecision(4) << e["value"].get<double>() << " | " << e["where"].get<std::string>()
        << " |\n";
  };
  if (!r["converged"].get<bool>() && r.contains("termination_tests") && !r["termination_tests"].empty()) {
    s << "\n## IPOPT's termination tests at the last iterate\n\nIPOPT stops as converged only when all "
         "four are met; the unscaled dual infeasibility and complementarity are the scaled ones over "
         "the objective's scaling factor, "
      << std::setprecision(4) << r.value("objective_scaling", 1.0)
      << ".\n\n| option | measure | value | tolerance | met |\n|---|---|---|---|---|\n";
    for (const json& t : r["termination_tests"])
      s << "| `" << t["option"].get<std::string>() << "` | " << t["measure"].get<std::string>() << " | "
        << std::setprecision(4) << t["value"].get<double>() << " | " << t["tolerance"].get<double>() << " | "
        << (t["met"].get<bool>() ? "yes" : "**no**") << " |\n";
  }
  named("largest_dual_infeasibility", "Largest dual infeasibility at the last iteration (IPOPT's scaled problem)");
  named("largest_constraint_violation", "Largest constraint violations (unscaled)");
  s << "\nNLP: " << r["variables"].get<int>() << " variables, " << r["equalities"].get<int>()
    << " equalities, " << r["inequalities"].get<int>() << " inequalities, "
    << r["mesh_intervals"].get<int>() << " mesh intervals (Radau IIA, degree 3)";
  if (r.value("hessian_directions", 0) > 0)
    s << "; Hessian by differences along " << r["hessian_directions"].get<int>() << " directions";
  s << ".\n";
  s << "The cycle starts at initial contact of the " << r["initial_contact_foot"].get<std::string>()
    << " foot (vertical GRF >= " << num("stance_threshold_N", 1) << " N).\n";
  return s.str();
}

namespace {

// gait.mot: coordinates (degrees for rotations) and activations at every collocation point.
void write_collocation_mot(const std::filesystem::path& dir, const GaitPrediction& p) {
  const Model& m = *p.model;
  const CollocationCycle cc = collocation_cycle(*p.ocp, p.half, p.cycle);
  StorageTable t;
  t.name = p.gait_case.label();
  t.in_degrees = true;
  t.columns = {"time"};
  for (const Coordinate& co : m.coordinates) t.columns.push_back(co.name);
  for (const Muscle& mu : m.muscles) t.columns.push_back(mu.name + "/activation");
  t.data.resize(cc.time.size(), static_cast<Eigen::Index>(t.columns.size()));
  t.data.col(0) = cc.time;
  for (std::size_t k = 0; k < m.coordinates.size(); ++k)
    t.data.col(static_cast<Eigen::Index>(k + 1)) =
        cc.q.col(static_cast<Eigen::Index>(k)) * (m.coordinates[k].is_translation ? 1.0 : kDeg);
  for (std::size_t k = 0; k < m.muscles.size(); ++k)
    t.data.col(static_cast<Eigen::Index>(1 + m.coordinates.size() + k)) = cc.a.col(static_cast<Eigen::Index>(k));
  t.description.push_back(std::string("footbench gait predict: ") +
                          (p.converged() ? "converged solution" : "NOT CONVERGED (last iterate)") +
                          "; full cycle from right initial contact, at every mesh and Radau collocation point");
  write_storage(dir / "gait.mot", t);
}

// OpenSim's InverseDynamicsTool setup for gait.mot (report/opensim_export.hpp).
void write_opensim_setup(const std::filesystem::path& dir, const GaitPrediction& p) {
  const GaitCycle& c = p.cycle;
  InverseDynamicsSetup setup;
  const std::optional<OsimSource> osim = osim_source_of(p.gait_case.model_file);
  setup.model_file = osim ? osim->file_name() : p.gait_case.model_file.filename().replace_extension(".osim").string();
  if (osim) setup.forces_to_exclude = osim->forces_to_exclude;
  setup.coordinates_file = "gait.mot";
  setup.external_loads_file = "grf_external_loads.xml";
  setup.start_time = c.time.size() ? c.time[0] : 0.0;
  setup.end_time = c.time.size() ? c.time[c.time.size() - 1] : 0.0;
  write_output_file(dir / "opensim_id_setup.xml", inverse_dynamics_setup_xml(setup));
}

// activations.sto: muscles' activations and excitations, then the actuators'.
void write_activations(const std::filesystem::path& dir, const GaitPrediction& p) {
  const Model& m = *p.model;
  const GaitCycle& c = p.cycle;
  std::vector<std::string> labels;
  std::vector<Eigen::VectorXd> cols;
  for (std::size_t k = 0; k < m.muscles.size(); ++k) {
    labels.push_back(m.muscles[k].name + "/activation");
    cols.push_back(c.a.col(static_cast<Eigen::Index>(k)));
    labels.push_back(m.muscles[k].name + "/excitation");
    cols.push_back(c.excitation.col(static_cast<Eigen::Index>(k)));
  }
  for (std::size_t k = 0; k < m.actuators.size(); ++k) {
    labels.push_back(m.actuators[k].name + "/activation");
    cols.push_back(c.a_act.col(static_cast<Eigen::Index>(k)));
    labels.push_back(m.actuators[k].name + "/excitation");
    cols.push_back(c.e_act.col(static_cast<Eigen::Index>(k)));
  }
  StorageTable t = make_table("activations", c.time, labels, cols);
  t.description.push_back("units: 1; excitation from the activation rate by Raasch's model (De Groote et al. 2016)");
  write_storage(dir / "activations.sto", t);
}

// tendon_forces.sto: normalised and in N.
void write_tendon_forces(const std::filesystem::path& dir, const GaitPrediction& p) {
  const Model& m = *p.model;
  const GaitCycle& c = p.cycle;
  std::vector<std::string> labels;
  std::vector<Eigen::VectorXd> cols;
  const Eigen::MatrixXd lm = fibre_length_norm(m, c.q, c.fT);
  for (std::size_t k = 0; k < m.muscles.size(); ++k) {
    const auto col = static_cast<Eigen::Index>(k);
    labels.push_back(m.muscles[k].name + "/tendon_force_norm");
    cols.push_back(c.fT.col(col));
    labels.push_back(m.muscles[k].name + "/tendon_force_N");
    cols.push_back(c.fT.col(col) * m.muscles[k].hill.max_isometric_force);
    labels.push_back(m.muscles[k].name + "/fibre_length_norm");
    cols.push_back(lm.col(col));
  }
  StorageTable t = make_table("tendon forces", c.time, labels, cols);
  t.description.push_back("fibre_length_norm: fibre length over optimal fibre length, from the path length and "
                          "the tendon force (De Groote et al. 2016)");
  write_storage(dir / "tendon_forces.sto", t);
}

// metabolics.sto: per muscle and the total with the basal rate.
void write_metabolics(const std::filesystem::path& dir, const GaitPrediction& p) {
  const Model& m = *p.model;
  const GaitCycle& c = p.cycle;
  std::vector<std::string> labels;
  std::vector<Eigen::VectorXd> cols;
  for (std::size_t k = 0; k < m.muscles.size(); ++k) {
    labels.push_back(m.muscles[k].name + "/metabolic_rate_W");
    cols.push_back(p.metabolic_W.col(static_cast<Eigen::Index>(k)));
  }
  labels.push_back("total_metabolic_rate_W");
  cols.push_back(p.total_metabolic_W);
  StorageTable t = make_table("metabolics", c.time, labels, cols);
  t.description.push_back("Bhargava et al. 2004 as PredSim smooths it; total with basal 1.2 W/kg");
  write_storage(dir / "metabolics.sto", t);
}

// powers.sto: inverse-dynamics moments (forces) and powers per coordinate.
void write_powers(const std::filesystem::path& dir, const GaitPrediction& p) {
  const Model& m = *p.model;
  const GaitCycle& c = p.cycle;
  const Eigen::Index rows = c.time.size();
  std::vector<std::string> labels;
  std::vector<Eigen::VectorXd> cols;
  for (std::size_t k = 0; k < m.coordinates.size(); ++k) {
    const Coordinate& co = m.coordinates[k];
    Eigen::VectorXd tau(rows), power(rows);
    for (Eigen::Index i = 0; i < rows; ++i) {
      tau[i] = p.analysis.samples[static_cast<std::size_t>(i)].tau_id[k];
      power[i] = tau[i] * c.qdot(i, static_cast<Eigen::Index>(k));
    }
    labels.push_back(co.name + (co.is_translation ? "_force" : "_moment"));
    cols.push_back(tau);
    labels.push_back(co.name + "_power_W");
    cols.push_back(power);
  }
  StorageTable t = make_table("joint moments and powers", c.time, labels, cols);
  t.description.push_back("units: N m (_moment), N (_force), W (_power_W, moment times speed)");
  write_storage(dir / "powers.sto", t);
}

// manifest.json: what made the prediction (the command, the model as edited, the versions).
void write_manifest(const std::filesystem::path& dir, const GaitPrediction& p, const GaitRun& run) {
  json manifest = {{"footbench_version", "0.1.0"},
                   {"git_revision", git_revision()},
                   {"command", run.command_line},
                   {"study", p.gait_case.study},
                   {"case", p.gait_case.name},
                   {"model_file", p.gait_case.model_file.string()},
                   {"model_sha256", p.model->file_sha256},  // of the bytes the model was loaded from
                   {"case_model_edits", p.gait_case.model_overrides},
                   {"model_overrides", p.gait_case.command_line_overrides},
                   {"laws", p.gait_case.laws},
                   {"ipopt_version", ocp::ipopt_version()},
                   {"finished_utc", now_utc()}};
  // The OpenSim model to open gait.mot with (docs/opensim-export.md); the case's model edits and
  // overrides above are not in it.
  if (const std::optional<OsimSource> osim = osim_source_of(p.gait_case.model_file))
    manifest["opensim_model"] = {{"file", osim->file_name()}, {"imported_from", osim->path}, {"sha256", osim->sha256}};
  write_output_file(dir / "manifest.json", manifest.dump(2) + "\n");
}

}  // namespace

json write_gait_prediction(const std::filesystem::path& dir, const GaitPrediction& p,
                           const GaitRun& run) {
  write_collocation_mot(dir, p);
  write_opensim_setup(dir, p);
  write_gait_analysis_tables(dir, *p.model, p.analysis);
  write_activations(dir, p);
  write_tendon_forces(dir, p);
  write_metabolics(dir, p);
  write_powers(dir, p);
  // With IPOPT's state at that iterate when the solve captured it: --warm-start from this folder
  // then starts with the multipliers too (predict/gait_prediction.hpp).
  ocp::NlpIterate solution{p.solve.x, p.solve.has_final_state, p.solve.final_state};
  ocp::write_iterate(dir / "solution.iterate", solution,
                     p.gait_case.label() + (p.converged() ? " solution" : " last iterate, not converged") +
                         (solution.has_state ? "; with IPOPT's multipliers, mu and scaling there" : ""));
  const json report = gait_prediction_json(p, run);
  write_output_file(dir / "report.json", report.dump(2) + "\n");
  write_output_file(dir / "report.md", gait_prediction_markdown(report));
  write_manifest(dir, p, run);
  return report;
}

}  // namespace footbench
