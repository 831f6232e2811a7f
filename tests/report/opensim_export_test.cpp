// The files that replay a footbench gait in OpenSim (report/opensim_export.hpp,
// docs/opensim-export.md), tested without OpenSim:
//   * round trip: the published inverse-kinematics cycle is analysed, its tables written
//     (grf.mot, grf_external_loads.xml, id.sto) and the coordinates written as gait.mot
//     (inDegrees=yes, as gait predict writes it); footbench's own inverse dynamics is then fed from
//     the files alone - q from gait.mot, every ExternalForce of the XML read as OpenSim reads it
//     (applied_to_body, the force and point columns it names, both in ground) and applied at its
//     point to its body - with the analysis's speeds and accelerations (OpenSim's tool
//     differentiates gait.mot itself). The generalized forces must equal id.sto to 1e-8 N m (N):
//     the storage writer prints the shortest text that reads back to the same double, so the
//     only differences are q's rad -> deg -> rad conversion (a few ulp, times dtau/dq of the
//     inertial and gravity terms, < 1e3 N m/rad) and the order of summation (1e-13 of the
//     largest term, ~1e3 N m): about 1e-12 N m. The whole foot's resultant applied to the
//     calcaneus instead (the earlier file) misses the metatarsophalangeal moment by more than
//     1 N m at some sample: the check can fail;
//   * the .osim a generated model names in its header, and the forces OpenSim's inverse dynamics
//     must exclude;
//   * gait.mot at every collocation point: its rows 3 i are the mesh rows of the cycle
//     (mirror_half_cycle + start_cycle_at), the rows between are the half cycle's Radau points at
//     t_k + tau_r h, and the second half is the mirror image of the first.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include <pugixml.hpp>

#include "gait/analysis.hpp"
#include "gait/trajectory.hpp"
#include "io/storage.hpp"
#include "model/load_model.hpp"
#include "multibody/dynamics.hpp"
#include "multibody/kinematics.hpp"
#include "ocp/radau.hpp"
#include "predict/gait_prediction.hpp"
#include "predict/gait_study.hpp"
#include "report/gait_analysis_report.hpp"
#include "report/gait_prediction_report.hpp"
#include "report/opensim_export.hpp"
#include "../force_elements.hpp"
#include "../temp_path.hpp"

