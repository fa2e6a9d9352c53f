// libFuzzer target of the parameter and scenario parsers (issue 5). Build with fuzz/build.sh, run
//   build-fuzz/fuzz/params_scenario_fuzzer fuzz/corpus -max_total_time=60
// Inputs that crashed it once are kept in fuzz/regressions/ and replayed by
// tests/io/fuzz_regression_test.cc in every build.
#include <cstddef>
#include <cstdint>
#include <string>

#include "parse_untrusted.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  stratosat::ParseUntrusted(text, STRATOSAT_SOURCE_DIR "/scenarios");
  return 0;
}
