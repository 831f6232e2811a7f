#include "experiments/runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "io/input_error.hpp"
#include "model/load_model.hpp"

namespace footbench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = 3.14159265358979323846;

// Generalized forces of everything acting at q, by finite differences of positions and lengths
// (virtual work), independent of the analytic Jacobians used by the solver: the free-body check.
// The element forces are the assembly's outputs at the solved pose (`at`); their points of
// application (CoMs, contact points fixed in the sphere's body, path lengths) are moved by +-h.
double virtual_work_imbalance(const Model& m, const StaticSolver& s, const PointResult& p,
                              const std::vector<double>& q, const ForceWorkspace<double>& at) {
  const StaticLayout& L = s.layout();
  const ForceSelection& sel = L.forces;
  const double h = 1e-6;
  Kinematics<double> kp, kn;
  PathGeometry<double> g;
  const Kinematics<double>& k0 = at.kin;
  double worst = 0;
  for (int j : L.balance_coordinates) {
    std::vector<double> qp = q, qn = q;
    qp[j] += h;
    qn[j] -= h;
    calc_kinematics(m, std::span<const double>(qp), kp);
    calc_kinematics(m, std::span<const double>(qn), kn);
    auto dpos = [&](int b, const Vec3& p_B) {
      return ((point_in_ground(kp, b, p_B) - point_in_ground(kn, b, p_B)) / (2 * h)).eval();
    };
    auto dlen = [&](const Path& path) {
      return (calc_path(m, kp, path, g) - calc_path(m, kn, path, g)) / (2 * h);
    };
    double Q = 0;
    if (sel.gravity)
      for (std::size_t b = 1; b < m.bodies.size(); ++b)
        if (!m.bodies[b].is_frame)
          Q += (m.gravity * m.bodies[b].mass).dot(dpos(static_cast<int>(b), m.bodies[b].com_B));
    // Contact force at the contact point, fixed in the sphere's body at the solved pose.
    for (std::size_t i = 0; i < m.contact_spheres.size(); ++i) {
      if (!sel.spheres[i]) continue;
      const ContactSphere& sp = m.contact_spheres[i];
      const SphereContact<double>& c = at.contact[i];
      const Vec3 P_B = k0.X_W[sp.body].R_W_B.transpose() * (c.point - k0.X_W[sp.body].p_W_B);
      Q += c.force.dot(dpos(sp.body, P_B));
    }
    for (std::size_t k = 0; k < sel.lumped_ligament_moments.size(); ++k)
      if (sel.lumped_ligament_moments[k].first == j) Q += at.lumped_ligament_moments[k];
    for (std::size_t i = 0; i < m.ligaments.size(); ++i)
      if (sel.ligaments[i]) Q -= at.ligaments[i].tension * dlen(m.ligaments[i].path);
    for (std::size_t i = 0; i < m.plantar_fasciae.size(); ++i)
      if (sel.fasciae[i]) Q -= at.fasciae[i].tension * dlen(m.plantar_fasciae[i].path);
    for (std::size_t i = 0; i < m.muscles.size(); ++i)
      if (sel.muscles[i]) Q -= at.muscles[i].tension * dlen(m.muscles[i].path);
    for (std::size_t i = 0; i < m.coordinate_moments.size(); ++i)
      if (sel.coordinate_moments[i] && m.coordinate_moments[i].coordinate == j) Q += at.coordinate_moments[i];
    if (j == L.c.ty) Q -= p.load;
    if (j == L.c.mtp) Q += p.x[L.toe_torque];
    worst = std::max(worst, std::abs(Q));
  }
  return worst;
}

std::string law_short_name(const std::string& law) {
  if (law == "none") return "none";
  if (law == "PlantarFasciaNatali2010") return "natali";
  if (law == "PlantarFasciaGefen2002") return "gefen";
  return law;
}

}  // namespace

double OutputRow::get(const std::string& name) const {
  for (const auto& [k, v] : columns)
    if (k == name) return v;
  throw std::out_of_range("no output column " + name);
}

int CaseResult::converged_count() const {
  int n = 0;
  for (const auto& p : points) n += p.converged;
  return n;
}

const CaseResult* ExperimentResult::find_case(const std::string& name) const {
  for (const auto& c : cases)
    if (c.experiment_case->name == name) return &c;
  return nullptr;
}

