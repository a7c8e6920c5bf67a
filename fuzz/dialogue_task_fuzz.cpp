// dialogue::parse_task on arbitrary bytes, as the dialogue reader reads an intent's `task`; a task read prints
// back (to_text) to one that reads as the same task.
#include "fuzz_input.hpp"
#include "saphari/dialogue/dialogue.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace saphari;
  dialogue::TaskTerm task;
  try {
    task = dialogue::parse_task(fuzz::text_of(data, size), {"fuzz.toml", 1, 1});
  } catch (const core::InputError& error) {
    fuzz::check_located(error, "fuzz.toml");
    return 0;
  }
  std::string text = task.to_text();
  try {
    if (!(dialogue::parse_task(text, {"printed", 1, 1}) == task))
      fuzz::disagree("to_text() reads back as another task: " + text);
  } catch (const core::InputError& error) {
    fuzz::disagree("to_text() does not read back: " + text + ": " + core::format(error.diagnostic()));
  }
  return 0;
}
