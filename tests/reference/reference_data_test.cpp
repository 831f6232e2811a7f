// Reference data files (reference_data/*.csv) and their strict reader.
#include "experiments/reference_data.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "io/input_error.hpp"
#include "report/compare.hpp"
#include "../temp_path.hpp"

namespace footbench {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream s(text);
  for (std::string l; std::getline(s, l);) lines.push_back(l);
  return lines;
}

// Data rows of one of our files: every line after the header row (the first non-# line).
std::vector<std::string> our_data_rows(const fs::path& p) {
  std::vector<std::string> lines = split_lines(read_text(p));
  size_t i = 0;
  while (i < lines.size() && !lines[i].empty() && lines[i][0] == '#') ++i;
  return {lines.begin() + static_cast<long>(i) + 1, lines.end()};
}

const fs::path kDir = default_reference_data_dir();

// ---------------------------------------------------------------------------------------------
// The files carry the digitised numbers unchanged (reference_data/README.md): the data rows of each
// file, as text, are fixed by their count and a 64-bit FNV-1a hash of the rows (each with its
// '\n'), taken when every row was checked equal, digit for digit, to the row of the authors'
// digitised series. Any edit of a digit, a row or the row order changes the hash.

std::uint64_t fnv1a(const std::vector<std::string>& rows) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const std::string& r : rows)
    for (const char ch : r + "\n") {
      h ^= static_cast<unsigned char>(ch);
      h *= 0x100000001b3ULL;
    }
  return h;
}

TEST(ReferenceFiles, EveryDataRowIsAsDigitised) {
  struct Expected {
    const char* file;
    std::size_t rows;
    std::uint64_t hash;
  };
  const Expected expected[] = {
      {"ker1987_a_intact_loading.csv", 40, 0x896643d8d5c92a63ULL},
      {"ker1987_a_intact_unloading.csv", 43, 0x3d51ca6e018fecc2ULL},
      {"ker1987_c_fascia_and_intrinsic_removed_loading.csv", 41, 0xed06fd1e24c4f15fULL},
      {"ker1987_c_fascia_and_intrinsic_removed_unloading.csv", 40, 0x697a2af8af6e10d7ULL},
      {"ker1987_d_long_plantar_removed_loading.csv", 40, 0x97566a524aec430cULL},
      {"ker1987_d_long_plantar_removed_unloading.csv", 33, 0xb8e269380172aba8ULL},
      {"ker1987_e_short_plantar_removed_loop.csv", 21, 0x06b318e35d746eccULL},
      {"ker1987_f_spring_removed_loop.csv", 22, 0xf4392c5d18034b85ULL},
      {"welte2018_toe_minus30_loading.csv", 75, 0xc3d019ed4b465a6dULL},
      {"welte2018_toe_minus30_unloading.csv", 65, 0xf84dc39d9055f65dULL},
      {"welte2018_toe_plus30_loading.csv", 84, 0x8f540e44a55a1250ULL},
      {"welte2018_toe_plus30_unloading.csv", 81, 0x5b96e0ad2bda437eULL},
      {"yawar2021_toe0_loading.csv", 75, 0xe6c5159b2f55c61fULL},
      {"yawar2021_toe0_unloading.csv", 78, 0x558537acfe494937ULL},
      {"yawar2021_toe15_loading.csv", 88, 0x9d82c3bedddedfcdULL},
      {"yawar2021_toe15_unloading.csv", 83, 0x7f8e0e4986b4cb78ULL},
  };
  for (const Expected& e : expected) {
    const std::vector<std::string> rows = our_data_rows(kDir / e.file);
    EXPECT_EQ(rows.size(), e.rows) << e.file;
    EXPECT_EQ(fnv1a(rows), e.hash) << e.file << ": a data row differs from the digitised text";
  }
  EXPECT_EQ(read_reference_directory(kDir).size(), 16u) << "our directory has extra files";
}

// ---------------------------------------------------------------------------------------------
// Metadata of the real files.

