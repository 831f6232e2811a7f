// Compiled in the io layer by the test Layers.AnUndeclaredIncludeFailsToCompile (CMakeLists.txt):
// io declares only util, so the command line's header must not be found.
#include "cli/exit_status.hpp"
