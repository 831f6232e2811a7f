#include "report/opensim_export.hpp"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <sstream>

#include "io/storage.hpp"
#include "util/trim.hpp"

namespace footbench {
namespace {

// XML text with &, <, > and quotes escaped.
std::string xml_text(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

std::optional<OsimSource> osim_source_of(const std::filesystem::path& model_file) {
  std::ifstream in(model_file);
  if (!in) return std::nullopt;
  // The header's comment lines joined (the importer wraps the hash onto the next line).
  std::string header, line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] != '#') break;
    header += ' ';
    header.append(trim(std::string_view(line).substr(1)));  // the text after the '#'
  }
  const std::string key = "OpenSim model: ";
  const auto at = header.find(key);
  if (at == std::string::npos) return std::nullopt;
  const auto path_end = header.find(" (", at + key.size());
  if (path_end == std::string::npos) return std::nullopt;
  OsimSource s;
  s.path = header.substr(at + key.size(), path_end - at - key.size());
  const auto h = header.find("SHA-256", path_end);
  if (h != std::string::npos) {
    std::istringstream rest(header.substr(h + 7));
    rest >> s.sha256;
    while (!s.sha256.empty() && (s.sha256.back() == ')' || s.sha256.back() == ',')) s.sha256.pop_back();
  }
  if (s.path.size() < 5 || s.path.substr(s.path.size() - 5) != ".osim") return std::nullopt;
  // The forces by the `source` strings: "<file>.osim <Type> <name>", the TOML line continuations
  // ("\\" newline, indent) removed first.
  in.clear();
  in.seekg(0);
  std::string text((std::istreambuf_iterator<char>(in)), {}), joined;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\\' && i + 1 < text.size() && text[i + 1] == '\n') {
      i += 2;
      while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
      --i;
      joined += ' ';
      continue;
    }
    joined += text[i];
  }
  s.forces_to_exclude = {"Muscles", "Actuators"};
  const std::string osim = s.file_name() + " ";
  for (const char* type : {"Ligament ", "SmoothSphereHalfSpaceForce "}) {
    const std::string prefix = osim + type;
    for (auto p = joined.find(prefix); p != std::string::npos; p = joined.find(prefix, p + 1)) {
      std::istringstream w(joined.substr(p + prefix.size(), 200));
      std::string name;
      w >> name;
      while (!name.empty() && (name.back() == ',' || name.back() == ';' || name.back() == '"')) name.pop_back();
      if (!name.empty() &&
          std::find(s.forces_to_exclude.begin(), s.forces_to_exclude.end(), name) == s.forces_to_exclude.end())
        s.forces_to_exclude.push_back(name);
    }
  }
  return s;
}

std::string sphere_force_identifier(const ContactSphere& s) { return s.name + "_force_v"; }
std::string sphere_point_identifier(const ContactSphere& s) { return s.name + "_force_p"; }

std::string sphere_external_loads_xml(const Model& m, const std::string& datafile) {
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n"
    << "<OpenSimDocument Version=\"40000\">\n"
    << "\t<ExternalLoads name=\"footbench_contact_spheres\">\n\t\t<objects>\n";
  for (const ContactSphere& s : m.contact_spheres)
    x << "\t\t\t<ExternalForce name=\"" << xml_text(s.name) << "\">\n"
      << "\t\t\t\t<applied_to_body>" << xml_text(m.bodies[static_cast<std::size_t>(s.body)].name)
      << "</applied_to_body>\n"
      << "\t\t\t\t<force_expressed_in_body>ground</force_expressed_in_body>\n"
      << "\t\t\t\t<point_expressed_in_body>ground</point_expressed_in_body>\n"
      << "\t\t\t\t<force_identifier>" << xml_text(sphere_force_identifier(s)) << "</force_identifier>\n"
      << "\t\t\t\t<point_identifier>" << xml_text(sphere_point_identifier(s)) << "</point_identifier>\n"
      << "\t\t\t\t<data_source_name>" << xml_text(datafile) << "</data_source_name>\n"
      << "\t\t\t</ExternalForce>\n";
  x << "\t\t</objects>\n\t\t<datafile>" << xml_text(datafile)
    << "</datafile>\n\t</ExternalLoads>\n</OpenSimDocument>\n";
  return x.str();
}

std::string inverse_dynamics_setup_xml(const InverseDynamicsSetup& s) {
  std::ostringstream x;
  x.precision(17);
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n"
    << "<OpenSimDocument Version=\"40000\">\n"
    << "\t<InverseDynamicsTool name=\"footbench\">\n"
    << "\t\t<results_directory>.</results_directory>\n"
    << "\t\t<model_file>" << xml_text(s.model_file) << "</model_file>\n"
    << "\t\t<time_range> " << s.start_time << " " << s.end_time << "</time_range>\n"
    << "\t\t<forces_to_exclude>";
  for (const std::string& f : s.forces_to_exclude) x << " " << xml_text(f);
  x << "</forces_to_exclude>\n"
    << "\t\t<external_loads_file>" << xml_text(s.external_loads_file) << "</external_loads_file>\n"
    << "\t\t<coordinates_file>" << xml_text(s.coordinates_file) << "</coordinates_file>\n"
    << "\t\t<lowpass_cutoff_frequency_for_coordinates>-1</lowpass_cutoff_frequency_for_coordinates>\n"
    << "\t\t<output_gen_force_file>" << xml_text(s.results_file) << "</output_gen_force_file>\n"
    << "\t</InverseDynamicsTool>\n</OpenSimDocument>\n";
  return x.str();
}

}  // namespace footbench