TEST(ReferenceFiles, AllFilesReadStrictlyAndDescribeThemselves) {
  const auto curves = read_reference_directory(kDir);
  ASSERT_EQ(curves.size(), 16u);
  std::map<std::string, int> per_experiment;
  for (const auto& c : curves) {
    ++per_experiment[c.experiment];
    EXPECT_EQ(c.x.size(), c.y.size());
    EXPECT_EQ(c.meta("format"), "footbench-reference-1");
    EXPECT_FALSE(c.meta("source").empty());
    EXPECT_NE(c.meta("digitised_from").find("Lars-DHondt-KUL/3dpredictsim"), std::string::npos);
    EXPECT_NE(c.meta("figure").find("Fig 2"), std::string::npos);
    if (c.branch == ReferenceBranch::kUnloading) {
      EXPECT_FALSE(c.tolerance_rms.has_value());
      EXPECT_TRUE(c.tolerance_reason.empty());
    } else {
      EXPECT_FALSE(c.tolerance_reason.empty());
    }
  }
  EXPECT_EQ(per_experiment["ker1987"], 8);
  EXPECT_EQ(per_experiment["yawar2021"], 4);
  EXPECT_EQ(per_experiment["welte2018"], 4);
}

TEST(ReferenceFiles, KerScalingIsThePapersBodyMassRatio) {
  for (const auto& c : read_reference_directory(kDir)) {
    if (c.experiment == "ker1987") {
      EXPECT_EQ(c.force_scale, 65.0 / 85.0) << c.id;  // exact: 18 digits in the file
      EXPECT_EQ(c.deformation_scale, std::sqrt(65.0 / 85.0)) << c.id;
      EXPECT_EQ(c.deformation_offset, -1.0) << c.id;
      EXPECT_EQ(c.deformation_unit, "mm");
      EXPECT_EQ(c.force_unit, "kN");
    } else {
      EXPECT_EQ(c.force_scale, 1.0) << c.id;
      EXPECT_EQ(c.deformation_scale, 1.0) << c.id;
      EXPECT_EQ(c.deformation_offset, 0.0) << c.id;
      EXPECT_EQ(c.force_unit, "bw");
      ASSERT_TRUE(c.body_weight_N.has_value());
      EXPECT_EQ(*c.body_weight_N, 608.22);
    }
  }
}

TEST(ReferenceFiles, KerLoopBranchesFollowTheSharedReadme) {
  const ReferenceCurve e = find_loading_reference(kDir, "ker1987_e_short_plantar_removed");
  EXPECT_EQ(e.branch, ReferenceBranch::kLoop);
  EXPECT_EQ(e.loading_rows, (std::vector<int>{19, 20, 21, 2, 3, 4, 5, 6, 7, 8, 9}));
  EXPECT_EQ(e.unloading_rows, (std::vector<int>{9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19}));
  const auto el = e.loading_branch();
  EXPECT_EQ(e.x[18], 2.654768408);  // row 19: the loop minimum starts the loading branch
  EXPECT_EQ(el.force.front(), 0.018798621 * 65.0 / 85.0);
  // Scaled peak (reference_data/README.md): e 0.602 kN at 6.81 mm; loop minimum 1.32 mm (README).
  EXPECT_NEAR(el.force.back(), 0.602, 0.0005);
  EXPECT_NEAR(el.deformation.back(), 6.81, 0.005);
  EXPECT_NEAR(el.deformation.front(), 1.32, 0.005);

  const ReferenceCurve f = find_loading_reference(kDir, "ker1987_f_spring_removed");
  EXPECT_EQ(f.loading_rows, (std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10}));
  EXPECT_EQ(f.unloading_rows.front(), 11);
  EXPECT_EQ(f.unloading_rows.back(), 22);
  const auto fl = f.loading_branch();
  EXPECT_NEAR(fl.force.back(), 0.374, 0.0005);  // f: 0.374 kN at 6.78 mm
  EXPECT_NEAR(fl.deformation.back(), 6.78, 0.005);
  EXPECT_NEAR(fl.deformation.front(), 0.56, 0.005);  // f starts at 0.56 mm after scaling
}

TEST(ReferenceFiles, FindByIdAndByCurve) {
  EXPECT_EQ(find_reference_curve(kDir, "yawar2021_toe15_unloading").branch,
            ReferenceBranch::kUnloading);
  EXPECT_EQ(find_loading_reference(kDir, "ker1987_a_intact").id, "ker1987_a_intact_loading");
  try {
    find_loading_reference(kDir, "ker1987_b");
    FAIL() << "curve b does not exist";
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("ker1987_b"), std::string::npos);
    EXPECT_NE(std::string(err.what()).find("ker1987_a_intact_loading"), std::string::npos);
  }
  EXPECT_THROW(find_reference_curve(kDir, "welte2018_toe_0_loading"), InputError);
  // An unloading file has no loading branch.
  EXPECT_THROW(find_reference_curve(kDir, "ker1987_a_intact_unloading").loading_branch(),
               InputError);
}

