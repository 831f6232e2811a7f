#include "plot/law_plot.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "io/input_error.hpp"
#include "laws/muscle_degroote2016.hpp"
#include "laws/registry.hpp"

namespace footbench::plot {
namespace {

constexpr const char* kMuscleName = "MuscleDeGroote2016";
constexpr const char* kTendonName = "TendonDeGroote2016";

// Parameters of the two Hill pseudo-laws (defaults: De Groote et al. 2016).
constexpr ParamSpec kMuscleParams[] = {
    {"activation", 1.0, "1", 1.0, 0.0, 1.0},
    {"passive_shift", 0.9, "1", 10.0},
    {"passive_scale", 1.0, "1", 10.0, 0.0, HUGE_VAL, true},
};
constexpr ParamSpec kTendonParams[] = {
    {"tendon_stiffness", 35.0, "1", 1e3, 0.0, HUGE_VAL, true},
};

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

bool parse_double(const std::string& s, double& v) {
  if (s.empty()) return false;
  const char* b = s.data();
  const char* e = b + s.size();
  if (*b == '+') ++b;
  const auto r = std::from_chars(b, e, v);
  return r.ec == std::errc() && r.ptr == e;
}

std::string join(const std::vector<std::string>& v, const char* sep = ", ") {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : sep) + s;
  return out;
}

void add_item(LawRequest& r, const std::string& item, const std::string& option) {
  const auto eq = item.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("", option, "\"" + item + "\"", "must read name=value");
  const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
  if (r.parameters.count(key) || r.text_parameters.count(key))
    throw InputError("", option, "\"" + item + "\"", "parameter " + key + " given twice for " + r.name);
  double v = 0;
  if (parse_double(value, v)) r.parameters[key] = v;
  else r.text_parameters[key] = value;
}

std::string request_label(const LawRequest& r) {
  std::vector<std::string> items;
  for (const auto& [k, v] : r.parameters) items.push_back(k + " = " + gp_number(v));
  for (const auto& [k, v] : r.text_parameters) items.push_back(k + " = " + v);
  return items.empty() ? r.name : r.name + " (" + join(items) + ")";
}

std::vector<double> samples(std::pair<double, double> range, std::size_t n) {
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i)
    x[i] = range.first + (range.second - range.first) * static_cast<double>(i) /
                             static_cast<double>(n - 1);
  return x;
}

void check_finite(const Curve& c, const std::string& law, const char* x_unit) {
  for (std::size_t i = 0; i < c.y.size(); ++i)
    if (!std::isfinite(c.y[i]))
      throw InputError("", "--range", gp_number(c.x[i]) + " " + x_unit,
                       "law " + law + " is not finite there (" + to_text(c.y[i]) +
                           "); choose a range inside its domain");
}

}  // namespace

LawKind law_kind(const std::string& name) {
  if (contains(path_force_law_names(), name)) return LawKind::kPathForce;
  if (contains(contact_law_names(), name)) return LawKind::kContact;
  if (contains(coordinate_moment_law_names(), name)) return LawKind::kCoordinateMoment;
  if (name == kMuscleName) return LawKind::kMuscleFiber;
  if (name == kTendonName) return LawKind::kTendon;
  throw InputError("", "law", "\"" + name + "\"",
                   "unknown law (known: " + join(plottable_law_names()) + ")");
}

std::vector<std::string> plottable_law_names() {
  std::vector<std::string> out = path_force_law_names();
  for (const auto& n : contact_law_names()) out.push_back(n);
  for (const auto& n : coordinate_moment_law_names()) out.push_back(n);
  out.push_back(kMuscleName);
  out.push_back(kTendonName);
  return out;
}

std::pair<double, double> parse_range(const std::string& text, const std::string& option) {
  const auto colon = text.find(':', text.empty() ? 0 : 1);  // "-1:5": skip a leading sign
  double a = 0, b = 0;
  if (colon == std::string::npos || !parse_double(text.substr(0, colon), a) ||
      !parse_double(text.substr(colon + 1), b))
    throw InputError("", option, "\"" + text + "\"", "must read a:b with two numbers");
  if (!std::isfinite(a) || !std::isfinite(b) || !(a < b))
    throw InputError("", option, "\"" + text + "\"", "must have finite a < b");
  return {a, b};
}

