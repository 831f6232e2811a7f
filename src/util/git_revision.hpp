// The git revision the binary was built from ("<12 hex>[-dirty]" or "unknown"), written into every
// results manifest and generated plot script. Defined in a file generated at build time
// (src/util/git_revision.cmake) so that a new commit recompiles only that file.
#pragma once

namespace footbench {
const char* git_revision();
}  // namespace footbench
