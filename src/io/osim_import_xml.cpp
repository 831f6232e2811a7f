// XML helpers of the OpenSim importer (osim_import_detail.hpp): numbers, vectors, booleans and
// frame paths read from elements, and OpenSim functions as model-format function tables.
#include <charconv>
#include <cmath>
#include <sstream>

#include "io/input_error.hpp"
#include "io/osim_import_detail.hpp"

namespace footbench::osim_import_detail {

std::string xpath(pugi::xml_node n) {
  std::vector<std::string> parts;
  for (; n && n.type() == pugi::node_element; n = n.parent()) {
    std::string p = n.name();
    if (pugi::xml_attribute a = n.attribute("name")) p += "[@name='" + std::string(a.value()) + "']";
    parts.push_back(p);
  }
  std::string out;
  for (auto it = parts.rbegin(); it != parts.rend(); ++it) out += "/" + *it;
  return out;
}

std::vector<std::string> split_ws(std::string_view s) {
  std::vector<std::string> out;
  std::istringstream in{std::string(s)};
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

std::string dq(std::string_view s) {
  std::string out = "\"";
  out += s;
  out += '"';
  return out;
}

[[noreturn]] void fail(const Source& src, const std::string& where, const std::string& value,
                       const std::string& rule) {
  throw InputError(src.file, where, value, rule);
}

std::string element_label(pugi::xml_node n) {
  // (Built by appending: GCC 12 warns falsely, -Werror=restrict, on "literal" + string here.)
  std::string s = "<";
  s += n.name();
  if (pugi::xml_attribute a = n.attribute("name")) s += " name=\"" + std::string(a.value()) + "\"";
  return s + ">";
}

std::string unsupported_text(pugi::xml_node n, const std::string& why) {
  return "unsupported OpenSim element " + element_label(n) + " at " + xpath(n) +
         (why.empty() ? "" : ": " + why);
}

pugi::xml_node require_child(const Source& src, pugi::xml_node n, const char* name) {
  pugi::xml_node c = n.child(name);
  if (!c) fail(src, xpath(n) + "/" + name, "", "missing element");
  return c;
}

namespace {

double parse_number_text(const Source& src, const std::string& where, const std::string& t) {
  double v = 0;
  const char* b = t.data();
  const char* e = t.data() + t.size();
  if (!t.empty() && *b == '+') ++b;
  auto [p, ec] = std::from_chars(b, e, v);
  if (t.empty() || ec != std::errc() || p != e || !std::isfinite(v))
    fail(src, where, dq(t), "not a finite number");
  return v;
}

}  // namespace

std::vector<double> numbers_of(const Source& src, pugi::xml_node el, std::size_t count) {
  const std::string text(trim(el.text().get()));
  const std::vector<std::string> words = split_ws(text);
  if (words.size() != count)
    fail(src, xpath(el), dq(text), "expected " + std::to_string(count) + " numbers");
  std::vector<double> out;
  for (const std::string& w : words) out.push_back(parse_number_text(src, xpath(el), w));
  return out;
}

double child_number(const Source& src, pugi::xml_node n, const char* name) {
  return numbers_of(src, require_child(src, n, name), 1)[0];
}

V3 child_vec3(const Source& src, pugi::xml_node n, const char* name) {
  const auto v = numbers_of(src, require_child(src, n, name), 3);
  return {v[0], v[1], v[2]};
}

bool child_bool(const Source& src, pugi::xml_node n, const char* name) {
  pugi::xml_node c = require_child(src, n, name);
  const std::string t(trim(c.text().get()));
  if (t == "true") return true;
  if (t == "false") return false;
  fail(src, xpath(c), dq(t), "expected true or false");
}

std::string child_text(const Source& src, pugi::xml_node n, const char* name) {
  return std::string(trim(require_child(src, n, name).text().get()));
}

std::string last_component(std::string_view path) {
  const auto p = path.find_last_of('/');
  return std::string(p == std::string_view::npos ? path : path.substr(p + 1));
}

// "/bodyset/X" -> X, "/ground" -> "ground"; anything else is not supported.
std::string body_of_frame_path(const Source& src, pugi::xml_node socket) {
  const std::string t(trim(socket.text().get()));
  if (t == "/ground" || t == "ground") return "ground";
  if (t.rfind("/bodyset/", 0) == 0 && t.find('/', 9) == std::string::npos) return t.substr(9);
  fail(src, xpath(socket), dq(t),
       "unsupported frame path (expected /bodyset/NAME or /ground)");
}

std::vector<pugi::xml_node> element_children(pugi::xml_node n) {
  std::vector<pugi::xml_node> out;
  for (pugi::xml_node c : n.children())
    if (c.type() == pugi::node_element) out.push_back(c);
  return out;
}

toml::array to_array(const V3& v) { return toml::array{v[0], v[1], v[2]}; }
toml::array to_array(const std::vector<double>& v) {
  toml::array a;
  for (double x : v) a.push_back(x);
  return a;
}

// An OpenSim Function element as a model-format function table ({type, value | slope, intercept
// | x, y, scale}); a MultiplierFunction's scale multiplies (nested ones too). `context` names the
// user of the function in messages; a SimmSpline is refused unless `spline_ok`.
toml::table osim_function(const Source& src, pugi::xml_node f, bool spline_ok,
                          const std::string& context) {
  const std::string type = f.name();
  if (type == "MultiplierFunction") {
    const double scale = child_number(src, f, "scale");
    const auto inner = element_children(require_child(src, f, "function"));
    if (inner.size() != 1)
      fail(src, xpath(f) + "/function", "", "a MultiplierFunction holds exactly one function");
    toml::table t = osim_function(src, inner[0], spline_ok, context);
    t.insert_or_assign("scale", t["scale"].value_or(1.0) * scale);
    return t;
  }
  if (type == "Constant") return toml::table{{"type", "constant"}, {"value", child_number(src, f, "value")}};
  if (type == "LinearFunction") {
    const auto c = numbers_of(src, require_child(src, f, "coefficients"), 2);
    return toml::table{{"type", "linear"}, {"slope", c[0]}, {"intercept", c[1]}};
  }
  if (type == "SimmSpline" && spline_ok) {
    const std::string xs(trim(require_child(src, f, "x").text().get()));
    const std::size_t n = split_ws(xs).size();
    if (n < 2) fail(src, xpath(f.child("x")), dq(xs), "a SimmSpline needs at least 2 knots");
    return toml::table{{"type", "simm_spline"},
                       {"x", to_array(numbers_of(src, f.child("x"), n))},
                       {"y", to_array(numbers_of(src, require_child(src, f, "y"), n))}};
  }
  fail(src, xpath(f), "",
       unsupported_text(f, context + std::string(": supported functions are Constant, "
                                                 "LinearFunction") +
                               (spline_ok ? ", SimmSpline" : "") +
                               " and a MultiplierFunction of those"));
}

}  // namespace footbench::osim_import_detail
