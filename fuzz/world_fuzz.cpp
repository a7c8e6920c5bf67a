// world::read_world (TOML) on arbitrary bytes, as wm-run reads --world.
#include "fuzz_input.hpp"
#include "saphari/world/world.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace saphari;
  try {
    world::read_world(fuzz::text_of(data, size), "fuzz.toml");
  } catch (const core::InputError& error) {
    fuzz::check_located(error, "fuzz.toml");
  }
  return 0;
}