OutputRow evaluate_point(const Model& m, const StaticSolver& s, const PointResult& p) {
  const StaticLayout& L = s.layout();
  const StaticCase& c = s.static_case();
  StaticWorkspace<double> ws;
  fill_coordinates(m, c, L, p.x.data(), ws.q);
  ws.tendon.assign(m.muscles.size(), 0.0);
  for (std::size_t k = 0; k < L.muscles.size(); ++k)
    ws.tendon[L.muscles[k]] = p.x[L.first_muscle + k] * m.muscles[L.muscles[k]].hill.max_isometric_force;
  add_static_forces(m, L, ws);
  const ForceWorkspace<double>& F = ws.forces;
  const Kinematics<double>& kin = F.kin;
  const double bw = m.static_test.body_weight();

  OutputRow row;
  row.add("load_N", p.load);
  row.add("force_kN", p.load / 1000.0);
  row.add("force_bw", p.load / bw);
  row.add("iterations", p.iterations);
  row.add("substeps", p.substeps);
  row.add("residual_max_N", p.residual_max_N);
  row.add("residual_max_Nm", p.residual_max_Nm);
  row.add("offset_max_m", p.offset_max_m);
  // Free-body checks: vertical balance of the whole chain, and every balance by virtual work.
  double contact_total = 0, weight = 0, heel_indentation = -HUGE_VAL;
  std::vector<std::pair<std::string, double>> contact_cols;
  for (std::size_t i = 0; i < m.contact_spheres.size(); ++i) {
    if (!L.forces.spheres[i]) continue;
    const ContactSphere& sp = m.contact_spheres[i];
    const double d = F.contact[i].indentation;
    const double f = F.contact[i].force.y();
    contact_total += f;
    if (sp.body == L.c.calcn) heel_indentation = std::max(heel_indentation, d);
    contact_cols.emplace_back("contact_" + sp.name + "_N", f);
    contact_cols.emplace_back("indentation_" + sp.name + "_mm", d * 1000.0);
  }
  for (const Body& b : m.bodies) weight += b.is_frame ? 0.0 : b.mass * -m.gravity.y();
  row.add("free_body_vertical_N", contact_total - weight - p.load);
  row.add("free_body_max_Nm", virtual_work_imbalance(m, s, p, ws.q, F));
  row.add("solve_time_ms", p.solve_time_ms);
  row.add("solve_cpu_ms", p.solve_cpu_ms);
  // Measured points.
  const Vec3 calcn = kin.X_W[L.c.calcn].p_W_B, toes = kin.X_W[L.c.toes].p_W_B;
  const Vec3 midfoot = kin.X_W[L.c.midfoot].p_W_B, talus = kin.X_W[L.c.talus].p_W_B;
  row.add("arch_length_mm", (toes - calcn).norm() * 1000.0);
  const Vec3 u = (calcn - toes).normalized();
  const Vec3 w = midfoot - toes;
  row.add("arch_height_mm", (w - w.dot(u) * u).norm() * 1000.0);
  row.add("ankle_height_mm", talus.y() * 1000.0);
  const int nav = m.station_index("navicular_r");
  if (nav >= 0) {
    const Station& st = m.stations[nav];
    row.add("navicular_height_mm", point_in_ground(kin, st.body, st.location_B).y() * 1000.0);
    // The published getNavicularHeight.m multiplied every angle by pi/180 (D'Hondt et al. 2024
    // static tests).
    std::vector<double> qb = ws.q;
    for (std::size_t i = 0; i < qb.size(); ++i)
      if (!m.coordinates[i].is_translation) qb[i] *= kPi / 180.0;
    Kinematics<double> kb;
    calc_kinematics(m, std::span<const double>(qb), kb);
    row.add("navicular_height_published_mm", point_in_ground(kb, st.body, st.location_B).y() * 1000.0);
  }
  row.add("heel_indentation_mm", heel_indentation * 1000.0);
  for (auto& [k, v] : contact_cols) row.add(k, v);
  row.add("ground_reaction_N", contact_total);
  // Passive structures.
  if (const PathForceElement* pf = m.plantar_fascia()) {
    row.add("plantar_fascia_force_N", F.fasciae[0].tension);
    row.add("plantar_fascia_strain_1", F.fasciae[0].length / pf->slack_length - 1.0);
  }
  for (std::size_t i = 0; i < m.ligaments.size(); ++i) {
    const PathForceElement& e = m.ligaments[i];
    // With the lumped table the bundles do not act one by one; each still has the force its law
    // gives at its length, which is what the table sums.
    const double force = L.ligament_table && c.ligament_present[i]
                             ? path_force(e.law, F.ligaments[i].length, e.slack_length, e.area)
                             : F.ligaments[i].tension;
    row.add("ligament_" + e.name + "_force_N", force);
    row.add("ligament_" + e.name + "_strain_1", F.ligaments[i].length / e.slack_length - 1.0);
  }
  if (L.ligament_table) row.add("midtarsal_ligament_moment_Nm", F.lumped_ligament_moments.at(0));
  for (std::size_t i = 0; i < m.muscles.size(); ++i)
    row.add("muscle_" + m.muscles[i].name + "_force_N", ws.tendon[i]);
  // Pose.
  for (int j : {L.c.ankle, L.c.subtalar, L.c.midtarsal, L.c.mtp, L.c.tilt, L.c.list})
    if (j >= 0) row.add("q_" + m.coordinates[j].name + "_rad", ws.q[j]);
  row.add("tibia_ty_m", ws.q[L.c.ty]);
  row.add("toe_pitch_rad", toe_pitch(kin, L.c.toes));
  row.add("toe_torque_Nm", p.x[L.toe_torque]);
  return row;
}