// ---------------------------------------------------------------------------------------------
// Derived numbers of reference_data/README.md (linear interpolation of the loading branches). Each
// printed value is rounded, so the tolerance is half a unit of its last printed digit.

TEST(ReferenceDerivedNumbers, KerIntactScaledEndPointAndElongations) {
  const auto a = find_loading_reference(kDir, "ker1987_a_intact").loading_branch();
  EXPECT_NEAR(a.deformation.back(), 6.726, 0.0005);
  EXPECT_NEAR(a.force.back(), 2.881, 0.0005);
  EXPECT_NEAR(a.deformation.front(), 0.018, 0.0005);  // README: 1.164 * 0.8745 - 1 = 0.018
  const double force_kN[] = {0.5, 1.0, 1.5, 2.0, 2.5};
  const double elongation_mm[] = {2.52, 3.97, 4.92, 5.65, 6.25};
  for (int k = 0; k < 5; ++k)
    EXPECT_NEAR(deformation_at_force(a, force_kN[k]), elongation_mm[k], 0.005) << force_kN[k];
}

TEST(ReferenceDerivedNumbers, KerFasciaRemovedAndLongPlantarRemoved) {
  const auto c = find_loading_reference(kDir, "ker1987_c_fascia_and_intrinsic_removed")
                     .loading_branch();
  const double fc[] = {0.5, 1.0, 1.5, 2.0}, dc[] = {2.99, 4.48, 5.54, 6.30};
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(deformation_at_force(c, fc[k]), dc[k], 0.005);
  EXPECT_NEAR(c.force.back(), 2.275, 0.0005);
  EXPECT_NEAR(c.deformation.back(), 6.74, 0.005);
  EXPECT_NEAR(c.deformation.front(), 0.08, 0.005);

  const auto d = find_loading_reference(kDir, "ker1987_d_long_plantar_removed").loading_branch();
  EXPECT_NEAR(deformation_at_force(d, 0.5), 4.21, 0.005);
  EXPECT_NEAR(deformation_at_force(d, 1.0), 5.75, 0.005);
  EXPECT_NEAR(d.force.back(), 1.415, 0.0005);
  EXPECT_NEAR(d.deformation.back(), 6.76, 0.005);
  // reference_data/README.md prints "d 0.43 mm" for the scaled start; the exact
  // value is 1.629094539 * sqrt(65/85) - 1 = 0.42460 mm, which rounds to 0.42 (the 0.43 looks
  // like 0.4246 -> 0.425 -> 0.43 double rounding).
  EXPECT_NEAR(d.deformation.front(), 0.4246, 0.00005);
}

TEST(ReferenceDerivedNumbers, YawarExperimentalShiftWithToesAt15Deg) {
  // reference_data/README.md: on the loading branches, over 0.05-3.28 BW, the 15 deg curve sits
  // 1.31 mm (1.22-1.65 mm) left of the 0 deg curve; 1.29 mm on the unloading branches.
  MatchedForceOptions o;
  o.force_min = 0.05;
  o.force_max = 3.28;
  o.grid_points = 1001;
  const auto s = calc_curve_shift(find_reference_curve(kDir, "yawar2021_toe0_loading").compared(),
                                  find_reference_curve(kDir, "yawar2021_toe15_loading").compared(),
                                  o);
  EXPECT_NEAR(s.mean_shift, 1.31, 0.005);
  EXPECT_NEAR(s.min_shift, 1.22, 0.005);
  EXPECT_NEAR(s.max_shift, 1.65, 0.005);
  EXPECT_EQ(s.points, 1001);
  const auto u = calc_curve_shift(
      find_reference_curve(kDir, "yawar2021_toe0_unloading").unloading_branch(),
      find_reference_curve(kDir, "yawar2021_toe15_unloading").unloading_branch(), o);
  EXPECT_NEAR(u.mean_shift, 1.29, 0.005);
  // Maximum displacement: 12.01 mm at 3.317 BW (0 deg), 10.74 mm at 3.286 BW (15 deg).
  const auto y0 = find_loading_reference(kDir, "yawar2021_toe0").loading_branch();
  const auto y15 = find_loading_reference(kDir, "yawar2021_toe15").loading_branch();
  EXPECT_NEAR(y0.deformation.back(), 12.01, 0.005);
  EXPECT_NEAR(y0.force.back(), 3.317, 0.0005);
  EXPECT_NEAR(y15.deformation.back(), 10.74, 0.005);
  EXPECT_NEAR(y15.force.back(), 3.286, 0.0005);
}

