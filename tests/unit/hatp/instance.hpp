#pragma once
// A domain and a problem of the repository, read for a planner test.

#include <string>

#include "saphari/htn/hddl.hpp"
#include "test_paths.hpp"

namespace saphari::hatp::test_support {

struct Instance {
  htn::Domain domain;
  htn::Problem problem;
};

/// Paths relative to the repository root.
inline Instance load(const std::string& domain, const std::string& problem) {
  Instance instance;
  instance.domain = htn::read_domain_file(test::source_path(domain));
  instance.problem = htn::read_problem_file(test::source_path(problem), instance.domain);
  return instance;
}

}  // namespace saphari::hatp::test_support
