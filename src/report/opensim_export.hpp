// The files that let OpenSim (4.x GUI or its tools) replay a footbench gait (docs/opensim-export.md):
//   * the OpenSim model a footbench model was imported from, as named in the generated model
//     file's header (io/osim_import.cpp writes "# OpenSim model: PATH (BYTES bytes, SHA-256 HASH)");
//   * grf_external_loads.xml: one ExternalForce per contact sphere, applied to the body that
//     carries the sphere, force and point expressed in ground, read from grf.mot's columns
//     <sphere>_force_vx/vy/vz (N, on the foot) and <sphere>_force_px/py/pz (m, the contact point
//     where footbench applies it, forces/applied_forces.hpp), no torque: a sphere's force is a
//     point force;
//   * opensim_id_setup.xml: an InverseDynamicsTool setup for that model, a coordinates file and
//     the external loads, without OpenSim's low-pass filter of the coordinates (footbench's
//     id.sto is computed from the unfiltered trajectory), excluding the model's own forces that
//     footbench's id.sto does not subtract (OsimSource::forces_to_exclude).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "model/model.hpp"

namespace footbench {

struct OsimSource {
  std::string path;    // as the importer was given it (relative to the repository root)
  std::string sha256;  // of that .osim file, as the header states it
  // The .osim's own forces that footbench's inverse dynamics does not subtract, so that OpenSim's
  // gives the same net generalized forces: "Muscles", "Actuators" and, by name, every Ligament
  // (plantar fasciae included) and SmoothSphereHalfSpaceForce (the contact, which the external
  // loads replace) the model file's `source` strings name.
  std::vector<std::string> forces_to_exclude;
  std::string file_name() const { return std::filesystem::path(path).filename().string(); }
};

// The .osim named in the header of `model_file` (nullopt if the file has no such header, e.g. a
// hand-written model). Reads only the leading comment lines.
std::optional<OsimSource> osim_source_of(const std::filesystem::path& model_file);

// grf.mot's column prefixes of sphere k: "<name>_force_v" and "<name>_force_p" (OpenSim appends
// x, y, z).
std::string sphere_force_identifier(const ContactSphere& s);
std::string sphere_point_identifier(const ContactSphere& s);

// The ExternalLoads document (one ExternalForce per contact sphere) reading `datafile`.
std::string sphere_external_loads_xml(const Model& model, const std::string& datafile);

struct InverseDynamicsSetup {
  std::string model_file;          // the .osim (a name; OpenSim resolves it from the setup's folder)
  std::string coordinates_file;    // e.g. gait.mot
  std::string external_loads_file; // e.g. grf_external_loads.xml
  double start_time = 0, end_time = 0;
  std::string results_file = "id_opensim.sto";
  std::vector<std::string> forces_to_exclude{"Muscles", "Actuators"};
};
std::string inverse_dynamics_setup_xml(const InverseDynamicsSetup& setup);

}  // namespace footbench
