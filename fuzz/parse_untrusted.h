// What the fuzzer exercises, in one function shared by the libFuzzer target
// (fuzz/params_scenario_fuzzer.cc) and the regression test (tests/io/fuzz_regression_test.cc):
// any text read as a parameter file and as a scenario file. Rejecting it with InputError is the
// only accepted failure; any other exception, a crash, a hang or undefined behaviour is a bug.
#ifndef STRATOSAT_FUZZ_PARSE_UNTRUSTED_H_
#define STRATOSAT_FUZZ_PARSE_UNTRUSTED_H_

#include <string>

#include "io/input_error.h"
#include "io/scenario.h"
#include "model/params.h"

namespace stratosat {

// base_dir: where the scenario's relative paths point from (the committed scenarios/ folder, so a
// scenario naming "../models/params.toml" reads the committed parameter file)
inline void ParseUntrusted(const std::string& text, const std::string& base_dir) {
  try {
    ParseParams(text, "fuzz.toml");
  } catch (const InputError&) {
  }
  try {
    ParseScenario(text, "fuzz.toml", base_dir);
  } catch (const InputError&) {
  }
}

}  // namespace stratosat

#endif  // STRATOSAT_FUZZ_PARSE_UNTRUSTED_H_
