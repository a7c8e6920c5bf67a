// htn::read_problem on arbitrary bytes against a real domain, as hatp-plan reads a problem after its domain.
//
// The domain is the repository's domain whose name the input mentions (the first when none does), so that
// seeds from every problems/ folder get past the `(:domain ...)` check. An input holding a line `;;;; problem`
// brings its own domain before that line (the seeds pair each benchmark domain with its problems), which
// also fuzzes the domain reader on the domains the problems need.
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <vector>

#include "fuzz_input.hpp"
#include "saphari/htn/hddl.hpp"

namespace {

using namespace saphari;

std::vector<htn::Domain>& repository_domains() {
  static std::vector<htn::Domain> domains = [] {
    std::vector<htn::Domain> read;
    for (const char* name : {"transport-mini", "pick-carry-place", "airbus"}) {
      std::filesystem::path path = std::filesystem::path(SAPHARI_SOURCE_DIR) / "domains" / name / "domain.hddl";
      read.push_back(htn::read_domain_file(path.string()));  // a repository domain that fails to read is a bug
    }
    return read;
  }();
  return domains;
}

const htn::Domain& domain_named_in(std::string_view problem) {
  for (const htn::Domain& domain : repository_domains())
    if (problem.find(domain.name) != std::string_view::npos) return domain;
  return repository_domains().front();
}

constexpr std::string_view separator = "\n;;;; problem\n";

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  repository_domains();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text = fuzz::text_of(data, size);
  std::size_t split = text.find(separator);
  try {
    if (split == std::string_view::npos) {
      htn::read_problem(text, "fuzz-problem.hddl", domain_named_in(text));
    } else {
      std::optional<htn::Domain> domain;
      try {
        domain = htn::read_domain(text.substr(0, split), "fuzz-domain.hddl");
      } catch (const core::InputError& error) {
        fuzz::check_located(error, "fuzz-domain.hddl");
        return 0;
      }
      htn::read_problem(text.substr(split + separator.size()), "fuzz-problem.hddl", *domain);
    }
  } catch (const core::InputError& error) {
    fuzz::check_located(error, "fuzz-problem.hddl");
  }
  return 0;
}
