// pomdp::read_policy on arbitrary bytes, as dialogue-solve simulate/act and wm-run read --policy.
#include <sstream>

#include "fuzz_input.hpp"
#include "saphari/pomdp/policy.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace saphari;
  std::istringstream in{std::string(fuzz::text_of(data, size))};
  try {
    pomdp::read_policy(in, "fuzz.policy");
  } catch (const core::InputError& error) {
    fuzz::check_located(error, "fuzz.policy");
  }
  return 0;
}
