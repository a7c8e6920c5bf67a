// ltm::Memory::load_text (SWI-Prolog) on arbitrary bytes, as wm-run reads --ltm files.
//
// The engine starts once per process (the first Memory); each input loads into a fresh Memory, that is a fresh
// Prolog module that the Memory's destructor empties, so inputs do not see each other's clauses. What a
// directive may do is the loader's business: it refuses every directive outside its allow-list, so a fuzzed
// `:- halt.` or `:- shell(...)` is a located error, not the end of the process.
#include "fuzz_input.hpp"
#include "saphari/ltm/memory.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  saphari::ltm::Memory warm_up;  // starts the engine outside the first input's time
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace saphari;
  ltm::Memory memory;
  try {
    memory.load_text(std::string(fuzz::text_of(data, size)), "fuzz.pl");
  } catch (const core::InputError& error) {
    fuzz::check_located(error, "fuzz.pl");
  }
  return 0;
}