TEST(ReferenceDerivedNumbers, WelteCompressionAtFractionsOfBodyWeight) {
  const auto m30 = find_loading_reference(kDir, "welte2018_toe_minus30").loading_branch();
  const auto p30 = find_loading_reference(kDir, "welte2018_toe_plus30").loading_branch();
  const double f[] = {0.2, 0.4, 0.6, 0.8};
  const double cm[] = {0.239, 0.437, 0.588, 0.718}, cp[] = {0.315, 0.531, 0.700, 0.852};
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(deformation_at_force(m30, f[k]), cm[k], 0.0005) << f[k];
    EXPECT_NEAR(deformation_at_force(p30, f[k]), cp[k], 0.0005) << f[k];
  }
  // Peaks 0.739 (0.80 BW) and 0.907 (0.81 BW).
  EXPECT_NEAR(m30.deformation.back(), 0.739, 0.0005);
  EXPECT_NEAR(p30.deformation.back(), 0.907, 0.0005);
}

TEST(ReferenceDerivedNumbers, WelteStiffnessRatioFromThePrintedCompressions) {
  const auto m30 = find_loading_reference(kDir, "welte2018_toe_minus30").loading_branch();
  const auto p30 = find_loading_reference(kDir, "welte2018_toe_plus30").loading_branch();
  // Sampled at exactly 0.2/0.4/0.6/0.8 BW, the fitted-slope ratio follows from the printed
  // values: slopes (sum of (F - 0.5) c / 0.2) 0.794 (-30) and 0.890 (+30), ratio 1.1209. Each
  // value carries +-0.0005 rounding: slope +-0.002, ratio +-0.006.
  MatchedForceOptions o;
  o.force_min = 0.2;
  o.force_max = 0.8;
  o.grid_points = 4;
  o.min_points = 4;
  const auto r = calc_stiffness_ratio(m30, p30, o, 0.8);
  EXPECT_NEAR(r.compliance_first, 0.794, 0.002);
  EXPECT_NEAR(r.compliance_second, 0.890, 0.002);
  EXPECT_NEAR(r.slope_ratio, 0.890 / 0.794, 0.006);
  // Secant ratio at 0.8 BW = 0.852 / 0.718 = 1.1866; rounding of both values: +-0.0016.
  EXPECT_NEAR(r.secant_ratio, 0.852 / 0.718, 0.0016);
  EXPECT_GT(r.slope_ratio, 1.0);  // the plantarflexed foot is the stiffer one
}

// ---------------------------------------------------------------------------------------------
// Strict reader on synthetic files.

class ReferenceReader : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = footbench::test::process_temp_path(
        std::string("footbench_reference_test_") +
        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  static std::string replaced(std::string s, const std::string& from, const std::string& to) {
    const size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) s.replace(at, from.size(), to);
    return s;
  }
  // The error names the file, the key (or line) and the value.
  void expect_error(const std::string& text, const std::string& key, const std::string& value,
                    const std::string& name = "test1987_x_loading.csv") {
    const fs::path p = write(name, text);
    try {
      read_reference_curve(p);
      ADD_FAILURE() << "accepted a bad file; expected an error on " << key;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), p.string());
      EXPECT_NE(e.key().find(key), std::string::npos) << e.what();
      EXPECT_NE(e.value().find(value), std::string::npos) << e.what();
    }
  }

  const std::string meta_ =
      "# format: footbench-reference-1\n"
      "# id: test1987_x_loading\n"
      "# curve: test1987_x\n"
      "# experiment: test1987\n"
      "# source: synthetic\n"
      "# digitised_from: none\n"
      "# source_series: 1\n"
      "# figure: none\n"
      "# condition: synthetic\n"
      "# branch: loading\n"
      "# x_column: elongation_mm\n"
      "# x_description: d\n"
      "# y_column: force_kN\n"
      "# y_description: f\n"
      "# force_scale: 0.5\n"
      "# deformation_scale: 2\n"
      "# deformation_offset_mm: -1\n"
      "# scaling_source: test\n"
      "# model_quantity: test\n"
      "# points: 3\n"
      "# tolerance_rms_mm: 0.5\n"
      "# tolerance_max_mm: TBD\n"
      "# tolerance_reason: test\n";
  // Header is line 24; data rows are lines 25-27.
  const std::string good_ = meta_ + "elongation_mm,force_kN\n1,2\n2,4\n3,6\n";
  fs::path dir_;
};

