// plan::read_plan on arbitrary bytes (native, JSON or IPC, detected from the text), as hatp-plan --validate and
// wm-run --plan read a plan. A plan read is written back in its own format and must read again.
#include <sstream>

#include "fuzz_input.hpp"
#include "saphari/plan/reader.hpp"
#include "saphari/plan/writer.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace saphari;
  plan::Plan read;
  try {
    read = plan::read_plan(fuzz::text_of(data, size), "fuzz.plan");
  } catch (const core::InputError& error) {
    fuzz::check_located(error, "fuzz.plan");
    return 0;
  }
  for (plan::PlanFormat format : {plan::PlanFormat::Native, plan::PlanFormat::Json}) {
    std::ostringstream written;
    plan::write_plan(written, read, format);
    try {
      plan::read_plan(written.str(), "written.plan");
    } catch (const core::InputError& error) {
      fuzz::disagree("a plan written by write_plan does not read back: " + core::format(error.diagnostic()) + "\n" +
                     written.str());
    }
  }
  return 0;
}
