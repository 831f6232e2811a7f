// The command-line forms of validate and fit (--law PART=LAW[:k=v], --param PART.NAME=s:lo:hi,
// --target) turned into model overrides, and every named error they can give. No solves.
#include <gtest/gtest.h>

#include <algorithm>

#include "experiments/experiment.hpp"
#include "fit/law_edits.hpp"
#include "fit/study.hpp"
#include "model/load_model.hpp"

namespace footbench::fit {
namespace {

// The message of the InputError that f throws.
template <typename F>
std::string error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

const Model& nominal() {
  static const Model m = load_model(default_model_path());
  return m;
}

bool has(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

TEST(LawChoice, PartLawAndParametersAreRead) {
  const LawChoice c = parse_law_choice("plantar_fascia=PlantarFasciaNatali2010:k=3e8, mu=1.5e7");
  EXPECT_EQ(c.part, Part::kPlantarFascia);
  EXPECT_EQ(c.law, "PlantarFasciaNatali2010");
  EXPECT_EQ(c.parameters, (std::map<std::string, double>{{"k", 3e8}, {"mu", 1.5e7}}));
  EXPECT_TRUE(c.text_parameters.empty());
}

TEST(LawChoice, TableParameterIsTextAndMadeAbsolute) {
  const LawChoice c = parse_law_choice("spring=TabulatedStressStrain:table=tables/x.csv", "/data/run");
  EXPECT_EQ(c.text_parameters.at("table"), "/data/run/tables/x.csv");
  EXPECT_TRUE(c.parameters.empty());
}

TEST(LawChoice, UnknownPartIsNamed) {
  EXPECT_EQ(error_of([] { parse_law_choice("fascia=PlantarFasciaNatali2010"); }),
            "command line: --law = \"fascia=PlantarFasciaNatali2010\": unknown part \"fascia\" "
            "(known: plantar_fascia, long_plantar, short_plantar, spring, other, ligaments, contact)");
}

TEST(LawChoice, UnknownLawIsNamedWithTheKnownOnes) {
  const std::string e = error_of([] { parse_law_choice("spring=LigamentHooke"); });
  EXPECT_EQ(e.rfind("command line: --law = \"spring=LigamentHooke\": unknown path-force law "
                    "\"LigamentHooke\" for part spring (known: PlantarFasciaNatali2010, ",
                    0),
            0u)
      << e;
  EXPECT_EQ(error_of([] { parse_law_choice("contact=PlantarFasciaNatali2010"); }),
            "command line: --law = \"contact=PlantarFasciaNatali2010\": unknown contact law "
            "\"PlantarFasciaNatali2010\" for part contact (known: SmoothHuntCrossleyContact)");
}

TEST(LawChoice, UnknownParameterIsNamedWithTheKnownOnes) {
  EXPECT_EQ(error_of([] { parse_law_choice("ligaments=LigamentGefen2002Exponential:c4=1"); }),
            "command line: --law = \"ligaments=LigamentGefen2002Exponential:c4=1\": unknown "
            "parameter \"c4\" of LigamentGefen2002Exponential (known: c1, c2, c3)");
}

TEST(LawChoice, NonNumericValueIsNamed) {
  EXPECT_EQ(error_of([] { parse_law_choice("plantar_fascia=PlantarFasciaNatali2010:k=stiff"); }),
            "command line: --law = \"plantar_fascia=PlantarFasciaNatali2010:k=stiff\": parameter k "
            "of PlantarFasciaNatali2010 = \"stiff\": must be a finite number");
}

TEST(LawChoice, OverlappingPartsAreRejected) {
  const std::vector<LawChoice> laws = {parse_law_choice("ligaments=LigamentGefen2002Exponential"),
                                       parse_law_choice("spring=LigamentGefen2002Polynomial")};
  EXPECT_EQ(error_of([&] { check_law_choices(nominal(), laws); }),
            "command line: --law = \"spring=LigamentGefen2002Polynomial\": part spring overlaps part "
            "ligaments of --law ligaments=LigamentGefen2002Exponential: give each element one law");
}

TEST(LawChoice, GroupEditsNameEveryBundleOfTheGroup) {
  const LawChoice c = parse_law_choice("long_plantar=LigamentGefen2002Exponential:c1=9e6");
  const ModelEdits e = law_choice_edits(nominal(), {c});
  // The nominal model has four long plantar bundles (LongPlantar1_r .. LongPlantar4_r).
  ASSERT_EQ(e.every_case.size(), 8u);
  EXPECT_TRUE(has(e.every_case, "ligaments[LongPlantar1_r].law=\"LigamentGefen2002Exponential\""));
  EXPECT_TRUE(has(e.every_case, "ligaments[LongPlantar4_r].parameters.c1=9e+06"));
  EXPECT_TRUE(e.nominal_fascia_cases.empty());
}

TEST(LawChoice, FasciaEditsGoOnlyIntoCasesWithTheNominalFasciaLaw) {
  const Experiment ker = load_experiment(experiment_path("ker1987"));
  const ModelEdits e =
      law_choice_edits(nominal(), {parse_law_choice("plantar_fascia=PlantarFasciaLinear")});
  std::vector<bool> changed;
  const Experiment c = apply_edits(ker, "PlantarFasciaNatali2010", e, &changed);
  // Case 1 uses Natali (edited); case 2 names Gefen on purpose and cases 3-7 remove the fascia.
  EXPECT_EQ(changed, (std::vector<bool>{true, false, false, false, false, false, false}));
  EXPECT_EQ(c.cases[0].model_overrides.back(), "plantar_fascia.law=\"PlantarFasciaLinear\"");
  // The edited model loads: the override meets the model file's rules.
  const Model m = load_model(default_model_path(), c.cases[0].model_overrides);
  EXPECT_STREQ(law_name(m.plantar_fascia()->law), "PlantarFasciaLinear");
}

TEST(FitParameter, StartAndBoundsAreRead) {
  FitParameter p = parse_fit_parameter("plantar_fascia.k=254.02e6:100e6:600e6");
  check_fit_parameter(nominal(), {}, p);
  EXPECT_EQ(p.part, Part::kPlantarFascia);
  EXPECT_EQ(p.name, "k");
  EXPECT_EQ(p.start, 254.02e6);
  EXPECT_EQ(p.lo, 100e6);
  EXPECT_EQ(p.hi, 600e6);
  EXPECT_EQ(p.unit, "Pa");
  EXPECT_EQ(p.law, "PlantarFasciaNatali2010");
  ModelEdits e;
  add_parameter_edits(nominal(), p, 3.5e8, e);
  EXPECT_EQ(e.nominal_fascia_cases, (std::vector<std::string>{"plantar_fascia.parameters.k=3.5e+08"}));
}

TEST(FitParameter, BoundsMustContainTheStart) {
  EXPECT_EQ(error_of([] { parse_fit_parameter("plantar_fascia.k=700e6:100e6:600e6"); }),
            "command line: --param = \"plantar_fascia.k=700e6:100e6:600e6\": START = 7e+08 is outside the "
            "bounds [1e+08, 6e+08]");
}

TEST(FitParameter, LoMustBeBelowHi) {
  EXPECT_EQ(error_of([] { parse_fit_parameter("spring.c1=8e6:9e6:9e6"); }),
            "command line: --param = \"spring.c1=8e6:9e6:9e6\": bounds must satisfy LO < HI (LO = "
            "9e+06, HI = 9e+06)");
  EXPECT_NE(error_of([] { parse_fit_parameter("spring.c1=8e6:9e6:7e6"); }).find("LO < HI"),
            std::string::npos);
}

TEST(FitParameter, MalformedTextIsNamed) {
  EXPECT_EQ(error_of([] { parse_fit_parameter("plantar_fascia.k=2e8:1e8"); }),
            "command line: --param = \"plantar_fascia.k=2e8:1e8\": must read PART.NAME=START:LO:HI "
            "(three numbers separated by ':')");
  EXPECT_EQ(error_of([] { parse_fit_parameter("plantar_fascia.k=2e8:1e8:x"); }),
            "command line: --param = \"plantar_fascia.k=2e8:1e8:x\": HI = \"x\": must be a finite number");
  EXPECT_EQ(error_of([] { parse_fit_parameter("k=2e8:1e8:3e8"); }),
            "command line: --param = \"k=2e8:1e8:3e8\": must read PART.NAME=START:LO:HI");
}

TEST(FitParameter, UnknownPartIsNamed) {
  EXPECT_NE(error_of([] { parse_fit_parameter("tendon.k=2e8:1e8:3e8"); }).find("unknown part \"tendon\""),
            std::string::npos);
}

TEST(FitParameter, UnknownParameterOfThePartsLawIsNamed) {
  FitParameter p = parse_fit_parameter("plantar_fascia.c1=1e7:1e6:1e8");
  EXPECT_EQ(error_of([&] { check_fit_parameter(nominal(), {}, p); }),
            "command line: --param = \"plantar_fascia.c1=1e7:1e6:1e8\": unknown parameter \"c1\" of "
            "PlantarFasciaNatali2010 (law of PlantarFascia_r; its numeric parameters: mu, k, alpha, "
            "poisson_ratio, step_gain, step_offset)");
  // With a --law choice the parameter belongs to the candidate law.
  FitParameter q = parse_fit_parameter("plantar_fascia.youngs_modulus=3.5e8:1e8:1e9");
  check_fit_parameter(nominal(), {parse_law_choice("plantar_fascia=PlantarFasciaLinear")}, q);
  EXPECT_EQ(q.law, "PlantarFasciaLinear");
}

TEST(FitParameter, BoundsOutsideTheLawsRangeAreNamed) {
  FitParameter p = parse_fit_parameter("plantar_fascia.poisson_ratio=0.4:0.1:0.6");
  EXPECT_EQ(error_of([&] { check_fit_parameter(nominal(), {}, p); }),
            "command line: --param = \"plantar_fascia.poisson_ratio=0.4:0.1:0.6\": bounds [0.1, 0.6] "
            "leave the admissible range of PlantarFasciaNatali2010.poisson_ratio "
            "(>= 0, <= 0.5)");
}

TEST(Targets, CaseCurveAndExperimentCaseFormsResolve) {
  const std::vector<Experiment> ex = {load_experiment(experiment_path("ker1987")),
                                      load_experiment(experiment_path("yawar2021"))};
  const std::vector<Target> t = resolve_targets(ex, {"ker1987_a_intact", "yawar2021/toe15", "4_no_fascia_no_intrinsic"});
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].label(), "ker1987/1_intact_natali");  // first case compared with Ker a
  EXPECT_EQ(t[1].reference, "yawar2021_toe15");
  EXPECT_EQ(t[2].reference, "ker1987_c_fascia_and_intrinsic_removed");
  // toe15's displacement is measured from toe0's highest ankle: toe0 is solved too.
  const Experiment r = reduce_to_targets(ex[1], t);
  ASSERT_EQ(r.cases.size(), 2u);
  EXPECT_EQ(r.cases[0].name, "toe0");
  EXPECT_EQ(r.cases[1].name, "toe15");
}

TEST(Targets, UnknownOrUncomparableTargetsAreNamed) {
  const std::vector<Experiment> ex = {load_experiment(experiment_path("ker1987"))};
  EXPECT_NE(error_of([&] { resolve_targets(ex, {"ker1987_z"}); })
                .find("command line: --target = \"ker1987_z\": no case or reference curve of that name"),
            std::string::npos);
  EXPECT_EQ(error_of([&] { resolve_targets(ex, {"3_no_fascia"}); }),
            "command line: --target = \"3_no_fascia\": case ker1987/3_no_fascia has no reference "
            "curve to fit to");
  EXPECT_EQ(error_of([&] { resolve_targets(ex, {"ker1987/1_intact_natali", "ker1987_a_intact"}); }),
            "command line: --target = \"ker1987_a_intact\": target ker1987/1_intact_natali given twice");
}

}  // namespace
}  // namespace footbench::fit