namespace {

// A solved point whose outputs cannot all be computed is not a result: it becomes failed, with
// the reason (one CSV field).
void fail_point(PointResult& p, std::string why) {
  std::replace(why.begin(), why.end(), ',', ';');
  p.converged = false;
  p.status = std::move(why);
}

void fail_converged_points(CaseResult& cr, const std::string& why) {
  for (PointResult& p : cr.points)
    if (p.converged) fail_point(p, why);
}

// The last step of every experiment: no NaN or inf in a converged row.
void fail_non_finite_rows(ExperimentResult& er) {
  for (CaseResult& cr : er.cases)
    for (std::size_t i = 0; i < cr.rows.size(); ++i) {
      if (!cr.points[i].converged) continue;
      for (const auto& [name, v] : cr.rows[i].columns)
        if (!std::isfinite(v)) {
          fail_point(cr.points[i], "non-finite output: " + name + " = " + (std::isnan(v) ? "nan" : v > 0 ? "inf" : "-inf"));
          break;
        }
    }
}

// Ker: elongation relative to the case's own L0 = min(zero-pose length, smallest converged
// length of the case) (D'Hondt et al. 2024 static tests); also relative to the zero-pose length
// (the draft's choice).
void add_elongation(CaseResult& cr) {
  const Model& m = *cr.model;
  std::vector<double> q0(m.coordinates.size(), 0.0);
  Kinematics<double> k0;
  calc_kinematics(m, std::span<const double>(q0), k0);
  const StaticCoordinates sc = find_static_coordinates(m);
  const double l_zero = (k0.X_W[sc.toes].p_W_B - k0.X_W[sc.calcn].p_W_B).norm() * 1000.0;
  double l0 = l_zero;
  for (std::size_t i = 0; i < cr.rows.size(); ++i)
    if (cr.points[i].converged) l0 = std::min(l0, cr.rows[i].get("arch_length_mm"));
  for (OutputRow& r : cr.rows) {
    const double l = r.get("arch_length_mm");
    r.add("elongation_mm", l - l0);
    r.add("elongation_from_zero_pose_mm", l - l_zero);
  }
}

// Yawar: displacement from the highest converged ankle of the reference case (Yawar et al. 2021;
// D'Hondt et al. 2024 Fig 2B).
void add_displacement(ExperimentResult& er) {
  std::vector<CaseResult*> undefined;
  for (CaseResult& cr : er.cases) {
    const CaseResult* ref = er.find_case(cr.experiment_case->displacement_reference_case);
    double y_max = -HUGE_VAL, f0 = 0;
    for (std::size_t i = 0; i < ref->rows.size(); ++i) {
      if (!ref->points[i].converged) continue;
      const double y = ref->rows[i].get("ankle_height_mm");
      if (y > y_max) y_max = y, f0 = ref->points[i].load;
    }
    const double bw = cr.model->static_test.body_weight();
    double last_plotted = -HUGE_VAL;
    for (std::size_t i = 0; i < cr.rows.size(); ++i) {
      OutputRow& r = cr.rows[i];
      const double d = std::isfinite(y_max) ? y_max - r.get("ankle_height_mm") : kNaN;
      r.add("displacement_mm", d);
      r.add("force_rel_bw", (cr.points[i].load - f0) / bw);
      // The paper keeps only points where the displacement keeps increasing (Yawar et al. 2021;
      // D'Hondt et al. 2024 Fig 2B).
      bool next_ok = false;
      for (std::size_t k = i + 1; k < cr.rows.size(); ++k)
        if (cr.points[k].converged) {
          next_ok = y_max - cr.rows[k].get("ankle_height_mm") >= d;
          break;
        }
      const bool plotted = cr.points[i].converged && next_ok && d >= last_plotted;
      if (plotted) last_plotted = d;
      r.add("paper_plotted", plotted ? 1.0 : 0.0);
    }
    if (!std::isfinite(y_max)) undefined.push_back(&cr);
  }
  for (CaseResult* cr : undefined)
    fail_converged_points(*cr, "displacement_mm undefined: the displacement reference case " +
                                   cr->experiment_case->displacement_reference_case +
                                   " has no converged point");
}

// Welte: navicular drop from the first converged load, normalised by the largest drop over the
// cases of the same group, loads up to compression_max_load_bw (Welte et al. 2018; D'Hondt et al.
// 2024 Fig 2C). The same for the published (radians-bug) navicular height.
void add_compression(ExperimentResult& er) {
  const double max_bw = er.experiment.compression_max_load_bw;
  std::vector<std::string> undefined(er.cases.size());  // why compression_norm_1 is not defined
  for (const char* variant : {"", "_published"}) {
    const std::string hcol = std::string("navicular_height") + variant + "_mm";
    std::map<std::string, double> group_max;
    std::vector<double> h0(er.cases.size(), kNaN);
    for (std::size_t c = 0; c < er.cases.size(); ++c) {
      CaseResult& cr = er.cases[c];
      const double bw = cr.model->static_test.body_weight();
      for (std::size_t i = 0; i < cr.rows.size(); ++i) {
        if (!cr.points[i].converged || cr.points[i].load > max_bw * bw) continue;
        const double h = cr.rows[i].get(hcol);
        if (std::isnan(h0[c])) h0[c] = h;
        double& gm = group_max[cr.experiment_case->normalisation_group];
        gm = std::max(gm, h0[c] - h);
      }
    }
    for (std::size_t c = 0; c < er.cases.size(); ++c) {
      CaseResult& cr = er.cases[c];
      const std::string& group = cr.experiment_case->normalisation_group;
      const double gm = group_max[group];
      if (*variant == '\0') {
        std::ostringstream why;
        if (std::isnan(h0[c]))
          why << "compression_norm_1 undefined: no converged load up to " << max_bw
              << " BW in this case to measure the navicular drop from";
        else if (!(gm > 0))
          why << "compression_norm_1 undefined: the navicular of normalisation group " << group
              << " does not drop up to " << max_bw << " BW (largest drop " << gm << " mm)";
        undefined[c] = why.str();
      }
      for (OutputRow& r : cr.rows) {
        const double drop = h0[c] - r.get(hcol);
        if (*variant == '\0') r.add("compression_mm", drop);
        r.add(std::string("compression_norm") + variant + "_1", gm > 0 ? drop / gm : kNaN);
      }
    }
  }
  for (std::size_t c = 0; c < er.cases.size(); ++c)
    if (!undefined[c].empty()) fail_converged_points(er.cases[c], undefined[c]);
}

std::string structures_text(const ExperimentCase& c) {
  auto present = [&](const std::string& g) {
    for (const auto& r : c.removed_ligament_groups)
      if (r == g) return "0";
    return "1";
  };
  bool intrinsic = true;
  for (const auto& mname : c.removed_muscles) intrinsic &= mname != "FDB_r";
  return "plantar_fascia=" + law_short_name(c.plantar_fascia_law) +
         ", intrinsic=" + (intrinsic ? "1" : "0") + ", long_plantar=" + present("long_plantar") +
         ", short_plantar=" + present("short_plantar") + ", spring=" + present("spring") +
         ", other=" + present("other");
}

CaseResult run_case(const Experiment& e, const ExperimentCase& c, const RunSettings& settings) {
  const auto t0 = std::chrono::steady_clock::now();
  CaseResult cr;
  cr.experiment_case = &c;
  std::vector<std::string> overrides = settings.model_overrides;
  if (c.plantar_fascia_law != "none") overrides.push_back("plantar_fascia.law=\"" + c.plantar_fascia_law + "\"");
  overrides.insert(overrides.end(), c.model_overrides.begin(), c.model_overrides.end());
  const std::filesystem::path model_file =
      settings.model_file.empty() ? default_model_path() : settings.model_file;
  cr.model = std::make_shared<const Model>(load_model(model_file, overrides));
  cr.static_case = make_static_case(*cr.model, e, c);
  // A model that loads but cannot be evaluated (a path without two active points at the initial
  // pose, more unknowns than the solver takes, ...) is bad input named by model, experiment and
  // case; failures at single points are the points' (StaticSolver).
  try {
    StaticSolver solver(*cr.model, cr.static_case, settings.solve);
    cr.points = solver.sweep(c.loads);
    for (const PointResult& p : cr.points) cr.rows.push_back(evaluate_point(*cr.model, solver, p));
  } catch (const std::logic_error& err) {
    throw InputError(model_file.string(), "experiment " + e.name + ", case " + c.name, "",
                     std::string("the model cannot be evaluated: ") + err.what());
  } catch (const std::runtime_error& err) {
    if (dynamic_cast<const InputError*>(&err)) throw;
    throw InputError(model_file.string(), "experiment " + e.name + ", case " + c.name, "",
                     std::string("the model cannot be evaluated: ") + err.what());
  }
  if (e.measure == Measure::kElongation) add_elongation(cr);
  cr.structures = structures_text(c);
  cr.wall_time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return cr;
}

}  // namespace

