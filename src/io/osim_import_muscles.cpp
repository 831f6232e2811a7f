// Muscles of the OpenSim importer (osim_import_detail.hpp): Thelen2003Muscle,
// Millard2012EquilibriumMuscle and DeGrooteFregly2016Muscle read as De Groote et al. (2016)
// muscles, and the settings' [[import.muscle_rules]] applied to them.
#include <set>
#include <string>
#include <vector>

#include "io/input_error.hpp"
#include "io/model_writer.hpp"
#include "io/osim_import_detail.hpp"

namespace footbench::osim_import_detail {

bool Importer::is_muscle_type(const std::string& type) {
  static const std::set<std::string> kMuscleTypes = {
      "Thelen2003Muscle", "Millard2012EquilibriumMuscle", "DeGrooteFregly2016Muscle"};
  return kMuscleTypes.count(type) > 0;
}

void Importer::import_muscle(pugi::xml_node f) {
  const std::string name = f.attribute("name").value();
  const double lopt = child_number(src_, f, "optimal_fiber_length");
  double vmax_norm = 10.0;
  std::string vnote = "max_contraction_velocity absent: OpenSim default 10 l_opt/s";
  if (f.child("max_contraction_velocity")) {
    vmax_norm = child_number(src_, f, "max_contraction_velocity");
    vnote = "max_contraction_velocity " + format_float(vmax_norm) + " l_opt/s";
  }
  toml::table m{{"name", name},
                {"max_isometric_force", child_number(src_, f, "max_isometric_force")},
                {"optimal_fiber_length", lopt},
                {"tendon_slack_length", child_number(src_, f, "tendon_slack_length")},
                {"pennation_at_optimal", child_number(src_, f, "pennation_angle_at_optimal")},
                {"max_contraction_velocity", vmax_norm * lopt},
                {"tendon_stiffness", 35.0},
                {"passive_shift", 1.0},
                {"passive_scale", 1.0},
                {"strength", 1.0}};
  if (!import_path(f, m)) return;
  std::string source = note_source(f) + "; " + vnote +
                       "; not in the .osim, importer values: tendon_stiffness 35, passive_shift "
                       "1, passive_scale 1, strength 1 (De Groote et al. 2016 without shifts)";
  if (whole_body_)
    source += "; read as the De Groote et al. (2016) model, the other " + std::string(f.name()) +
              " properties (curve parameters, time constants) are not used (De Groote et al. 2016; docs/gait.md)";
  m.insert("source", source);
  muscles_out_.push_back(std::move(m));
  muscle_names_.push_back(name);
}

// [[import.muscle_rules]]: each sets muscle keys of the model format on every imported muscle
// whose name contains one of `name_contains` (PredSim matches muscle names by substring), or on
// all muscles with `all = true`; rules apply in order, before the [[muscles]] entries. A rule that
// matches no muscle is an error. The report lists what each rule set, with its source.
void apply_muscle_rules(toml::table& doc, const toml::array& rules, const std::string& file,
                        ImportReport& report) {
  const ModelSectionSpec& spec = *find_model_section("muscles");
  toml::array* muscles = doc["muscles"].as_array();
  for (std::size_t i = 0; i < rules.size(); ++i) {
    const toml::table& rule = *rules.get(i)->as_table();
    const std::string label = "import.muscle_rules[" + std::to_string(i) + "]";
    std::vector<std::string> contains;
    bool all = false;
    std::string source, settings_text;
    toml::table values;
    for (auto&& [k, v] : rule) {
      const std::string key(k.str());
      if (key == "name_contains") {
        const toml::array* a = v.as_array();
        if (!a || a->empty())
          throw InputError(file, label + ".name_contains", node_text(v), "must be a non-empty array of strings");
        for (const toml::node& e : *a) {
          const auto str = e.value<std::string>();
          if (!str || str->empty())
            throw InputError(file, label + ".name_contains", node_text(v), "must be an array of non-empty strings");
          contains.push_back(*str);
        }
      } else if (key == "all") {
        if (!v.is_boolean() || !v.as_boolean()->get())
          throw InputError(file, label + ".all", node_text(v), "must be true (or leave it out and give name_contains)");
        all = true;
      } else if (key == "source") {
        if (!v.is_string()) throw InputError(file, label + ".source", node_text(v), "must be a string");
        source = v.as_string()->get();
      } else if (key == "name" || key == "path" || key == "wraps" || !find_model_key(spec, key)) {
        throw InputError(file, label + "." + key, node_text(v),
                         "unknown key (allowed: name_contains or all, source, and the muscle keys "
                         "of the model format except name, path, wraps)");
      } else {
        values.insert(key, v);
        const std::string shown = v.is_floating_point() ? format_float(v.as_floating_point()->get())
                                                        : node_text(v);
        settings_text += (settings_text.empty() ? "" : ", ") + key + " = " + shown;
      }
    }
    if (all == !contains.empty())
      throw InputError(file, label, "", "needs exactly one of name_contains and all = true");
    if (values.empty()) throw InputError(file, label, "", "sets no muscle key");
    std::string matched;
    int count = 0;
    if (muscles)
      for (toml::node& m : *muscles) {
        toml::table& t = *m.as_table();
        const std::string name = t["name"].value_or(std::string());
        bool hit = all;
        for (const std::string& c : contains) hit = hit || name.find(c) != std::string::npos;
        if (!hit) continue;
        for (auto&& [k, v] : values) t.insert_or_assign(k, v);
        t.insert_or_assign("source", t["source"].value_or(std::string()) + " | settings: " + label +
                                         ": " + settings_text);
        matched += (matched.empty() ? "" : ", ") + name;
        ++count;
      }
    if (count == 0) throw InputError(file, label, "", "matches no imported muscle");
    report.notes.push_back(label + " (" + (source.empty() ? "no source" : source) + "): " +
                           settings_text + " on " + std::to_string(count) + " muscles" +
                           (all ? "" : ": " + matched));
  }
}

}  // namespace footbench::osim_import_detail
