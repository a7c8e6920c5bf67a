#pragma once
// Names of parameterised test cases: googletest accepts only letters, digits and underscores; and the files of a
// cases folder they are made from.

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>
#include <vector>

namespace saphari::test {

/// A file's or a case's name with every other character made an underscore: "arity-init.problem" is
/// "arity_init_problem".
inline std::string case_identifier(std::string name) {
  std::replace_if(
      name.begin(), name.end(), [](char ch) { return !std::isalnum(static_cast<unsigned char>(ch)); }, '_');
  return name;
}

/// The names of the regular files in `folder` (relative to the repository), sorted so that the tests run in a
/// stable order; none when the folder is absent.
inline std::vector<std::string> files_in_source_folder(const std::string& folder) {
  std::vector<std::string> files;
  const std::filesystem::path path = std::filesystem::path(SAPHARI_SOURCE_DIR) / folder;
  if (!std::filesystem::is_directory(path)) return files;
  for (const std::filesystem::directory_entry& entry : std::filesystem::directory_iterator(path)) {
    if (entry.is_regular_file()) files.push_back(entry.path().filename().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace saphari::test