ExperimentResult run_experiment(const Experiment& e, const RunSettings& settings) {
  ExperimentResult er;
  er.experiment = e;
  er.cases.resize(er.experiment.cases.size());
  // Cases are independent: solve them in parallel (the model files are read per case).
  const int n = static_cast<int>(er.cases.size());
  int threads = settings.threads > 0 ? settings.threads
                                     : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::min(threads, n);
  std::atomic<int> next{0};
  std::vector<std::exception_ptr> errors(n);
  auto work = [&] {
    for (int i = next++; i < n; i = next++) {
      try {
        er.cases[i] = run_case(er.experiment, er.experiment.cases[i], settings);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  for (auto& err : errors)
    if (err) std::rethrow_exception(err);
  if (e.measure == Measure::kDisplacement) add_displacement(er);
  if (e.measure == Measure::kCompression) add_compression(er);
  fail_non_finite_rows(er);
  return er;
}

void write_case_csvs(const ExperimentResult& r, const std::filesystem::path& dir) {
  const std::filesystem::path d = dir / r.experiment.name;
  std::filesystem::create_directories(d);
  for (const CaseResult& cr : r.cases) {
    const ExperimentCase& c = *cr.experiment_case;
    const std::filesystem::path file = d / (c.name + ".csv");
    std::ofstream out(file);
    if (!out) throw std::runtime_error("cannot write " + file.string());
    const int conv = cr.converged_count();
    const char* measure = r.experiment.measure == Measure::kElongation     ? "elongation_mm"
                          : r.experiment.measure == Measure::kDisplacement ? "displacement_mm"
                                                                           : "compression_norm_1";
    out << "# footbench results, format footbench-results-1\n"
        << "# experiment: " << r.experiment.name << "\n"
        << "# case: " << c.name << "\n"
        << "# label: " << c.label << "\n"
        << "# measure: " << measure << "\n"
        << "# reference: " << c.reference << "\n"
        << "# structures: " << cr.structures << "\n"
        << "# toe_angle_deg: " << c.toe_angle * 180.0 / kPi << "\n"
        << "# activation: " << c.activation << "\n"
        << "# toe_hold: " << to_string(c.toe_hold) << "\n"
        << "# horizontal: " << to_string(c.horizontal) << "\n"
        << "# tendon_bound: " << to_string(c.tendon_bound) << "\n";
    if (!c.normalisation_group.empty())
      out << "# normalisation_group: " << c.normalisation_group << "\n"
          << "# compression_max_load_bw: " << r.experiment.compression_max_load_bw << "\n";
    if (!c.displacement_reference_case.empty())
      out << "# displacement_reference_case: " << c.displacement_reference_case << "\n";
    out << "# model: " << cr.model->file << "\n"
        << "# points: " << cr.points.size() << ", converged: " << conv
        << ", failed: " << cr.points.size() - conv << "\n";
    if (cr.rows.empty()) continue;
    out << "load_N,converged,status";
    for (std::size_t k = 1; k < cr.rows[0].columns.size(); ++k) out << "," << cr.rows[0].columns[k].first;
    out << "\n";
    char buf[64];
    for (std::size_t i = 0; i < cr.rows.size(); ++i) {
      const auto& cols = cr.rows[i].columns;
      if (cr.points[i].converged)
        for (const auto& [name, v] : cols)
          if (!std::isfinite(v))  // run_experiment fails such points: a defect if one is left
            throw std::logic_error(file.string() + ": converged row with " + name + " = " + std::to_string(v));
      std::snprintf(buf, sizeof buf, "%.10g", cols[0].second);
      out << buf << "," << (cr.points[i].converged ? 1 : 0) << "," << cr.points[i].status;
      for (std::size_t k = 1; k < cols.size(); ++k) {
        std::snprintf(buf, sizeof buf, "%.10g", cols[k].second);
        out << "," << buf;
      }
      out << "\n";
    }
    out.close();
    if (!out) throw std::runtime_error("cannot write " + file.string());
  }
}

}  // namespace footbench
