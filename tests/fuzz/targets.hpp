// The fuzz targets (scripts/fuzz.sh, docs/fuzzing.md): each calls one of footbench's real readers
// on the bytes it is given, the way the command line does. A reader may refuse the input only
// with a named error (InputError); any other exception, a crash, a leak, a hang or a sanitizer
// report is a finding. Some targets also check a property of what was read (the storage writer
// reads back equal, a validated law table interpolates to finite values); a broken property
// throws PropertyViolation.
//
// The same functions run in two places: in the libFuzzer binaries (tests/fuzz/fuzz_main.cpp,
// built by clang with -DFOOTBENCH_FUZZ=ON) and, in the normal test binary, over every seed and
// every input a fuzzer ever found (tests/fuzz/regressions_test.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace footbench::fuzz {

// A property of a read input that does not hold (a finding, like a crash).
class PropertyViolation : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

using Target = void (*)(std::string_view bytes);

struct NamedTarget {
  const char* name;  // also the folder of its seeds (tests/fuzz/<name>/) and regressions
  Target run;
};

// model, experiment, reference, law_table, osim, storage, study, gait_study, iterate, trajectory,
// sweep_dir, cli.
const std::vector<NamedTarget>& targets();
// The target of that name; std::invalid_argument when there is none.
Target find_target(std::string_view name);

}  // namespace footbench::fuzz
