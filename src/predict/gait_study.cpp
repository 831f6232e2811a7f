#include "predict/gait_study.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "io/toml_reader.hpp"
#include "laws/registry.hpp"
#include "model/law_defaults.hpp"
#include "model/load_model.hpp"
#include "model/toml_overrides.hpp"
#include "model/validate_model.hpp"
#include "ocp/ipopt_solver.hpp"

namespace footbench {
namespace {

constexpr const char* kFormat = "footbench-gait-study-1";
constexpr const char* kGaitNameRule =
    "must be 1 to 64 letters, digits, _ or -, starting with a letter or a digit (it names a folder)";

// One table of settings (defaults or a case) as read, every key optional.
struct CasePatch {
  std::optional<std::string> description, base, model, guess, hessian, ordering;
  std::vector<std::string> set, remove_muscles, fixed_activation;
  std::vector<std::pair<std::string, double>> lock;
  std::optional<AddedCoordinateMoment> insole;
  std::optional<int> mesh_intervals, max_iterations;
  std::optional<double> speed, tolerance, metabolic_smoothing, tendon_force_upper,
      activation_lower, max_wall_time;
  std::optional<std::pair<double, double>> final_time;
  ocp::IpoptOptionList ipopt;
  std::optional<std::vector<DistanceConstraint>> distances;
  std::optional<GaitWeights> weights;
  // [bounds] is taken as a whole: a case that gives it gives every rule it wants.
  struct Bounds {
    std::optional<std::string> file;
    std::optional<double> pelvis_tilt_lower, pelvis_height_guess;
    std::optional<std::pair<double, double>> pelvis_ty, pelvis_height_factors;
  };
  std::optional<Bounds> bounds;
};

const std::vector<std::string> kCaseKeys = {
    "description", "base", "model", "set", "lock", "remove_muscles", "insole",
    "fixed_activation", "mesh_intervals", "speed", "final_time", "tolerance", "max_iterations",
    "max_wall_time", "hessian", "ordering", "ipopt", "guess", "metabolic_smoothing", "tendon_force_upper",
    "activation_lower", "bounds", "distances", "weights"};

// The plausible range of each number of a study file, as model files have theirs
// (model/plausible_ranges.hpp): wide on purpose, they catch unit slips and absurd values (1e308,
// 1e-300), not unusual studies. docs/gait-study-format.md lists them.
struct StudyRange {
  const char* unit;
  double min, max;  // inclusive
};
namespace range {
// Average forward speed: the slowest measured walking is ~0.1 m/s; the fastest human sprint
// peaks at ~12.4 m/s (Bolt, Berlin 2009). The studies use 1.25-1.33 (walking) and 2.7 (running,
// D'Hondt et al. 2024).
constexpr StudyRange kSpeed{"m/s", 0.05, 12.5};
// Bounds of the cycle's duration t_f: a running stride lasts ~0.6 s, a very slow walking stride
// ~2.5 s; PredSim bounds t_f by [0.1, 2] s (Falisse et al. 2019, bounds and scaling).
constexpr StudyRange kFinalTime{"s", 0.01, 10.0};
// The tanh steepness b of the smoothed Bhargava et al. (2004) rate: PredSim uses 10 (gait1018)
// and 100 (D'Hondt et al. 2024); below 1 the smoothing spreads over the whole range of fibre
// velocities, above 1e4 it is a kink to double precision.
constexpr StudyRange kMetabolicSmoothing{"1", 1.0, 1e4};
// Upper bound of the normalised tendon force (F_T / F_max): 25 in PredSim as run (Falisse et al.
// 2019, bounds and scaling; docs/decisions.md); below 1 a muscle could not reach its maximal
// isometric force; 100 is four times PredSim's bound.
constexpr StudyRange kTendonForceUpper{"1", 1.0, 100.0};
// Lower bound of the activations: 0.05 in PredSim (Falisse et al. 2019) and D'Hondt et al. (2024);
// above 0.5 no muscle could relax below half its maximal activation over the whole cycle.
constexpr StudyRange kActivationLower{"1", 0.0, 0.5};
// IPOPT's tolerance: 1e-4 in PredSim; below 1e-10 it asks for more than double precision gives
// an objective of ~1e2, above 1 it accepts any iterate.
constexpr StudyRange kTolerance{"1", 1e-10, 1.0};
// The wall-clock budget of one solve: a second to a year.
constexpr StudyRange kWallTime{"s", 1.0, 3.2e7};
// Each objective weight: the largest of D'Hondt et al. (2024) is 1e6 (arm excitations); three
// decades above, a term of O(1) already outweighs every other by 1e9.
constexpr StudyRange kWeight{"1", 0.0, 1e9};
// Pelvis height (pelvis_ty bounds, its guess): a standing pelvis is 0.5-1.2 m high in adults
// (IG_pelvis_y of PredSim's 1.8 m subject: 0.9385 m); 0.05-3 m also fits a child or a giant.
constexpr StudyRange kPelvisHeight{"m", 0.05, 3.0};
// The factors of the pelvis height rule (PredSim: [0.5, 1.2] x the standing height).
constexpr StudyRange kPelvisHeightFactor{"1", 0.1, 3.0};
// The lower bound of the pelvis tilt: PredSim's is -2.93 deg; any value within a quarter turn.
constexpr StudyRange kPelvisTilt{"rad", -1.5707963267948966, 1.5707963267948966};
// Distance bounds between bodies (PredSim: 0.09-0.18 m lower, 2 m upper): body size (the tallest
// human is 2.7 m).
constexpr StudyRange kDistance{"m", 0.0, 5.0};
// Values of locked coordinates: model/plausible_ranges.hpp's coordinate values (rad or m).
constexpr StudyRange kLockValue{"rad or m", -100.0, 100.0};
}  // namespace range

std::string range_rule(const StudyRange& g) {
  return "outside the plausible range [" + number_text(g.min) + ", " + number_text(g.max) + "] " + g.unit;
}

double in_range(const TableReader& r, std::string_view k, double v, const StudyRange& g) {
  if (!(v >= g.min && v <= g.max)) r.fail(k, range_rule(g));
  return v;
}

double positive(const TableReader& r, std::string_view k, const StudyRange& g) {
  const double v = r.get_float(k);
  if (!(v > 0)) r.fail(k, "must be > 0");
  return in_range(r, k, v, g);
}

std::pair<double, double> interval(const TableReader& r, std::string_view k, bool positive_only,
                                   const StudyRange& g) {
  const std::vector<double> v = r.get_floats(k, 2);
  if (!(v[0] < v[1])) r.fail(k, "must be [lower, upper] with lower < upper");
  if (positive_only && !(v[0] > 0)) r.fail(k, "must be > 0");
  in_range(r, k, v[0], g);
  in_range(r, k, v[1], g);
  return {v[0], v[1]};
}

// [insole]: a coordinate moment the case adds to the model.
AddedCoordinateMoment read_insole(const TableReader& r) {
  const TableReader t = r.get_table("insole", {"law", "coordinates", "parameters"});
  AddedCoordinateMoment m;
  m.law = t.get_string("law");
  m.coordinates = t.get_strings("coordinates");
  if (m.coordinates.empty()) t.fail("coordinates", "must name at least one coordinate");
  if (t.has("parameters"))
    for (const auto& [name, value] : t.get_float_table("parameters")) m.parameters[name] = value;
  // The law and its parameters are checked here, so that the study names the error.
  (void)make_coordinate_moment_law(m.law, m.parameters, r.file(), t.key("law"));
  return m;
}

// ipopt = { NAME = VALUE, ... }: IPOPT options by name; footbench's own settings have their own keys.
ocp::IpoptOptionList read_ipopt_options(const TableReader& r) {
  ocp::IpoptOptionList options;
  const std::vector<std::string>& own = ocp::ipopt_options_set_by_fields();
  for (const auto& [name, value] : r.get_table("ipopt")) {
    const std::string n(name.str());
    const std::string key = r.key("ipopt") + "." + n;
    if (std::find(own.begin(), own.end(), n) != own.end())
      throw InputError(r.file(), key, "", "is set by footbench's own keys (tolerance, max_iterations, hessian, ordering, ...)");
    if (const auto* v = value.as_string()) options.emplace_back(n, v->get());
    else if (const auto* i = value.as_integer()) {
      if (i->get() < std::numeric_limits<int>::min() || i->get() > std::numeric_limits<int>::max())
        throw InputError(r.file(), key, std::to_string(i->get()), "must fit in a 32-bit integer (an IPOPT option)");
      options.emplace_back(n, static_cast<int>(i->get()));
    }
    else if (const auto* f = value.as_floating_point()) {
      if (!std::isfinite(f->get())) throw InputError(r.file(), key, number_text(f->get()), "must be a finite number");
      // IPOPT takes 1e19 and beyond as infinity (nlp_upper_bound_inf): a larger number is no setting.
      if (std::abs(f->get()) > 1e20) throw InputError(r.file(), key, number_text(f->get()), "must lie in [-1e20, 1e20]");
      options.emplace_back(n, f->get());
    }
    else throw InputError(r.file(), key, "", "must be a string, an integer or a number (an IPOPT option)");
  }
  return options;
}

// [bounds], taken as a whole; a file relative to the study's folder (`resolve`).
template <typename Resolve>
CasePatch::Bounds read_bounds(const TableReader& r, const Resolve& resolve) {
  const TableReader b = r.get_table(
      "bounds", {"file", "pelvis_tilt_lower", "pelvis_ty", "pelvis_height_guess",
                 "pelvis_height_factors"});
  CasePatch::Bounds bp;
  if (b.has("file")) bp.file = resolve(b.get_string("file"));
  if (b.has("pelvis_tilt_lower"))
    bp.pelvis_tilt_lower = in_range(b, "pelvis_tilt_lower", b.get_float("pelvis_tilt_lower"), range::kPelvisTilt);
  if (b.has("pelvis_ty")) bp.pelvis_ty = interval(b, "pelvis_ty", true, range::kPelvisHeight);
  if (b.has("pelvis_height_guess"))
    bp.pelvis_height_guess = positive(b, "pelvis_height_guess", range::kPelvisHeight);
  if (b.has("pelvis_height_factors"))
    bp.pelvis_height_factors = interval(b, "pelvis_height_factors", true, range::kPelvisHeightFactor);
  return bp;
}

// [[distances]]: bounds on the distance between two bodies [m].
std::vector<DistanceConstraint> read_distances(const TableReader& r) {
  std::vector<DistanceConstraint> d;
  for (const TableEntry& e : r.get_table_array("distances")) {
    const TableReader t(*e.table, r.file(), e.path, {"body1", "body2", "lower", "upper"});
    DistanceConstraint c;
    c.body1 = t.get_string("body1");
    c.body2 = t.get_string("body2");
    c.lower = t.get_float("lower");
    c.upper = t.get_float("upper");
    if (!(c.lower >= 0)) t.fail("lower", "must be >= 0 (m)");
    in_range(t, "lower", c.lower, range::kDistance);
    if (!(c.upper > c.lower)) t.fail("upper", "must be > lower (m)");
    in_range(t, "upper", c.upper, range::kDistance);
    d.push_back(c);
  }
  return d;
}

// [weights]: every objective weight.
GaitWeights read_weights(const TableReader& r) {
  const TableReader w = r.get_table("weights", {"metabolic", "activation", "joint_acceleration",
                                                "limit_torque", "slack", "arm_excitation"});
  GaitWeights g;
  const auto get = [&](const char* k, double& v) {
    if (!w.has(k)) w.fail(k, "missing key (a weights table gives every weight)");
    v = w.get_float(k);
    if (!(v >= 0)) w.fail(k, "must be >= 0");
    in_range(w, k, v, range::kWeight);
  };
  get("metabolic", g.metabolic);
  get("activation", g.activation);
  get("joint_acceleration", g.joint_acceleration);
  get("limit_torque", g.limit_torque);
  get("slack", g.slack);
  get("arm_excitation", g.arm_excitation);
  return g;
}

CasePatch read_patch(const TableReader& r, const std::filesystem::path& study_dir) {
  CasePatch p;
  const auto resolve = [&](const std::string& s) {
    const std::filesystem::path f(s);
    return (f.is_absolute() ? f : (study_dir / f).lexically_normal()).string();
  };
  if (r.has("description")) p.description = r.get_string("description");
  if (r.has("base")) p.base = r.get_string("base");
  if (r.has("model")) p.model = resolve(r.get_string("model"));
  if (r.has("set")) {
    p.set = r.get_strings("set");
    for (const std::string& s : p.set)
      if (s.find('=') == std::string::npos)
        throw InputError(r.file(), r.key("set"), quote(s), "must be KEY=VALUE");
  }
  if (r.has("lock")) {
    for (const auto& [name, value] : r.get_float_table("lock")) {
      if (!(value >= range::kLockValue.min && value <= range::kLockValue.max))
        throw InputError(r.file(), r.key("lock") + "." + name, number_text(value), range_rule(range::kLockValue));
      p.lock.emplace_back(name, value);
    }
  }
  if (r.has("remove_muscles")) p.remove_muscles = r.get_strings("remove_muscles");
  if (r.has("fixed_activation")) p.fixed_activation = r.get_strings("fixed_activation");
  if (r.has("insole")) p.insole = read_insole(r);
  if (r.has("mesh_intervals")) {
    const std::int64_t n = r.get_int("mesh_intervals");
    if (n < 2 || n > 1000) r.fail("mesh_intervals", "must be an integer from 2 to 1000");
    p.mesh_intervals = static_cast<int>(n);
  }
  if (r.has("speed")) p.speed = positive(r, "speed", range::kSpeed);
  if (r.has("final_time")) p.final_time = interval(r, "final_time", true, range::kFinalTime);
  if (r.has("tolerance")) p.tolerance = positive(r, "tolerance", range::kTolerance);
  if (r.has("max_iterations")) {
    const std::int64_t n = r.get_int("max_iterations");
    if (n < 1 || n > 1000000) r.fail("max_iterations", "must be an integer from 1 to 1000000");
    p.max_iterations = static_cast<int>(n);
  }
  if (r.has("max_wall_time")) p.max_wall_time = positive(r, "max_wall_time", range::kWallTime);
  if (r.has("hessian")) {
    p.hessian = r.get_string("hessian");
    const auto& known = gait_hessians();
    if (std::find(known.begin(), known.end(), *p.hessian) == known.end())
      r.fail("hessian", "must be \"limited_memory\", \"limited_memory_nonlinear\", \"finite_difference\" or \"exact\"");
  }
  if (r.has("ordering")) {
    p.ordering = r.get_string("ordering");
    const auto& known = ocp::mumps_orderings();
    if (std::find(known.begin(), known.end(), *p.ordering) == known.end()) {
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + quote(k);
      r.fail("ordering", "must be one of " + list + " (MUMPS orderings; scotch, amf, amd, pord and qamd are reproducible)");
    }
  }
  if (r.has("ipopt")) p.ipopt = read_ipopt_options(r);
  if (r.has("guess")) {
    p.guess = r.get_string("guess");
    const std::string& g = *p.guess;
    if (g != "quasi_random" && g != "antiphase" && g.rfind("case:", 0) != 0 && g.rfind("trajectory:", 0) != 0)
      r.fail("guess", "must be \"quasi_random\", \"antiphase\", \"trajectory:FILE.mot\" or \"case:NAME\"");
    if (g.rfind("trajectory:", 0) == 0) p.guess = "trajectory:" + resolve(g.substr(11));
  }
  if (r.has("metabolic_smoothing"))
    p.metabolic_smoothing = positive(r, "metabolic_smoothing", range::kMetabolicSmoothing);
  if (r.has("tendon_force_upper")) p.tendon_force_upper = positive(r, "tendon_force_upper", range::kTendonForceUpper);
  if (r.has("activation_lower"))
    p.activation_lower = in_range(r, "activation_lower", r.get_float("activation_lower"), range::kActivationLower);
  if (r.has("bounds")) p.bounds = read_bounds(r, resolve);
  if (r.has("distances")) p.distances = read_distances(r);
  if (r.has("weights")) p.weights = read_weights(r);
  return p;
}

template <typename T>
void take(std::optional<T>& into, const std::optional<T>& from) {
  if (from) into = from;
}

// Overlay `over` on `base` (the merge rules of the header).
CasePatch overlay(CasePatch base, const CasePatch& over) {
  take(base.description, over.description);
  take(base.model, over.model);
  take(base.guess, over.guess);
  take(base.hessian, over.hessian);
  take(base.ordering, over.ordering);
  for (const auto& o : over.ipopt) {  // by name: the case's value replaces its base's
    auto it = std::find_if(base.ipopt.begin(), base.ipopt.end(), [&](const auto& b) { return b.first == o.first; });
    if (it == base.ipopt.end()) base.ipopt.push_back(o);
    else it->second = o.second;
  }
  base.set.insert(base.set.end(), over.set.begin(), over.set.end());
  base.remove_muscles.insert(base.remove_muscles.end(), over.remove_muscles.begin(),
                             over.remove_muscles.end());
  base.fixed_activation.insert(base.fixed_activation.end(), over.fixed_activation.begin(),
                               over.fixed_activation.end());
  for (const auto& l : over.lock) {
    auto it = std::find_if(base.lock.begin(), base.lock.end(),
                           [&](const auto& b) { return b.first == l.first; });
    if (it == base.lock.end())
      base.lock.push_back(l);
    else
      it->second = l.second;
  }
  take(base.insole, over.insole);
  take(base.mesh_intervals, over.mesh_intervals);
  take(base.max_iterations, over.max_iterations);
  take(base.speed, over.speed);
  take(base.tolerance, over.tolerance);
  take(base.metabolic_smoothing, over.metabolic_smoothing);
  take(base.tendon_force_upper, over.tendon_force_upper);
  take(base.activation_lower, over.activation_lower);
  take(base.max_wall_time, over.max_wall_time);
  take(base.final_time, over.final_time);
  take(base.distances, over.distances);
  take(base.weights, over.weights);
  take(base.bounds, over.bounds);
  return base;
}

GaitCase make_case(const std::string& study, const std::string& name, const CasePatch& p,
                   const std::string& file, const std::string& key) {
  GaitCase c;
  c.study = study;
  c.name = name;
  if (!p.description) throw InputError(file, key + ".description", "", "missing key");
  c.description = *p.description;
  if (!p.model)
    throw InputError(file, key + ".model", "",
                     "missing key (give it in [defaults] or in the case)");
  c.model_file = *p.model;
  c.model_overrides = p.set;
  c.lock = p.lock;
  c.remove_muscles = p.remove_muscles;
  c.insole = p.insole;
  GaitOcpSettings& s = c.ocp;
  if (p.mesh_intervals) s.mesh_intervals = *p.mesh_intervals;
  if (p.speed) s.speed = *p.speed;
  if (p.final_time) std::tie(s.final_time_lower, s.final_time_upper) = *p.final_time;
  if (p.activation_lower) s.activation_lower = *p.activation_lower;
  if (p.tendon_force_upper) s.tendon_force_upper = *p.tendon_force_upper;
  if (p.metabolic_smoothing) s.metabolic_smoothing = *p.metabolic_smoothing;
  if (p.weights) s.weights = *p.weights;
  if (p.distances) s.distances = *p.distances;
  s.fixed_activation_muscles = p.fixed_activation;
  if (p.bounds) {
    if (p.bounds->file) s.bounds.default_bounds_file = *p.bounds->file;
    s.bounds.pelvis_tilt_lower = p.bounds->pelvis_tilt_lower;
    s.bounds.pelvis_ty = p.bounds->pelvis_ty;
    if (p.bounds->pelvis_height_guess) s.bounds.pelvis_height_guess = *p.bounds->pelvis_height_guess;
    if (p.bounds->pelvis_height_factors)
      s.bounds.pelvis_height_factors = *p.bounds->pelvis_height_factors;
  }
  if (p.tolerance) c.tolerance = *p.tolerance;
  if (p.max_iterations) c.max_iterations = *p.max_iterations;
  if (p.max_wall_time) c.max_wall_time_s = *p.max_wall_time;
  if (p.hessian) c.hessian = *p.hessian;
  if (p.ordering) c.ordering = *p.ordering;
  c.ipopt_options = p.ipopt;
  const std::string g = p.guess.value_or("quasi_random");
  if (g == "antiphase") {
    c.guess.kind = GuessKind::kAntiphase;
  } else if (g.rfind("case:", 0) == 0) {
    c.guess.kind = GuessKind::kCase;
    c.guess.case_name = g.substr(5);
  } else if (g.rfind("trajectory:", 0) == 0) {
    c.guess.kind = GuessKind::kTrajectory;
    c.guess.file = g.substr(11);
  }
  return c;
}

}  // namespace

std::string GaitGuess::text() const {
  switch (kind) {
    case GuessKind::kQuasiRandom: return "quasi_random";
    case GuessKind::kAntiphase: return "antiphase";
    case GuessKind::kTrajectory: return "trajectory:" + file.string();
    case GuessKind::kCase: return "case:" + case_name;
    case GuessKind::kFile: return file.string();
  }
  return "";
}

const GaitCase& GaitStudy::at(const std::string& case_name) const {
  const auto it = cases.find(case_name);
  if (it == cases.end()) {
    std::string known;
    for (const std::string& n : case_names) known += (known.empty() ? "" : ", ") + n;
    throw InputError(file, "cases", quote(case_name), "unknown case (known: " + known + ")");
  }
  return it->second;
}

std::filesystem::path gait_study_path(const std::string& study) {
  const std::filesystem::path p(study);
  if (p.has_extension() || p.has_parent_path()) return p;
  return std::filesystem::path(FOOTBENCH_SOURCE_DIR) / "experiments" / (study + ".toml");
}

namespace {

GaitStudy gait_study_from_table(const toml::table& root, const std::filesystem::path& path);

}  // namespace

GaitStudy read_gait_study(const std::filesystem::path& path) {
  return gait_study_from_table(parse_toml_file(path, path.string()), path);
}

GaitStudy parse_gait_study(std::string_view text, const std::filesystem::path& path) {
  return gait_study_from_table(parse_toml(text, path.string()), path);
}

namespace {

GaitStudy gait_study_from_table(const toml::table& root, const std::filesystem::path& path) {
  const std::string file = path.string();
  const TableReader r(root, file, "",
                      {"format", "name", "description", "source", "condition_start", "defaults", "cases"});
  if (r.get_string("format") != kFormat) r.fail("format", std::string("must be \"") + kFormat + "\"");
  GaitStudy study;
  study.file = file;
  study.name = r.get_string("name");
  // OUT/<study>/<case>/ of gait predict: both names are folder names (io/toml_reader.hpp,
  // is_identifier), without dots: "STUDY/CASE" on the command line takes a name with a dot for a file.
  if (!is_identifier(study.name) || study.name.find('.') != std::string::npos) r.fail("name", kGaitNameRule);
  study.description = r.get_string("description");
  if (r.has("source")) study.source = r.get_string("source");
  if (r.has("condition_start")) {
    const std::string start = r.get_string("condition_start");
    if (start != "warm" && start != "cold") r.fail("condition_start", "must be \"warm\" or \"cold\"");
    study.warm_conditions = start == "warm";
  }
  const std::filesystem::path dir = path.parent_path();

  const TableReader defaults_reader = r.get_table("defaults", kCaseKeys);
  if (defaults_reader.has("base")) defaults_reader.fail("base", "not allowed in [defaults]");
  const CasePatch defaults = read_patch(defaults_reader, dir);

  const toml::table& cases = r.get_table("cases");
  std::map<std::string, CasePatch> patches;
  for (const auto& [k, node] : cases) {
    const std::string name(k.str());
    const std::string key = "cases." + name;
    if (!is_identifier(name) || name.find('.') != std::string::npos)
      throw InputError(file, "cases", quote(name), std::string("a case name ") + kGaitNameRule);
    if (!node.is_table()) throw InputError(file, key, node_text(node), "must be a table");
    study.case_names.push_back(name);
    patches[name] = read_patch(TableReader(*node.as_table(), file, key, kCaseKeys), dir);
  }
  if (study.case_names.empty()) throw InputError(file, "cases", "", "the study has no case");
  // The table iterates by name: put the cases back in the order of the file.
  std::stable_sort(study.case_names.begin(), study.case_names.end(), [&](const std::string& x, const std::string& y) {
    return cases.get(x)->source().begin.line < cases.get(y)->source().begin.line;
  });

  for (const std::string& name : study.case_names) {
    // The chain of bases, nearest first.
    std::vector<std::string> chain;
    std::string at = name;
    while (patches.at(at).base) {
      const std::string b = *patches.at(at).base;
      if (!patches.count(b))
        throw InputError(file, "cases." + at + ".base", quote(b),
                         "unknown case (a base is another case of this study)");
      if (b == name || std::find(chain.begin(), chain.end(), b) != chain.end())
        throw InputError(file, "cases." + at + ".base", quote(b), "bases form a cycle");
      chain.push_back(b);
      at = b;
    }
    CasePatch merged = defaults;
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      CasePatch p = patches.at(*it);
      p.description.reset();  // a case describes itself
      merged = overlay(merged, p);
    }
    merged = overlay(merged, patches.at(name));
    if (!patches.at(name).description)
      throw InputError(file, "cases." + name + ".description", "", "missing key");
    GaitCase c = make_case(study.name, name, merged, file, "cases." + name);
    c.bases = chain;
    if (c.guess.kind == GuessKind::kCase && !patches.count(c.guess.case_name))
      throw InputError(file, "cases." + name + ".guess", quote(c.guess.text()),
                       "unknown case to warm-start from");
    study.cases.emplace(name, std::move(c));
  }
  return study;
}

}  // namespace

