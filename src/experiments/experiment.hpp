// Experiments as data: one TOML file per experiment (experiments/*.toml) listing its cases
// (tissue condition, plantar fascia law, removed muscles and ligament groups, toe angle,
// activation, loads) and how its measure is computed. Read strictly, like model files; see
// docs/experiment-format.md. Units in the file: N, degrees for toe angles (named *_deg).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "equilibrium/static_case.hpp"

namespace footbench {

enum class Measure {
  kElongation,    // Ker: (l_fa - L0), l_fa = |calcaneus origin - MTP centre| (D'Hondt et al. 2024 static tests)
  kDisplacement,  // Yawar: ankle-centre drop from the highest ankle of a reference case (Yawar et al. 2021; D'Hondt et al. 2024 Fig 2B)
  kCompression,   // Welte: navicular drop, normalised per group (Welte et al. 2018; D'Hondt et al. 2024 Fig 2C)
};
const char* to_string(Measure m);

struct ExperimentCase {
  std::string name;
  std::string label;
  std::string reference;  // reference curve id in reference_data/, or "none"
  double toe_angle = 0;   // rad
  double activation = 0;
  std::string plantar_fascia_law;  // a registered path-force law or "none"
  std::vector<std::string> removed_muscles;
  std::vector<std::string> removed_ligament_groups;
  std::vector<double> loads;  // N, strictly increasing
  std::vector<std::string> model_overrides;  // "KEY=VALUE" applied to the model for this case
  ToeHold toe_hold = ToeHold::kCoupled;
  HorizontalCondition horizontal = HorizontalCondition::kPaper;
  TendonForceBound tendon_bound = TendonForceBound::kHillDomain;
  std::string displacement_reference_case;  // Yawar: the case whose highest ankle is zero
  std::string normalisation_group;          // Welte: cases normalised together
};

struct Experiment {
  std::string file;
  std::string name;
  std::string title;
  std::string source;
  std::string figure_panel;
  Measure measure = Measure::kElongation;
  double compression_max_load_bw = 1.0;  // Welte: loads used for the normalisation, in BW
  std::vector<ExperimentCase> cases;

  const ExperimentCase* find_case(const std::string& name) const;
};

// Strict reader. `overrides` ("KEY=VALUE", e.g. "cases[toe15].toe_angle_deg=10" or
// "defaults.activation=0.02") edit the document before it is read.
Experiment load_experiment(const std::filesystem::path& file,
                           const std::vector<std::string>& overrides = {});
Experiment load_experiment_from_string(const std::string& text, const std::string& file_label,
                                       const std::vector<std::string>& overrides = {});

// Directory of the project's experiment files and the file of a named experiment.
std::filesystem::path default_experiments_dir();
std::filesystem::path experiment_path(const std::string& name);

// The StaticCase of an experiment case on a model; names of removed muscles and ligament groups
// are checked against the model (InputError naming the experiment file and key).
StaticCase make_static_case(const Model& model, const Experiment& e, const ExperimentCase& c);

}  // namespace footbench
