// htn::read_domain on arbitrary bytes, as hatp-plan and dialogue-solve --domain read a domain file.
#include "fuzz_input.hpp"
#include "saphari/htn/hddl.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace saphari;
  try {
    htn::read_domain(fuzz::text_of(data, size), "fuzz.hddl");
  } catch (const core::InputError& error) {
    fuzz::check_located(error, "fuzz.hddl");
  }
  return 0;
}