namespace footbench {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = 180.0 / std::numbers::pi;

fs::path model_file() { return fs::path(FOOTBENCH_SOURCE_DIR) / "models" / "dhondt2024_4seg_gait.toml"; }
fs::path ik_file() { return fs::path(FOOTBENCH_SOURCE_DIR) / "reference_data" / "gait" / "IK_Guess_Full_GC.mot"; }

struct FileForce {
  int body = -1;
  std::string force_id, point_id;
};

// The ExternalForces of an ExternalLoads file, as OpenSim reads them.
std::vector<FileForce> read_external_loads(const fs::path& xml, const Model& m, std::string& datafile) {
  pugi::xml_document doc;
  EXPECT_TRUE(doc.load_file(xml.c_str())) << xml;
  const pugi::xml_node loads = doc.child("OpenSimDocument").child("ExternalLoads");
  datafile = loads.child("datafile").text().get();
  std::vector<FileForce> out;
  for (pugi::xml_node f : loads.child("objects").children("ExternalForce")) {
    EXPECT_STREQ(f.child("force_expressed_in_body").text().get(), "ground");
    EXPECT_STREQ(f.child("point_expressed_in_body").text().get(), "ground");
    EXPECT_FALSE(f.child("torque_identifier")) << "a sphere's force is a point force";
    FileForce ff;
    ff.body = m.body_index(f.child("applied_to_body").text().get());
    EXPECT_GE(ff.body, 1) << f.child("applied_to_body").text().get();
    ff.force_id = f.child("force_identifier").text().get();
    ff.point_id = f.child("point_identifier").text().get();
    out.push_back(ff);
  }
  return out;
}

// Net generalized forces from the files: inertial - gravity - external loads.
std::vector<double> id_from_files(const Model& m, std::span<const double> q, std::span<const double> qd,
                                  std::span<const double> qdd, const std::vector<FileForce>& forces,
                                  const StorageTable& grf, Eigen::Index row, bool resultant_on_calcaneus) {
  Kinematics<double> kin;
  calc_kinematics(m, q, kin);
  BodyMotion<double> motion;
  calc_body_motion(m, kin, qd, qdd, motion);
  const std::size_t n = m.coordinates.size();
  std::vector<double> inertial(n, 0.0), Qg(n, 0.0), Qe(n, 0.0);
  add_inertial_forces(m, kin, motion, std::span<double>(inertial));
  add_gravity(m, kin, std::span<double>(Qg));
  const auto vec = [&](const std::string& prefix) {
    return Vec3(grf.data(row, *grf.find_column(prefix + "x")), grf.data(row, *grf.find_column(prefix + "y")),
                grf.data(row, *grf.find_column(prefix + "z")));
  };
  if (!resultant_on_calcaneus) {
    for (const FileForce& f : forces)
      add_point_force(m, kin, f.body, vec(f.point_id), vec(f.force_id), std::span<double>(Qe));
  } else {  // the earlier file: each foot's force at its COP plus the free torque, on calcn_<side>
    for (const char* s : {"r", "l"}) {
      const int b = m.body_index(std::string("calcn_") + s);
      const Vec3 F = vec(std::string("ground_force_") + s + "_v"), P = vec(std::string("ground_force_") + s + "_p");
      add_point_force(m, kin, b, P, F, std::span<double>(Qe));
      add_body_torque(m, kin, b, vec(std::string("ground_torque_") + s + "_"), std::span<double>(Qe));
    }
  }
  std::vector<double> tau(n);
  for (std::size_t c = 0; c < n; ++c) tau[c] = inertial[c] - Qg[c] - Qe[c];
  return tau;
}

TEST(OpenSimExport, ExternalLoadsReproduceIdStoThroughTheFiles) {
  if (!fs::exists(model_file()) || !fs::exists(ik_file())) GTEST_SKIP() << "no gait model or IK data";
  const Model m = load_model(model_file());
  TrajectoryOptions opt;
  opt.hold_missing_at_default = true;
  CoordinateTrajectory t = read_coordinate_trajectory(ik_file(), m, opt);
  differentiate(t, m, opt);
  const GaitAnalysis a = analyze_gait(m, t);
  const fs::path dir = test::process_temp_path("footbench_opensim_export");
  fs::create_directories(dir);
  write_gait_analysis_tables(dir, m, a);
  {
    StorageTable g;
    g.name = "gait";
    g.in_degrees = true;
    g.columns = {"time"};
    for (const Coordinate& c : m.coordinates) g.columns.push_back(c.name);
    g.data.resize(t.time.size(), static_cast<Eigen::Index>(g.columns.size()));
    g.data.col(0) = t.time;
    for (std::size_t c = 0; c < m.coordinates.size(); ++c)
      g.data.col(static_cast<Eigen::Index>(c + 1)) =
          t.q.col(static_cast<Eigen::Index>(c)) * (m.coordinates[c].is_translation ? 1.0 : kDeg);
    write_storage(dir / "gait.mot", g);
  }
  std::string datafile;
  const std::vector<FileForce> forces = read_external_loads(dir / "grf_external_loads.xml", m, datafile);
  ASSERT_EQ(forces.size(), m.contact_spheres.size());
  EXPECT_EQ(datafile, "grf.mot");
  // Every sphere's force goes to the body that carries it (calcaneus, forefoot, toes here).
  for (std::size_t k = 0; k < forces.size(); ++k) EXPECT_EQ(forces[k].body, m.contact_spheres[k].body);
  const StorageTable gait = read_storage(dir / "gait.mot");
  const StorageTable grf = read_storage(dir / "grf.mot");
  const StorageTable id = read_storage(dir / "id.sto");
  ASSERT_EQ(gait.rows(), t.time.size());
  ASSERT_EQ(grf.rows(), gait.rows());
  ASSERT_EQ(id.rows(), gait.rows());
  const std::size_t n = m.coordinates.size();
  double worst = 0, worst_resultant_mtp = 0, largest = 0, peak_sphere_force = 0;
  const int mtp = m.coordinate_index("mtp_angle_r");
  ASSERT_GE(mtp, 0);
  for (Eigen::Index i = 0; i < gait.rows(); ++i) {
    std::vector<double> q(n), qd(n), qdd(n);
    for (std::size_t c = 0; c < n; ++c) {
      const double v = gait.data(i, *gait.find_column(m.coordinates[c].name));
      q[c] = m.coordinates[c].is_translation ? v : v / kDeg;
      qd[c] = t.qdot(i, static_cast<Eigen::Index>(c));
      qdd[c] = t.qddot(i, static_cast<Eigen::Index>(c));
    }
    const std::vector<double> tau = id_from_files(m, q, qd, qdd, forces, grf, i, false);
    const std::vector<double> old = id_from_files(m, q, qd, qdd, forces, grf, i, true);
    for (std::size_t c = 0; c < n; ++c) {
      const Coordinate& co = m.coordinates[c];
      const double ref = id.data(i, *id.find_column(co.name + (co.is_translation ? "_force" : "_moment")));
      worst = std::max(worst, std::abs(tau[c] - ref));
      largest = std::max(largest, std::abs(ref));
      if (static_cast<int>(c) == mtp) worst_resultant_mtp = std::max(worst_resultant_mtp, std::abs(old[c] - ref));
    }
    for (const FileForce& f : forces)
      peak_sphere_force = std::max(peak_sphere_force, grf.data(i, *grf.find_column(f.force_id + "y")));
  }
  EXPECT_GT(peak_sphere_force, 100.0) << "the cycle must load the spheres for the test to mean anything";
  EXPECT_LT(worst, 1e-8) << "largest |id.sto| " << largest;
  EXPECT_GT(worst_resultant_mtp, 1.0) << "the foot's resultant on the calcaneus should miss the MTP moment";
  std::cout << "round trip: largest |tau_files - id.sto| = " << worst << " (largest |id.sto| " << largest
            << "); resultant on calcn_r: MTP moment off by up to " << worst_resultant_mtp << " N m\n";
  // The per-foot columns are the sums of their spheres.
  for (Eigen::Index i = 0; i < grf.rows(); ++i)
    for (int f = 0; f < 2; ++f) {
      Vec3 sum(0, 0, 0);
      for (int k : a.foot_spheres[static_cast<std::size_t>(f)])
        for (int c = 0; c < 3; ++c)
          sum[c] += grf.data(i, *grf.find_column(sphere_force_identifier(m.contact_spheres[static_cast<std::size_t>(k)]) +
                                                 std::string(1, static_cast<char>('x' + c))));
      const std::string side = f == 0 ? "r" : "l";
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(grf.data(i, *grf.find_column("ground_force_" + side + "_v" + std::string(1, static_cast<char>('x' + c)))),
                    sum[c], 1e-9 * (1 + std::abs(sum[c])));
    }
}

TEST(OpenSimExport, GeneratedModelNamesItsOsimAndTheForcesToExclude) {
  if (!fs::exists(model_file())) GTEST_SKIP() << "no gait model";
  const std::optional<OsimSource> s = osim_source_of(model_file());
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->file_name(), "DHondt_et_al_2024_4seg.osim");
  EXPECT_EQ(s->sha256, "453967cc8a340747d11be35f0cb28bec3354492580feb4ae406d58fcb7bb6c86");
  const Model m = load_model(model_file());
  // Muscles, Actuators, every contact force and every Ligament (ligaments and plantar fasciae).
  const auto has = [&](const std::string& n) {
    return std::find(s->forces_to_exclude.begin(), s->forces_to_exclude.end(), n) != s->forces_to_exclude.end();
  };
  EXPECT_TRUE(has("Muscles"));
  EXPECT_TRUE(has("Actuators"));
  for (const ContactSphere& c : m.contact_spheres) EXPECT_TRUE(has("SmoothSphereHalfSpaceForce_" + c.name)) << c.name;
  EXPECT_EQ(s->forces_to_exclude.size(), 2 + m.contact_spheres.size() + m.ligaments.size() + m.plantar_fasciae.size());
  // A file without the importer's header names none.
  const fs::path plain = test::process_temp_path("footbench_opensim_plain", ".toml");
  std::ofstream(plain) << "format = \"footbench-model-1\"\n";
  EXPECT_FALSE(osim_source_of(plain).has_value());
  // The setup lists them and switches OpenSim's filter off.
  InverseDynamicsSetup setup;
  setup.model_file = s->file_name();
  setup.coordinates_file = "gait.mot";
  setup.external_loads_file = "grf_external_loads.xml";
  setup.forces_to_exclude = s->forces_to_exclude;
  pugi::xml_document doc;
  const std::string xml = inverse_dynamics_setup_xml(setup);
  ASSERT_TRUE(doc.load_string(xml.c_str()));
  const pugi::xml_node tool = doc.child("OpenSimDocument").child("InverseDynamicsTool");
  EXPECT_STREQ(tool.child("model_file").text().get(), "DHondt_et_al_2024_4seg.osim");
  EXPECT_EQ(tool.child("lowpass_cutoff_frequency_for_coordinates").text().as_double(), -1.0);
  EXPECT_NE(std::string(tool.child("forces_to_exclude").text().get()).find("SmoothSphereHalfSpaceForce_hallux_l"),
            std::string::npos);
}

