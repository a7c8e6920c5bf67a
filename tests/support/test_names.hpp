#pragma once
// Names of parameterised test cases: googletest accepts only letters, digits and underscores.

#include <algorithm>
#include <cctype>
#include <string>

namespace saphari::test {

/// A file's or a case's name with every other character made an underscore: "arity-init.problem" is
/// "arity_init_problem".
inline std::string case_identifier(std::string name) {
  std::replace_if(
      name.begin(), name.end(), [](char ch) { return !std::isalnum(static_cast<unsigned char>(ch)); }, '_');
  return name;
}

}  // namespace saphari::test
