// Compiled in the predict layer by the test Layers.ADeclaredIncludeCompiles (CMakeLists.txt):
// ocp/ and model/ are on predict's line, forces/ only through dynamics/ (transitively declared);
// each of their own includes resolves in the same layer.
#include "forces/applied_forces.hpp"
#include "model/model.hpp"
#include "ocp/nlp.hpp"

namespace footbench {
int layer_probe_allowed() { return 0; }
}  // namespace footbench
