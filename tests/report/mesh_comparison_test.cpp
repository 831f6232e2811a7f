#include "report/mesh_comparison.hpp"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "io/input_error.hpp"

namespace footbench {
namespace {

using json = nlohmann::json;

json report(int mesh, double objective, double stride_time) {
  return {{"case", "nominal_4seg"}, {"converged", true},   {"mesh_intervals", mesh},
          {"objective", objective}, {"stride_time_s", stride_time}, {"git_revision", "abc123"}};
}

TEST(MeshComparison, DifferencesAndRelativeAgainstTheOtherMesh) {
  const MeshComparison c = compare_meshes(report(50, 339.0, 1.08), report(100, 333.0, 1.0), "n100/report.json");
  EXPECT_EQ(c.study_mesh, 50);
  EXPECT_EQ(c.other_mesh, 100);
  EXPECT_EQ(c.other_revision, "abc123");
  ASSERT_EQ(c.rows.size(), 2u);  // only the quantities both reports hold
  EXPECT_EQ(c.rows[0].key, "objective");
  EXPECT_DOUBLE_EQ(c.rows[0].difference, 6.0);
  EXPECT_DOUBLE_EQ(c.rows[0].relative, 6.0 / 333.0);
  EXPECT_EQ(c.rows[1].key, "stride_time_s");
  EXPECT_NEAR(c.rows[1].difference, 0.08, 1e-15);
  EXPECT_NEAR(c.rows[1].relative, 0.08, 1e-15);
  const std::string md = mesh_comparison_markdown(mesh_comparison_json(c));
  EXPECT_NE(md.find("| objective (per metre walked) | 339.000 | 333.000 | 6.000 | 1.80 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| stride time (s) | 1.080 | 1.000 | 0.080 | 8.00 |"), std::string::npos) << md;
}

TEST(MeshComparison, RefusesAnotherCaseTheSameMeshOrAnUnconvergedSolution) {
  json other = report(100, 333.0, 1.0);
  other["case"] = "sagittal_4seg";
  EXPECT_THROW(compare_meshes(report(50, 1, 1), other, "x"), InputError);
  EXPECT_THROW(compare_meshes(report(50, 1, 1), report(50, 1, 1), "x"), InputError);
  json unconverged = report(100, 333.0, 1.0);
  unconverged["converged"] = false;
  try {
    compare_meshes(report(50, 1, 1), unconverged, "n100/report.json");
    FAIL() << "an unconverged solution was compared";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "n100/report.json");
    EXPECT_EQ(e.key(), "converged");
  }
  json text_flag = report(100, 333.0, 1.0);
  text_flag["converged"] = "yes";  // not a boolean: not converged, and no type error
  EXPECT_THROW(compare_meshes(report(50, 1, 1), text_flag, "x"), InputError);
  json study = report(50, 1, 1);
  study["converged"] = false;
  EXPECT_THROW(compare_meshes(study, report(100, 1, 1), "x"), InputError);
}

TEST(MeshComparison, ReadsAFolderOrItsReportAndNamesABadFile) {
  const auto dir = std::filesystem::temp_directory_path() / "footbench_mesh_comparison_test";
  std::filesystem::create_directories(dir);
  {
    std::ofstream(dir / "report.json") << report(100, 333.0, 1.0).dump();
  }
  EXPECT_EQ(read_solution_report(dir)["mesh_intervals"], 100);
  EXPECT_EQ(read_solution_report(dir / "report.json")["objective"], 333.0);
  {
    std::ofstream(dir / "bad.json") << "{ not json";
  }
  try {
    read_solution_report(dir / "bad.json");
    FAIL() << "bad JSON was read";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), (dir / "bad.json").string());
  }
  EXPECT_THROW(read_solution_report(dir / "missing"), InputError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace footbench