LawRequest parse_law_request(const std::string& text, const std::vector<std::string>& common) {
  LawRequest r;
  const auto colon = text.find(':');
  r.name = text.substr(0, colon);
  law_kind(r.name);  // unknown name: InputError now, before parameters
  if (colon != std::string::npos) {
    std::string rest = text.substr(colon + 1);
    std::size_t at = 0;
    while (at <= rest.size()) {
      const auto comma = rest.find(',', at);
      const std::string item = rest.substr(at, comma == std::string::npos ? std::string::npos : comma - at);
      add_item(r, item, "law " + r.name);
      if (comma == std::string::npos) break;
      at = comma + 1;
    }
  }
  for (const auto& item : common) add_item(r, item, "--param");
  return r;
}

namespace {

// The figure's title, axis labels and caption for a kind of law, with the options it needs
// checked; returns the x range (the kind's default unless --range).
std::pair<double, double> set_up_axes(LawKind kind, const LawPlotOptions& options, CurveFigure& fig) {
  std::pair<double, double> range;
  switch (kind) {
    case LawKind::kPathForce:
      if (!(options.slack_length > 0))
        throw InputError("", "--slack-length", to_text(options.slack_length), "must be > 0");
      if (!(options.area >= 0)) throw InputError("", "--area", to_text(options.area), "must be >= 0");
      range = options.range.value_or(std::pair{-1.0, 6.0});
      fig.title = "Tension against strain";
      fig.x_label = "strain l/l_s − 1 (%)";
      fig.y_label = "tension (N)";
      fig.caption.push_back("slack length l_s = " + gp_number(options.slack_length) +
                            " m, cross-section A = " + gp_number(options.area * 1e6) + " mm²");
      break;
    case LawKind::kContact:
      if (!(options.radius > 0)) throw InputError("", "--radius", to_text(options.radius), "must be > 0");
      range = options.range.value_or(std::pair{-2.0, 8.0});
      fig.title = "Contact normal force against indentation";
      fig.x_label = "indentation (mm)";
      fig.y_label = "normal force (N)";
      fig.caption.push_back("sphere radius " + gp_number(options.radius * 1e3) +
                            " mm, at rest (normal velocity 0)");
      break;
    case LawKind::kCoordinateMoment:
      range = options.range.value_or(std::pair{-40.0, 40.0});
      fig.title = "Moment against coordinate angle";
      fig.x_label = "coordinate angle (°)";
      fig.y_label = "moment (N·m)";
      break;
    case LawKind::kMuscleFiber:
      range = options.range.value_or(std::pair{0.4, 1.8});
      fig.title = "Hill fibre force-length (De Groote 2016)";
      fig.x_label = "normalised fibre length l_M/l_opt (–)";
      fig.y_label = "normalised fibre force (–)";
      fig.caption.push_back("solid: active + passive; dashed: active a·fL·fV(0); dotted: passive");
      break;
    case LawKind::kTendon:
      range = options.range.value_or(std::pair{0.0, 6.0});
      fig.title = "Hill tendon force-strain (De Groote 2016)";
      fig.x_label = "tendon strain l_T/l_ts − 1 (%)";
      fig.y_label = "normalised tendon force (–)";
      break;
  }
  return range;
}

// Hill fibre force-length: total, active a·fL·fV(0) (dashed) and passive (dotted).
void add_muscle_fiber_curves(const LawRequest& r, Curve c, const std::string& key, CurveFigure& fig) {
  if (!r.text_parameters.empty())
    throw InputError("", key, r.text_parameters.begin()->first, "must be a number");
  const ParamValues p = resolve_parameters(kMuscleParams, r.parameters, r.name, "", key);
  const std::string label = c.label;
  Curve active = c, passive = c;
  active.label = label + ", active";
  active.dash = 2;
  passive.label = label + ", passive";
  passive.dash = 3;
  c.label = label + ", total";
  const double fv0 = hill::force_velocity(0.0);
  for (double l : c.x) {
    active.y.push_back(p[0] * hill::active_force_length(l) * fv0);
    passive.y.push_back(hill::passive_force_length(l, p[1], p[2]));
    c.y.push_back(active.y.back() + passive.y.back());
  }
  for (const Curve* k : {&c, &active, &passive}) check_finite(*k, r.name, "");
  fig.curves.push_back(std::move(c));
  fig.curves.push_back(std::move(active));
  fig.curves.push_back(std::move(passive));
}

// The curve (a muscle: three) of one law request at the samples of `c.x`.
void add_law_curves(LawKind kind, const LawRequest& r, Curve c, const LawPlotOptions& options, CurveFigure& fig) {
  const std::string key = "plot law " + r.name;
  const std::vector<double>& xs = c.x;
  switch (kind) {
    case LawKind::kPathForce: {
      const PathForceLaw law =
          make_path_force_law(r.name, r.parameters, r.text_parameters, "", key);
      for (double s : xs) {
        const double len = options.slack_length * (1.0 + s / 100.0);
        c.y.push_back(path_force(law, len, options.slack_length, options.area));
      }
      check_finite(c, r.name, "%");
      break;
    }
    case LawKind::kContact: {
      if (!r.text_parameters.empty())
        throw InputError("", key, r.text_parameters.begin()->first,
                         "contact laws take numeric parameters only");
      const ContactLaw law = make_contact_law(r.name, r.parameters, "", key);
      for (double d : xs) c.y.push_back(contact_normal_force(law, d / 1000.0, 0.0, options.radius));
      check_finite(c, r.name, "mm");
      break;
    }
    case LawKind::kCoordinateMoment: {
      const CoordinateMomentLaw law =
          make_coordinate_moment_law(r.name, r.parameters, r.text_parameters, "", key);
      for (double q : xs) c.y.push_back(coordinate_moment(law, q * M_PI / 180.0));
      check_finite(c, r.name, "°");
      break;
    }
    case LawKind::kMuscleFiber:
      add_muscle_fiber_curves(r, std::move(c), key, fig);
      return;
    case LawKind::kTendon: {
      if (!r.text_parameters.empty())
        throw InputError("", key, r.text_parameters.begin()->first, "must be a number");
      const ParamValues p = resolve_parameters(kTendonParams, r.parameters, r.name, "", key);
      const double shift = hill::tendon_shift(p[0]);
      for (double s : xs) c.y.push_back(hill::tendon_force_norm(1.0 + s / 100.0, p[0], shift));
      check_finite(c, r.name, "%");
      break;
    }
  }
  fig.curves.push_back(std::move(c));
}

}  // namespace

CurveFigure law_curves(const std::vector<LawRequest>& laws, const LawPlotOptions& options) {
  if (laws.empty()) throw InputError("", "law", "", "name at least one law");
  if (options.samples < 2) throw InputError("", "samples", std::to_string(options.samples), "must be >= 2");
  const LawKind kind = law_kind(laws.front().name);
  for (const auto& r : laws)
    if (law_kind(r.name) != kind)
      throw InputError("", "law", "\"" + r.name + "\"",
                       "laws overlaid in one plot must be of one kind (" + laws.front().name +
                           " is not the same kind as " + r.name + ")");
  CurveFigure fig;
  const std::pair<double, double> range = set_up_axes(kind, options, fig);
  const std::vector<double> xs = samples(range, options.samples);
  int colour = 0;
  for (const auto& r : laws) {
    Curve c;
    c.label = request_label(r);
    c.x = xs;
    c.colour = colour;
    add_law_curves(kind, r, std::move(c), options, fig);
    ++colour;
  }
  return fig;
}

}  // namespace footbench::plot
