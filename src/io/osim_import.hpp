// Import of an OpenSim 4.x model (.osim, XML read with pugixml) into the footbench model format
// (docs/model-format.md); see docs/opensim-import.md. Two modes, chosen by the settings file's
// `[import] subsystem`: "tibia_foot" (the default, below) and "whole_body": every body, every
// CustomJoint with its full SpatialTransform (LinearFunction, Constant, MultiplierFunction of
// those; any other function refused by name), PinJoint, PlanarJoint, WeldJoint, offset-frame
// orientations, Coordinates with OpenSim's defaults, moving and conditional path points, wrap
// cylinders, Thelen2003Muscle / DeGrooteFregly2016Muscle / Millard2012EquilibriumMuscle read as
// De Groote 2016, Ligaments (one plantar fascia per foot), contact and
// ActivationCoordinateActuators; `[[import.muscle_rules]]` set muscle keys by name substring.
//
// Tibia-foot subsystem: the root body (tibia_<side>) and its descendants; the root's parent joint
// is replaced by the static-test rig `ground_tibia` (rig6); the root's parent body (femur_<side>)
// becomes a massless frame attached to the root by the inverted parent joint (it carries the
// gastrocnemius origins). Imported: bodies, CustomJoint (pin form only) and WeldJoint, coordinates, wrap
// cylinders, Thelen2003Muscle / Millard2012EquilibriumMuscle and Ligament paths with a point on a
// body below the root, SmoothSphereHalfSpaceForce with its sphere and the floor half-space.
// Every other element on the subsystem is reported by name; elements outside it are counted.
//
// Conversions: Ligament pcsa_force (D'Hondt convention: cross-section in mm^2) -> area in m^2
// (divided by 1e6); resting_length -> slack_length; OpenSim PathWrap range (1-based) -> 0-based;
// max_contraction_velocity (in l_opt/s, OpenSim default 10 when absent) -> m/s.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <toml++/toml.h>

namespace footbench {

// The published numeric parameters of a law chosen by name, for a model section
// (model/law_defaults.hpp's default_law_parameters: io/ knows no laws, so the caller passes it).
using LawDefaults = std::function<std::vector<std::pair<std::string, double>>(const std::string& section,
                                                                              const std::string& law)>;

struct OsimImportOptions {
  std::string side = "r";      // "r" or "l": suffix of the subsystem's names (tibia-foot only)
  std::string root;            // root body; empty: "tibia_<side>" (tibia-foot only)
  std::string settings_path;   // settings overlay (TOML); empty: none
  std::string out_path;        // where the result goes (for the header's command line only)
  // After the settings, every element with a law (fascia, ligaments, contact spheres, coordinate
  // moments) is completed with the parameters of its law that neither the .osim nor the settings
  // give, so that the model file lists them all. Empty: not completed (the document then does
  // not validate; for tests of the import's other parts).
  LawDefaults law_defaults;
};

// What the import did, for stderr and the output file's header comment.
struct ImportReport {
  // "unsupported OpenSim element <Type name="X"> at XPATH: reason" (on the subsystem, not imported).
  std::vector<std::string> unsupported;
  // Elements on the subsystem without a counterpart in the model format (markers, ...).
  std::vector<std::string> not_imported;
  // Checks against the expected D'Hondt subsystem (D'Hondt et al. 2024 midtarsal ligaments; D'Hondt
  // et al. 2024 model; D'Hondt et al. 2024 contact spheres): "ok: ..." or "MISMATCH: ...".
  std::vector<std::string> checks;
  // Conversion notes (defaults applied, tolerances).
  std::vector<std::string> notes;
  // Elements outside the subsystem, counted by OpenSim type.
  std::map<std::string, int> ignored;
  bool has_mismatch() const;
};

struct ImportResult {
  toml::table document;  // the model document (settings already applied if given)
  ImportReport report;
  std::vector<std::string> header;  // header comment lines (generated-by, hashes, report)
};

// Read `osim_path` and the settings, and build the model document. Throws InputError for
// malformed or unsupported input (file, element path, value, rule). The document is not validated
// here (io knows nothing of the model): the import-osim command reads the text back with the
// model reader before writing it.
ImportResult import_osim(const std::string& osim_path, const OsimImportOptions& options);

// Overlay a settings document on a model document. Merge rule: entries of [[...]] sections match
// by `name` and override the keys given (`source` strings are appended, `parameters` merge key by
// key); a new name is appended if it is a complete entry; plain tables merge key by key; any key
// that matches nothing (unknown section, key not in the model format, incomplete new entry) is an
// InputError naming `settings_file` and the key.
void apply_settings(toml::table& document, const toml::table& settings,
                    const std::string& settings_file);

// import_osim + write_model_toml: the model file text.
std::string import_osim_to_text(const std::string& osim_path, const OsimImportOptions& options,
                                ImportReport* report = nullptr);

}  // namespace footbench
