// Mutating a known-good input text for bad-input tests.
#ifndef STRATOSAT_TESTS_SUPPORT_TEXT_MUTATION_H_
#define STRATOSAT_TESTS_SUPPORT_TEXT_MUTATION_H_

#include <gtest/gtest.h>

#include <string>

namespace stratosat {

// the text with the single occurrence of `from` replaced by `to` (fails the test if `from` is not
// found exactly once: a mutation that silently does nothing would test the good input)
inline std::string ReplaceOnce(const std::string& text, const std::string& from,
                               const std::string& to) {
  const size_t pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << "mutation target not found: " << from;
  if (pos == std::string::npos) return text;
  EXPECT_EQ(text.find(from, pos + 1), std::string::npos) << "mutation target not unique: " << from;
  std::string out = text;
  out.replace(pos, from.size(), to);
  return out;
}

}  // namespace stratosat

#endif  // STRATOSAT_TESTS_SUPPORT_TEXT_MUTATION_H_
