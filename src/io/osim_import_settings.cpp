// The settings overlay of the OpenSim importer (osim_import.hpp's apply_settings), the [import]
// table of a settings file, and the completion of every law's parameters.
#include <set>
#include <sstream>
#include <string>

#include "io/input_error.hpp"
#include "io/model_writer.hpp"
#include "io/osim_import_detail.hpp"

namespace footbench {

namespace osim_import_detail {

std::string node_text(const toml::node& v) {
  if (auto s = v.as_string()) return dq(s->get());
  std::ostringstream o;
  v.visit([&](const auto& x) { o << x; });
  return o.str();
}

ImportSettings read_import_settings(const toml::table& settings, const std::string& file) {
  ImportSettings out;
  const toml::node* n = settings.get("import");
  if (!n) return out;
  const toml::table* t = n->as_table();
  if (!t) throw InputError(file, "import", node_text(*n), "must be a table ([import])");
  for (auto&& [k, v] : *t) {
    const std::string key(k.str());
    if (key == "subsystem") {
      const auto s = v.value<std::string>();
      if (!s || (*s != "tibia_foot" && *s != "whole_body"))
        throw InputError(file, "import.subsystem", node_text(v),
                         "must be \"tibia_foot\" (the default) or \"whole_body\"");
      out.whole_body = *s == "whole_body";
    } else if (key == "muscle_rules") {
      const toml::array* a = v.as_array();
      if (!a || !a->is_array_of_tables())
        throw InputError(file, "import.muscle_rules", "", "must be an array of tables ([[import.muscle_rules]])");
      out.muscle_rules = *a;
    } else if (key != "source") {
      throw InputError(file, "import." + key, node_text(v),
                       "unknown key (allowed: subsystem, muscle_rules, source)");
    }
  }
  return out;
}

// Every element with a law lists every numeric parameter of it (docs/model-format.md): those the
// .osim and the settings do not give are the law's published values, written out.
void complete_law_parameters(toml::table& doc, const LawDefaults& defaults) {
  for (const char* section : {"plantar_fascia", "ligaments", "contact_spheres", "coordinate_moments"}) {
    toml::node* node = doc.get(section);
    if (!node) continue;
    auto complete = [&](toml::table& element) {
      const std::optional<std::string> law = element["law"].value<std::string>();
      if (!law) return;
      const auto parameters = defaults(section, *law);
      if (parameters.empty()) return;
      if (!element.contains("parameters")) element.insert("parameters", toml::table{});
      toml::table* given = element["parameters"].as_table();
      if (!given) return;  // the validator names a parameters key that is not a table
      for (const auto& [name, value] : parameters)
        if (!given->contains(name)) given->insert(name, value);
    };
    if (toml::table* t = node->as_table()) complete(*t);
    if (toml::array* a = node->as_array())
      for (toml::node& entry : *a)
        if (toml::table* t = entry.as_table()) complete(*t);
  }
}

}  // namespace osim_import_detail

namespace {

using osim_import_detail::node_text;

std::string entry_name_label(const std::string& section, const toml::table& t, std::size_t i) {
  if (auto n = t["name"].value<std::string>()) return section + "[" + *n + "]";
  return section + "[" + std::to_string(i) + "]";
}

void merge_source(toml::table& into, const toml::node& v, const std::string& file,
                  const std::string& key) {
  if (!v.is_string()) throw InputError(file, key, node_text(v), "source must be a string");
  const std::string add = v.as_string()->get();
  if (auto old = into["source"].value<std::string>())
    into.insert_or_assign("source", *old + " | settings: " + add);
  else
    into.insert_or_assign("source", add);
}

std::set<std::string> document_coordinates(const toml::table& doc) {
  std::set<std::string> out;
  if (const toml::array* a = doc["coordinates"].as_array())
    for (const toml::node& c : *a)
      if (auto n = (*c.as_table())["name"].value<std::string>()) out.insert(*n);
  return out;
}

void merge_table(toml::table& into, const toml::table& from, const ModelSectionSpec& s,
                 const std::string& label, const std::string& file, const toml::table& doc) {
  for (auto&& [k, v] : from) {
    const std::string key(k.str());
    if (key == "name" && s.is_array) continue;
    if (!find_model_key(s, key))
      throw InputError(file, label + "." + key, node_text(v),
                       "unknown key (allowed: " + allowed_keys_text(s) + ")");
    if (key == "source") {
      merge_source(into, v, file, label + ".source");
    } else if (v.is_table() && (key == "parameters" || key == "bounds")) {
      if (!into[key].is_table()) into.insert_or_assign(key, toml::table{});
      toml::table& sub = *into[key].as_table();
      for (auto&& [kk, vv] : *v.as_table()) {
        if (key == "bounds" && !document_coordinates(doc).count(std::string(kk.str())))
          throw InputError(file, label + ".bounds." + std::string(kk.str()), node_text(vv),
                           "no coordinate of that name in the model");
        sub.insert_or_assign(kk.str(), vv);
      }
    } else {
      into.insert_or_assign(key, v);
    }
  }
}

void require_complete(const toml::table& t, const ModelSectionSpec& s, const std::string& label,
                      const std::string& file) {
  std::string missing;
  for (const ModelKeySpec& k : s.keys)
    if (k.required && !t.get(k.key)) missing += (missing.empty() ? "" : ", ") + std::string(k.key);
  if (!missing.empty())
    throw InputError(file, label, "",
                     std::string("matches no ") + s.name + " entry of the import and is not a "
                     "complete new entry (missing: " + missing + ")");
}

}  // namespace

void apply_settings(toml::table& doc, const toml::table& settings, const std::string& file) {
  for (auto&& [k, v] : settings) {
    const std::string key(k.str());
    if (key == "source") {
      merge_source(doc, v, file, "source");
    } else if (key == "name" || key == "gravity") {
      doc.insert_or_assign(key, v);
    } else if (const ModelSectionSpec* s = find_model_section(key)) {
      // A table-or-array section ([plantar_fascia]) follows the form of the import.
      const bool as_array =
          s->is_array || (s->table_or_array && (doc.contains(key) ? doc[key].is_array() : v.is_array()));
      if (s->table_or_array && doc.contains(key) && as_array != v.is_array())
        throw InputError(file, key, "",
                         as_array ? "the import has [[" + key + "]] entries: give [[" + key +
                                        "]] entries matched by name"
                                  : "the import has one [" + key + "] table: give a [" + key +
                                        "] table");
      if (as_array) {
        const toml::array* entries = v.as_array();
        if (!entries || !entries->is_array_of_tables())
          throw InputError(file, key, "", "must be an array of tables ([[" + key + "]])");
        if (!doc[key].is_array()) doc.insert_or_assign(key, toml::array{});
        toml::array& target = *doc[key].as_array();
        for (std::size_t i = 0; i < entries->size(); ++i) {
          const toml::table& e = *entries->get(i)->as_table();
          const std::string label = entry_name_label(key, e, i);
          auto name = e["name"].value<std::string>();
          if (!name)
            throw InputError(file, label + ".name", "", "missing (settings entries match by name)");
          toml::table* match = nullptr;
          for (toml::node& t : target)
            if ((*t.as_table())["name"].value<std::string>() == name) match = t.as_table();
          if (match) {
            merge_table(*match, e, *s, label, file, doc);
          } else {
            toml::table added{{"name", *name}};
            merge_table(added, e, *s, label, file, doc);
            require_complete(added, *s, label, file);
            target.push_back(std::move(added));
          }
        }
      } else {
        const toml::table* t = v.as_table();
        if (!t) throw InputError(file, key, node_text(v), "must be a table ([" + key + "])");
        if (doc[key].is_table()) {
          merge_table(*doc[key].as_table(), *t, *s, key, file, doc);
        } else {
          toml::table added;
          merge_table(added, *t, *s, key, file, doc);
          require_complete(added, *s, key, file);
          doc.insert_or_assign(key, std::move(added));
        }
      }
    } else {
      std::string allowed = "source, name, gravity, import";
      for (const ModelSectionSpec& sec : model_sections()) allowed += ", " + std::string(sec.name);
      throw InputError(file, key, "", "unknown key (allowed: " + allowed + ")");
    }
  }
}

}  // namespace footbench
