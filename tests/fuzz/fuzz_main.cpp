// The libFuzzer entry point of one fuzz target (FOOTBENCH_FUZZ_TARGET, a name of
// tests/fuzz/targets.hpp), built by clang with -fsanitize=fuzzer,address,undefined
// (-DFOOTBENCH_FUZZ=ON; scripts/fuzz.sh). An InputError is the reader refusing the input by name:
// an expected outcome. Any other exception is a finding: it is printed and the process aborts,
// which libFuzzer reports as a crash and saves the input.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string_view>
#include <typeinfo>

#include "io/input_error.hpp"
#include "targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const footbench::fuzz::Target target = footbench::fuzz::find_target(FOOTBENCH_FUZZ_TARGET);
  try {
    target(std::string_view(reinterpret_cast<const char*>(data), size));
  } catch (const footbench::InputError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz target %s: %s escaped: %s\n", FOOTBENCH_FUZZ_TARGET, typeid(e).name(),
                 e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "fuzz target %s: a non-std exception escaped\n", FOOTBENCH_FUZZ_TARGET);
    std::abort();
  }
  return 0;
}
