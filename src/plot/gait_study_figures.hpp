// Figures of a gait study in the style of D'Hondt et al. (2024): curves over the gait cycle from
// right initial contact, the nominal case in black, conditions in colour, the nominal's right
// stance shaded (each condition's stance end in the caption), from the case folders of
// DIR/<study>/ (gait.mot, id.sto, powers.sto, activations.sto, report.json):
//   fig3  nominal 4- and 3-segment against the measured mean ± 2 SD (knee, ankle, subtalar,
//         midtarsal, MTP angles; knee and ankle moments; ankle power; soleus activation with
//         the EMG scaled to the 4-segment model's peak);
//   fig5  the stiff Achilles tendon (4- and 3-segment) against their nominal;
//   fig6  the arch-stiffness group (no intrinsic muscle, Gefen fascia, fascia areas);
//   fig7  joint moments without the intrinsic muscle;
//   fig_insole_nerve_block  the insole (walking, running) and the nerve block.
// A figure none of whose conditions has a solution is not drawn; a missing case is named in the
// caption. Moments and powers per kg of the model.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "gait/measured_gait.hpp"

namespace footbench::plot {

// The figures written (png paths).
std::vector<std::filesystem::path> draw_gait_study_figures(const std::filesystem::path& study_dir,
                                                           const MeasuredGait* measured, const std::string& command);

}  // namespace footbench::plot
