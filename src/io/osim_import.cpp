// OpenSim 4.x -> footbench model importer; see osim_import.hpp and docs/opensim-import.md. This
// file: the entry (import_osim), the run of each mode and the header; the parts are listed in
// osim_import_detail.hpp.
#include "io/osim_import.hpp"

#include <charconv>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

#include "io/input_error.hpp"
#include "io/input_file.hpp"
#include "io/model_writer.hpp"
#include "io/osim_import_detail.hpp"
#include "io/sha256.hpp"

namespace footbench {

namespace osim_import_detail {

namespace {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
// Names of the expected D'Hondt subsystem (D'Hondt et al. 2024 contact spheres; D'Hondt et al. 2024
// midtarsal ligaments; D'Hondt et al. 2024 model), for the checks.

const std::vector<std::string> kExpectedMuscles = {
    "med_gas", "lat_gas",  "soleus",   "tib_post", "flex_dig", "flex_hal", "tib_ant",
    "per_brev", "per_long", "per_tert", "ext_dig",  "ext_hal",  "FDB"};
const std::vector<std::string> kExpectedLigaments = {
    "LongPlantar1",         "LongPlantar2",
    "LongPlantar3",         "LongPlantar4",
    "CalcaneoCuboidPlantar1Mus", "CalcaneoCuboidPlantar2Mus",
    "CalcaneoNavicularPlantar1Mus", "CalcaneoNavicularPlantar2Mus",
    "CalcaneoNavicularPlantar3Mus", "CalcaneoCuboidDorsalMus",
    "CalcaneoNavicularBifurcateMus", "CalcaneoCuboidBifurcateMus"};
const std::vector<std::string> kExpectedSpheres = {"heel", "hindfoot_lat", "forefoot_lat",
                                                   "forefoot_med", "hallux"};

void check_names(ImportReport& r, const std::string& what, const std::vector<std::string>& expected,
                 const std::vector<std::string>& got, const std::string& side,
                 const std::string& ref) {
  std::set<std::string> want, have(got.begin(), got.end());
  for (const std::string& e : expected) want.insert(e + "_" + side);
  std::string missing, extra;
  for (const std::string& w : want)
    if (!have.count(w)) missing += (missing.empty() ? "" : ", ") + w;
  for (const std::string& h : have)
    if (!want.count(h)) extra += (extra.empty() ? "" : ", ") + h;
  if (missing.empty() && extra.empty())
    r.checks.push_back("ok: " + std::to_string(got.size()) + " " + what + ", as " + ref);
  else
    r.checks.push_back("MISMATCH: " + std::to_string(got.size()) + " " + what + " instead of the " +
                       std::to_string(want.size()) + " of " + ref +
                       (missing.empty() ? "" : "; missing: " + missing) +
                       (extra.empty() ? "" : "; extra: " + extra));
}

}  // namespace

Importer::Importer(const std::string& path, const OsimImportOptions& opt, bool whole_body)
    : opt_(opt), whole_body_(whole_body) {
  src_.file = path;
  src_.file_name = fs::path(path).filename().string();
  root_ = opt.root.empty() ? "tibia_" + opt.side : opt.root;
}

void Importer::load() {
  if (!fs::exists(src_.file)) fail(src_, "", "", "cannot read file: no such file");
  // Only a regular file of bounded size (io/input_file.hpp), parsed from memory.
  const std::string text = read_input_file(src_.file, src_.file);
  const pugi::xml_parse_result ok = xml_.load_buffer(text.data(), text.size());
  if (!ok)
    fail(src_, "", "", std::string("XML parse error: ") + ok.description() + " at byte offset " +
                           std::to_string(ok.offset));
  pugi::xml_node doc = xml_.child("OpenSimDocument");
  if (!doc) fail(src_, "/OpenSimDocument", "", "missing element (not an OpenSim model file)");
  const std::string version = doc.attribute("Version").value();
  long v = 0;
  std::from_chars(version.data(), version.data() + version.size(), v);
  if (v < 40000)
    fail(src_, "/OpenSimDocument/@Version", dq(version),
         "an OpenSim 4.x model (Version >= 40000) is required");
  model_ = require_child(src_, doc, "Model");
  for (pugi::xml_node b : element_children(require_child(src_, require_child(src_, model_, "BodySet"),
                                                          "objects"))) {
    if (std::string(b.name()) != "Body")
      fail(src_, xpath(b), "", "unsupported element in BodySet (expected Body)");
    body_nodes_[b.attribute("name").value()] = b;
  }
}

void Importer::read_joints() {
  pugi::xml_node objs = require_child(src_, require_child(src_, model_, "JointSet"), "objects");
  for (pugi::xml_node jn : element_children(objs)) {
    Joint j;
    j.name = jn.attribute("name").value();
    j.type = jn.name();
    j.node = jn;
    joints_.push_back(j);
  }
}

// Does an element refer to a subsystem body or coordinate (by name or by a path ending in it)?
bool Importer::touches_subsystem(pugi::xml_node n) const {
  bool hit = false;
  std::function<void(pugi::xml_node)> walk = [&](pugi::xml_node x) {
    for (pugi::xml_node c : x.children()) {
      if (hit) return;
      if (c.type() == pugi::node_pcdata) {
        for (const std::string& w : split_ws(c.value())) {
          const std::string last = last_component(w);
          if (bodies_.count(last) || coordinate_names_.count(last))
            hit = true;
        }
      } else if (c.type() == pugi::node_element) {
        walk(c);
      }
    }
  };
  walk(n);
  return hit;
}

void Importer::scan_other_sets() {
  if (pugi::xml_node ms = model_.child("MarkerSet")) {
    std::string names;
    int count = 0;
    for (pugi::xml_node m : element_children(ms.child("objects"))) {
      pugi::xml_node s = m.child("socket_parent_frame");
      const std::string body = s ? last_component(trim(s.text().get())) : "";
      if (in_subsystem(body)) {
        names += (names.empty() ? "" : ", ") + std::string(m.attribute("name").value()) + " (" +
                 body + ")";
        ++count;
      } else {
        report_.ignored[m.name()]++;
      }
    }
    if (count)
      report_.not_imported.push_back(
          std::to_string(count) +
          (whole_body_ ? " MarkerSet markers (no counterpart in footbench-model-1): "
                       : " MarkerSet markers on the subsystem (no counterpart in footbench-model-1; "
                         "stations come from the settings): ") +
          names);
  }
  if (pugi::xml_node cs = model_.child("ConstraintSet"))
    for (pugi::xml_node c : element_children(cs.child("objects"))) {
      if (touches_subsystem(c))
        report_.unsupported.push_back(unsupported_text(c, "constraint on the subsystem"));
      else
        report_.ignored[c.name()]++;
    }
  if (pugi::xml_node cs = model_.child("ControllerSet"))
    for (pugi::xml_node c : element_children(cs.child("objects"))) report_.ignored[c.name()]++;
  if (pugi::xml_node ps = model_.child("ProbeSet"))
    for (pugi::xml_node c : element_children(ps.child("objects"))) report_.ignored[c.name()]++;
  for (pugi::xml_node c : element_children(model_.child("ComponentSet").child("objects")))
    report_.unsupported.push_back(unsupported_text(c, "components are not imported"));
}

ImportResult Importer::run() {
  load();
  read_joints();
  if (whole_body_) return run_whole_body();
  select_subsystem();
  import_bodies_and_joints();
  import_wrap_objects();
  import_forces();
  scan_other_sets();
  check_subsystem_names();

  ImportResult r;
  toml::table& d = r.document;
  const std::string model_name = model_.attribute("name").value();
  d.insert("format", "footbench-model-1");
  d.insert("name", model_name + ": " + root_ + " subsystem");
  d.insert("source", "OpenSim model " + model_name + " (" + src_.file_name + "): " + root_ +
                         " and its descendants, imported by footbench import-osim "
                         "(docs/opensim-import.md)");
  d.insert("gravity", to_array(child_vec3(src_, model_, "gravity")));
  insert_sections(d);
  r.report = report_;
  return r;
}

// The muscles, ligaments and contact spheres found, checked against the published D'Hondt et al.
// 2024 model.
void Importer::check_subsystem_names() {
  const std::string& side = opt_.side;
  check_names(report_, "muscles with a path point on a foot body", kExpectedMuscles, muscle_names_,
              side, "the published D'Hondt et al. 2024 model");
  std::vector<std::string> ligs = kExpectedLigaments;
  ligs.push_back("PlantarFascia");
  check_names(report_, "ligaments (12 midtarsal bundles and the plantar fascia)", ligs,
              ligament_names_, side, "the published D'Hondt et al. 2024 model");
  check_names(report_, "contact spheres", kExpectedSpheres, sphere_names_, side,
              "the published D'Hondt et al. 2024 model");
}

// The imported sections of the document (the writer orders them as the format does).
void Importer::insert_sections(toml::table& d) const {
  d.insert("bodies", bodies_out_);
  if (!frames_out_.empty()) d.insert("frames", frames_out_);
  d.insert("joints", joints_out_);
  d.insert("coordinates", coords_out_);
  if (!cylinders_out_.empty()) d.insert("wrap_cylinders", cylinders_out_);
  if (floor_height_)
    d.insert("floor", toml::table{{"height", *floor_height_},
                                  {"source", src_.file_name + " ContactHalfSpace " + floor_name_ +
                                                 " on ground (solid y < height)"}});
  if (!spheres_out_.empty()) d.insert("contact_spheres", spheres_out_);
  if (fascia_out_) d.insert("plantar_fascia", *fascia_out_);        // tibia-foot: one table
  if (!fasciae_out_.empty()) d.insert("plantar_fascia", fasciae_out_);  // whole body: one per foot
  if (!ligaments_out_.empty()) d.insert("ligaments", ligaments_out_);
  if (!muscles_out_.empty()) d.insert("muscles", muscles_out_);
  if (!actuators_out_.empty()) d.insert("actuators", actuators_out_);
}

ImportResult Importer::run_whole_body() {
  select_whole_body();
  import_whole_body_joints();
  import_wrap_objects();
  import_forces();
  scan_other_sets();
  report_whole_body_notes();

  ImportResult r;
  toml::table& d = r.document;
  const std::string model_name = model_.attribute("name").value();
  d.insert("format", "footbench-model-1");
  d.insert("name", model_name + ": whole body");
  d.insert("source", "OpenSim model " + model_name + " (" + src_.file_name +
                         "): the whole model, imported by footbench import-osim "
                         "(docs/opensim-import.md)");
  if (model_.child("gravity")) {
    d.insert("gravity", to_array(child_vec3(src_, model_, "gravity")));
  } else {
    d.insert("gravity", to_array(V3{0, -9.80665, 0}));
    report_.notes.push_back("no <gravity>: OpenSim default (0, -9.80665, 0) m/s^2");
  }
  insert_sections(d);
  r.report = report_;
  return r;
}

// What the whole-body import left out or read with a convention, and the counts, first.
void Importer::report_whole_body_notes() {
  std::map<std::string, int> visuals;  // attached geometry, by type
  for (const std::string& b : body_order_)
    for (pugi::xml_node g : element_children(body_nodes_.at(b).child("attached_geometry")))
      visuals[g.name()]++;
  if (!visuals.empty()) {
    std::string list;
    for (const auto& [type, n] : visuals) list += (list.empty() ? "" : ", ") + std::to_string(n) + " " + type;
    report_.notes.push_back("visual geometry (attached_geometry) is not imported: " + list);
  }
  if (moving_locations_ignored_ > 0)
    report_.notes.push_back(std::to_string(moving_locations_ignored_) +
                            " MovingPathPoint <location> elements ignored (OpenSim overwrites them: "
                            "the point is its x, y, z functions)");
  if (!moving_coordinates_.empty()) {
    std::string list;
    for (const std::string& c : moving_coordinates_) list += (list.empty() ? "" : ", ") + c;
    report_.notes.push_back("MovingPathPoint functions are evaluated at the coordinate value; OpenSim "
                            "4 clamps it to the coordinate range first (MovingPathPoint::getLocation), "
                            "so the two differ outside the range of " + list);
  }
  for (const std::string& u : unknown_contact_properties_)
    report_.notes.push_back("SmoothSphereHalfSpaceForce elements that are no OpenSim 4 property, "
                            "ignored (as OpenSim ignores them): " + u);
  std::ostringstream counts;
  counts << "imported: " << bodies_out_.size() << " bodies, " << joints_out_.size() << " joints, "
         << coords_out_.size() << " coordinates, " << muscles_out_.size() << " muscles, "
         << fasciae_out_.size() << " plantar fasciae, " << ligaments_out_.size() << " ligaments, "
         << spheres_out_.size() << " contact spheres, " << actuators_out_.size() << " actuators, "
         << cylinders_out_.size() << " wrap cylinders";
  report_.notes.insert(report_.notes.begin(), counts.str());
}

}  // namespace osim_import_detail

namespace {

namespace fs = std::filesystem;
using osim_import_detail::dq;

// SHA-256 of an input file, for the header (io/sha256.hpp); unreadable: InputError naming it.
std::string sha256_of_file(const std::string& path) {
  if (!std::ifstream(path, std::ios::binary)) throw InputError(path, "", "", "cannot read file");
  return sha256_file(path);
}

// The settings file as a TOML table (empty: none); a parse error names the line and column.
toml::table read_settings_file(const std::string& path) {
  toml::table settings;
  if (path.empty()) return settings;
  if (!fs::exists(path)) throw InputError(path, "", "", "cannot read file: no such file");
  try {
    settings = toml::parse(read_input_file(path, path), path);
  } catch (const toml::parse_error& e) {
    std::ostringstream where;
    where << "line " << e.source().begin.line << ", column " << e.source().begin.column;
    throw InputError(path, where.str(), "", std::string(e.description()));
  }
  return settings;
}

// Header: how the file was made, from what, and the import report.
std::vector<std::string> import_header(const std::string& osim_path, const OsimImportOptions& options,
                                       const ImportReport& report, bool whole_body) {
  auto shown = [](const std::string& p) {
    // Lexical, not canonical: a shared/ folder reached through a symbolic link keeps its name.
    const fs::path base = fs::absolute(FOOTBENCH_SOURCE_DIR).lexically_normal();
    const fs::path abs = fs::absolute(p).lexically_normal();
    const fs::path rel = abs.lexically_relative(base);
    return rel.empty() ? p : rel.generic_string();
  };
  auto file_line = [&](const std::string& what, const std::string& p) {
    std::error_code ec;
    const auto size = fs::file_size(p, ec);
    return what + ": " + shown(p) + " (" + std::to_string(size) + " bytes, SHA-256 " +
           sha256_of_file(p) + ")";
  };
  std::string cmd = "footbench import-osim " + shown(osim_path);
  if (!options.settings_path.empty()) cmd += " --settings " + shown(options.settings_path);
  if (options.side != "r") cmd += " --side " + options.side;
  if (!options.root.empty()) cmd += " --root " + options.root;
  cmd += " --out " + (options.out_path.empty() ? std::string("-") : shown(options.out_path));
  std::vector<std::string> h;
  h.push_back("GENERATED FILE - do not edit by hand. Made by the footbench OpenSim importer");
  h.push_back("(src/io/osim_import.cpp, docs/opensim-import.md) with, from the repository root:");
  h.push_back("  " + cmd);
  h.push_back(file_line("OpenSim model", osim_path));
  if (!options.settings_path.empty()) h.push_back(file_line("settings", options.settings_path));
  h.push_back("");
  h.push_back("Import report");
  for (const std::string& c : report.checks) h.push_back("  check " + c);
  if (report.unsupported.empty())
    h.push_back(whole_body ? "  unsupported elements: none"
                           : "  unsupported elements on the subsystem: none");
  for (const std::string& u : report.unsupported) h.push_back("  " + u);
  for (const std::string& n : report.not_imported) h.push_back("  not imported: " + n);
  for (const std::string& n : report.notes) h.push_back("  note: " + n);
  std::string ignored;
  int total = 0;
  for (const auto& [type, n] : report.ignored) {
    ignored += (ignored.empty() ? "" : ", ") + std::to_string(n) + " " + type;
    total += n;
  }
  if (!whole_body)
    h.push_back("  outside the subsystem, ignored: " + std::to_string(total) + " elements (" +
                ignored + ")");
  else if (total > 0)
    h.push_back("  ignored: " + std::to_string(total) + " elements (" + ignored + ")");
  return h;
}

}  // namespace

bool ImportReport::has_mismatch() const {
  for (const std::string& c : checks)
    if (c.rfind("MISMATCH", 0) == 0) return true;
  return false;
}

ImportResult import_osim(const std::string& osim_path, const OsimImportOptions& options) {
  using namespace osim_import_detail;
  if (options.side != "r" && options.side != "l")
    throw InputError("", "--side", dq(options.side), "must be r or l");
  toml::table settings = read_settings_file(options.settings_path);
  const ImportSettings how = read_import_settings(settings, options.settings_path);
  if (how.whole_body && (options.side != "r" || !options.root.empty()))
    throw InputError(options.settings_path, "import.subsystem", "\"whole_body\"",
                     "--side and --root select a tibia-foot subsystem; leave them out");
  Importer imp(osim_path, options, how.whole_body);
  ImportResult r = imp.run();
  if (!options.settings_path.empty()) {
    apply_muscle_rules(r.document, how.muscle_rules, options.settings_path, r.report);
    settings.erase("import");
    apply_settings(r.document, settings, options.settings_path);
  }
  if (options.law_defaults) complete_law_parameters(r.document, options.law_defaults);
  r.header = import_header(osim_path, options, r.report, how.whole_body);
  return r;
}

std::string import_osim_to_text(const std::string& osim_path, const OsimImportOptions& options,
                                ImportReport* report) {
  ImportResult r = import_osim(osim_path, options);
  if (report) *report = r.report;
  return write_model_toml(r.document, r.header);
}

}  // namespace footbench