TEST(OpenSimExport, GaitMotHasEveryCollocationPoint) {
  const GaitStudy study = read_gait_study(gait_study_path("gait2024"));
  GaitCase gc = study.at("gait1018");
  gc.ocp.mesh_intervals = 4;
  const Model m = load_case_model(gc);
  const GaitOcp ocp(m, gc.ocp);
  const std::vector<double> x = ocp.quasi_random_guess();
  // Perturbed so that the collocation points differ from the mesh points.
  std::vector<double> xp(x);
  for (std::size_t i = 0; i < xp.size(); ++i) xp[i] += 1e-3 * std::sin(1.7 * static_cast<double>(i));
  const GaitTrajectories h = ocp.trajectories(xp);
  GaitCycle cycle = mirror_half_cycle(ocp, h);
  const int N = h.N, rows = 2 * N;
  std::vector<bool> stance(static_cast<std::size_t>(rows), false);
  for (int i = 3; i < 3 + N; ++i) stance[static_cast<std::size_t>(i)] = true;  // rising edge at row 3
  const int fwd = m.coordinate_index(gc.ocp.bounds.forward_coordinate);
  start_cycle_at(cycle, stance, fwd);
  ASSERT_EQ(cycle.shifted_by, 3);
  const CollocationCycle cc = collocation_cycle(ocp, h, cycle);
  ASSERT_EQ(cc.time.size(), 3 * rows);
  const double step = h.final_time / N;
  const std::vector<double>& tau = ocp::radau3().tau;
  for (int i = 0; i < rows; ++i) {
    EXPECT_NEAR(cc.time[3 * i], cycle.time[i], 1e-15);
    for (int r = 1; r < 3; ++r) EXPECT_NEAR(cc.time[3 * i + r], cycle.time[i] + tau[static_cast<std::size_t>(r)] * step, 1e-15);
    EXPECT_LT((cc.q.row(3 * i) - cycle.q.row(i)).cwiseAbs().maxCoeff(), 1e-12) << "mesh row " << i;
    EXPECT_LT((cc.a.row(3 * i) - cycle.a.row(i)).cwiseAbs().maxCoeff(), 1e-15) << "mesh row " << i;
  }
  // Rows between: the half cycle's collocation points. Output row j holds original row
  // (j + 3 shift) mod 6N; original rows 3k+1, 3k+2 (k < N) are collocation points 1, 2 of interval k.
  const GaitSymmetry& sym = ocp.symmetry();
  const int shift = 3 * cycle.shifted_by, R = 3 * rows;
  for (int k = 0; k < N; ++k)
    for (int r = 1; r < 3; ++r) {
      const int j = ((3 * k + r - shift) % R + R) % R;
      const int jm = (j + 3 * N) % R;  // the mirrored point, half a cycle later
      for (Eigen::Index c = 0; c < cc.q.cols(); ++c) {
        if (c == fwd) continue;
        EXPECT_DOUBLE_EQ(cc.q(j, c), h.q_col(3 * k + r - 1, c)) << m.coordinates[static_cast<std::size_t>(c)].name;
        const int p = sym.partner[static_cast<std::size_t>(c)];
        const double expected = sym.kind[static_cast<std::size_t>(c)] == Symmetry::kSwap       ? h.q_col(3 * k + r - 1, p)
                                : sym.kind[static_cast<std::size_t>(c)] == Symmetry::kOpposite ? -h.q_col(3 * k + r - 1, c)
                                                                                               : h.q_col(3 * k + r - 1, c);
        EXPECT_DOUBLE_EQ(cc.q(jm, c), expected) << m.coordinates[static_cast<std::size_t>(c)].name;
      }
      for (Eigen::Index mu = 0; mu < cc.a.cols(); ++mu)
        EXPECT_DOUBLE_EQ(cc.a(jm, mu), h.a_col(3 * k + r - 1, sym.muscle_partner[static_cast<std::size_t>(mu)]));
    }
  // The forward coordinate increases by the stride over the cycle and starts at 0.
  EXPECT_EQ(cc.q(0, fwd), 0.0);
}

}  // namespace
}  // namespace footbench