TEST_F(ReferenceReader, SyntheticLoadingFileIsScaledAsStated) {
  const ReferenceCurve c = read_reference_curve(write("test1987_x_loading.csv", good_));
  EXPECT_EQ(c.x, (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(c.y, (std::vector<double>{2, 4, 6}));
  const auto b = c.loading_branch();
  EXPECT_EQ(b.force, (std::vector<double>{1, 2, 3}));        // y * 0.5
  EXPECT_EQ(b.deformation, (std::vector<double>{1, 3, 5}));  // x * 2 - 1
  EXPECT_EQ(b.force_unit, "kN");
  EXPECT_EQ(b.deformation_unit, "mm");
  ASSERT_TRUE(c.tolerance_rms.has_value());
  EXPECT_EQ(*c.tolerance_rms, 0.5);
  EXPECT_FALSE(c.tolerance_max.has_value());  // TBD
  EXPECT_EQ(c.meta("condition"), "synthetic");
  EXPECT_THROW(c.meta("colour"), InputError);
  EXPECT_THROW(c.unloading_branch(), InputError);
  const auto in_N = with_force_unit(b, "N");
  EXPECT_EQ(in_N.force, (std::vector<double>{1000, 2000, 3000}));
  EXPECT_NEAR(with_force_unit(b, "bw").force[0], 1000.0 / 608.22, 1e-12);
}

TEST_F(ReferenceReader, UnknownKeyIsRejected) {
  expect_error(replaced(good_, "# points: 3\n", "# points: 3\n# colour: red\n"), "colour", "red");
}

TEST_F(ReferenceReader, MissingKeyIsRejected) {
  expect_error(replaced(good_, "# source: synthetic\n", ""), "source", "");
  expect_error(replaced(good_, "# tolerance_reason: test\n", ""), "tolerance_reason", "");
}

TEST_F(ReferenceReader, DuplicateKeyIsRejected) {
  expect_error(replaced(good_, "# figure: none\n", "# figure: none\n# figure: other\n"), "figure",
               "other");
}

TEST_F(ReferenceReader, NonFiniteNumbersAreRejected) {
  expect_error(replaced(good_, "2,4\n", "2,nan\n"), "line 26 force_kN", "nan");
  expect_error(replaced(good_, "2,4\n", "inf,4\n"), "line 26 elongation_mm", "inf");
  expect_error(replaced(good_, "2,4\n", "2,1e999\n"), "line 26 force_kN", "1e999");
  expect_error(replaced(good_, "2,4\n", "2,4x\n"), "line 26 force_kN", "4x");
  expect_error(replaced(good_, "# force_scale: 0.5\n", "# force_scale: 0\n"), "force_scale", "0");
}

TEST_F(ReferenceReader, WrongColumnCountIsRejected) {
  expect_error(replaced(good_, "2,4\n", "2,4,5\n"), "line 26", "2,4,5");
  expect_error(replaced(good_, "2,4\n", "2\n"), "line 26", "2");
}

TEST_F(ReferenceReader, LoadingBranchRunningBackwardsIsRejected) {
  expect_error(replaced(good_, "2,4\n", "0.5,4\n"), "line 26 elongation_mm", "0.5");
}

TEST_F(ReferenceReader, HeaderAndPointCountMustMatchTheMetadata) {
  expect_error(replaced(good_, "elongation_mm,force_kN\n", "elongation_mm,force_N\n"), "header",
               "elongation_mm,force_N");
  expect_error(replaced(good_, "# points: 3\n", "# points: 4\n"), "points", "4");
}

TEST_F(ReferenceReader, UnitSuffixedKeysMustUseTheDeformationUnit) {
  expect_error(replaced(good_, "# deformation_offset_mm: -1\n", "# deformation_offset_1: -1\n"),
               "deformation_offset_1", "-1");
}

TEST_F(ReferenceReader, TolerancesMustBePositiveOrTBD) {
  expect_error(replaced(good_, "# tolerance_rms_mm: 0.5\n", "# tolerance_rms_mm: -0.5\n"),
               "tolerance_rms_mm", "-0.5");
  expect_error(replaced(good_, "# tolerance_max_mm: TBD\n", "# tolerance_max_mm: 0.1\n"),
               "tolerance_max_mm", "0.1");  // smaller than tolerance_rms_mm
}

TEST_F(ReferenceReader, UnloadingBranchCarriesNoTolerance) {
  std::string u = replaced(good_, "# id: test1987_x_loading\n", "# id: test1987_x_unloading\n");
  u = replaced(u, "# branch: loading\n", "# branch: unloading\n");
  expect_error(u, "tolerance_rms_mm", "0.5", "test1987_x_unloading.csv");
}

TEST_F(ReferenceReader, IdMustMatchTheFileNameAndBranch) {
  expect_error(good_, "id", "test1987_x_loading", "test1987_y_loading.csv");
  expect_error(replaced(good_, "# branch: loading\n", "# branch: loop\n# loading_rows: 1-3\n"
                                                      "# unloading_rows: 3-1\n"),
               "id", "test1987_x_loading");
}

TEST_F(ReferenceReader, FormatAndLineEndingsAreChecked) {
  expect_error(replaced(good_, "footbench-reference-1", "footbench-reference-2"), "format",
               "footbench-reference-2");
  expect_error(replaced(good_, "2,4\n", "2,4\r\n"), "line 26", "");
  expect_error(replaced(good_, "2,4\n", "2,4\n\n"), "line 27", "");
  expect_error(replaced(good_, "3,6\n", "3,6\n# late: key\n"), "line 28", "# late: key");
}

TEST_F(ReferenceReader, ForceInBodyWeightsNeedsTheBodyWeight) {
  std::string bw = replaced(good_, "# y_column: force_kN\n", "# y_column: force_bw\n");
  bw = replaced(bw, "elongation_mm,force_kN\n", "elongation_mm,force_bw\n");
  expect_error(bw, "body_weight_N", "");
  const ReferenceCurve c = read_reference_curve(write(
      "test1987_x_loading.csv", replaced(bw, "# points: 3\n", "# points: 3\n# body_weight_N: 600\n")));
  EXPECT_EQ(*c.body_weight_N, 600.0);
  EXPECT_EQ(c.force_unit, "bw");
}

class ReferenceLoopReader : public ReferenceReader {
 protected:
  std::string loop(const std::string& loading_rows, const std::string& unloading_rows) {
    std::string s = replaced(good_, "# id: test1987_x_loading\n", "# id: test1987_x_loop\n");
    s = replaced(s, "# branch: loading\n", "# branch: loop\n# loading_rows: " + loading_rows +
                                               "\n# unloading_rows: " + unloading_rows + "\n");
    s = replaced(s, "# points: 3\n", "# points: 5\n");
    // Rows: 1 (1,2) 2 (2,4) 3 (3,6) peak, 4 (2,3) 5 (0.5,1) back down.
    return replaced(s, "3,6\n", "3,6\n2,3\n0.5,1\n");
  }
};

TEST_F(ReferenceLoopReader, LoadingRowsPickTheBranch) {
  const ReferenceCurve c =
      read_reference_curve(write("test1987_x_loop.csv", loop("5,1-3", "3-5")));
  EXPECT_EQ(c.loading_rows, (std::vector<int>{5, 1, 2, 3}));
  const auto b = c.loading_branch();
  EXPECT_EQ(b.force, (std::vector<double>{0.5, 1, 2, 3}));
  EXPECT_EQ(b.deformation, (std::vector<double>{0, 1, 3, 5}));
  EXPECT_EQ(c.unloading_branch().force, (std::vector<double>{3, 1.5, 0.5}));
}

TEST_F(ReferenceLoopReader, BadRowListsAreRejected) {
  expect_error(loop("1-6", "3-5"), "loading_rows", "1-6", "test1987_x_loop.csv");   // row 6
  expect_error(loop("1-3,2", "3-5"), "loading_rows", "1-3,2", "test1987_x_loop.csv");  // twice
  expect_error(loop("3-1", "3-5"), "loading_rows", "3-1", "test1987_x_loop.csv");
  expect_error(loop("1,x", "3-5"), "loading_rows", "1,x", "test1987_x_loop.csv");
  expect_error(loop("1-4", "3-5"), "line 30 elongation_mm", "2", "test1987_x_loop.csv");
  expect_error(replaced(loop("1-3", "3-5"), "# unloading_rows: 3-5\n", ""), "unloading_rows", "",
               "test1987_x_loop.csv");
  // Row lists belong to loop files only.
  expect_error(replaced(good_, "# points: 3\n", "# points: 3\n# loading_rows: 1-3\n"),
               "loading_rows", "1-3");
}

}  // namespace
}  // namespace footbench