GaitCase find_gait_case(const std::string& text) {
  const auto slash = text.rfind('/');
  if (slash == std::string::npos || slash == 0 || slash + 1 == text.size())
    throw InputError("command line", "case", quote(text),
                     "must be STUDY/CASE, e.g. gait2024/sagittal_4seg");
  const GaitStudy study = read_gait_study(gait_study_path(text.substr(0, slash)));
  return study.at(text.substr(slash + 1));
}

Model load_case_model(const GaitCase& c, const std::vector<std::string>& extra_overrides,
                      const std::vector<LawChoice>& laws) {
  const std::string label = c.model_file.string();
  ModelFileDocument parsed = parse_model_file(c.model_file, label);
  toml::table& root = parsed.root;
  std::vector<std::string> edits = c.model_overrides;
  for (const auto& [coordinate, value] : c.lock) {
    edits.push_back("coordinates[" + coordinate + "].locked=true");
    edits.push_back("coordinates[" + coordinate + "].default=" + number_text(value));
  }
  apply_overrides(root, edits, label + " (study case " + c.label() + ")");
  if (!c.remove_muscles.empty()) {
    toml::array* muscles = root["muscles"].as_array();
    for (const std::string& name : c.remove_muscles) {
      bool found = false;
      if (muscles)
        for (std::size_t i = 0; i < muscles->size(); ++i) {
          const toml::table* t = (*muscles)[i].as_table();
          if (t && t->get("name") && t->get("name")->value<std::string>() == name) {
            muscles->erase(muscles->begin() + static_cast<std::ptrdiff_t>(i));
            found = true;
            break;
          }
        }
      if (!found)
        throw InputError(label + " (study case " + c.label() + ")", "remove_muscles", quote(name),
                         "no muscle of that name in the model");
    }
  }
  if (c.insole) {
    toml::array* moments = root["coordinate_moments"].as_array();
    if (!moments) {
      root.insert("coordinate_moments", toml::array{});
      moments = root["coordinate_moments"].as_array();
    }
    for (const std::string& coordinate : c.insole->coordinates) {
      toml::table t;
      t.insert("name", coordinate + "_insole");
      t.insert("coordinate", coordinate);
      t.insert("law", c.insole->law);
      // The study gives what differs from the law's published parameters; the element lists all.
      toml::table params;
      for (const auto& [k, v] : c.insole->parameters) params.insert(k, v);
      for (const auto& [k, v] : default_law_parameters("coordinate_moments", c.insole->law))
        if (!params.contains(k)) params.insert(k, v);
      t.insert("parameters", params);
      t.insert("in_static_tests", false);
      t.insert("in_gait", true);
      t.insert("source", "study case " + c.label() + ": insole");
      moments->push_back(std::move(t));
    }
  }
  apply_overrides(root, extra_overrides, label);
  return model_from_document(root, label, parsed.sha256, laws);
}

}  // namespace footbench
