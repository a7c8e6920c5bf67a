// ltm::parse_term on arbitrary bytes, as wm-run reads --task and dialogue tasks; a term read prints back to
// text that reads as the same term.
#include "fuzz_input.hpp"
#include "saphari/ltm/term.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace saphari;
  ltm::Term term;
  try {
    term = ltm::parse_term(fuzz::text_of(data, size), "fuzz-term");
  } catch (const core::InputError& error) {
    fuzz::check_located(error, "fuzz-term");
    return 0;
  }
  std::string text = term.to_text();
  try {
    if (!(ltm::parse_term(text, "printed") == term)) fuzz::disagree("to_text() reads back as another term: " + text);
  } catch (const core::InputError& error) {
    fuzz::disagree("to_text() does not read back: " + text + ": " + core::format(error.diagnostic()));
  }
  return 0;
}
