// The committed parameter file of the tests: models/params.toml (Table 1 of the paper with the
// errata's choices), read once per test process.
#ifndef STRATOSAT_TESTS_SUPPORT_TEST_PARAMS_H_
#define STRATOSAT_TESTS_SUPPORT_TEST_PARAMS_H_

#include <string>

#include "model/params.h"

namespace stratosat {

// path of the committed parameter file
inline std::string PaperParamsPath() { return std::string(STRATOSAT_MODELS_DIR) + "/params.toml"; }

// its parameters, loaded once on first use (a function-local static, thread-safe);
// copy them to change a value
inline const Params& PaperParams() {
  static const Params p = LoadParams(PaperParamsPath());
  return p;
}

}  // namespace stratosat

#endif  // STRATOSAT_TESTS_SUPPORT_TEST_PARAMS_H_
