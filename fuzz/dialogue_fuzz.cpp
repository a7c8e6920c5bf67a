// dialogue::read_dialogue (TOML compiled into a POMDP) on arbitrary bytes, as dialogue-solve and wm-run read a
// dialogue file; inputs whose last byte is odd are checked against the tasks of the airbus domain, as
// `dialogue-solve --domain domains/airbus/domain.hddl` does.
#include <filesystem>

#include "fuzz_input.hpp"
#include "saphari/dialogue/dialogue.hpp"
#include "saphari/htn/hddl.hpp"

namespace {

using namespace saphari;

const std::vector<dialogue::TaskSignature>& airbus_tasks() {
  static const std::vector<dialogue::TaskSignature> tasks = [] {
    std::filesystem::path path = std::filesystem::path(SAPHARI_SOURCE_DIR) / "domains/airbus/domain.hddl";
    std::vector<dialogue::TaskSignature> signatures;
    for (const htn::Task& task : htn::read_domain_file(path.string()).tasks)
      if (!task.auxiliary) signatures.push_back({task.name, task.parameter_types.size()});
    return signatures;
  }();
  return tasks;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  airbus_tasks();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  dialogue::Options options;
  if (size > 0 && (data[size - 1] & 1) != 0) options.known_tasks = airbus_tasks();
  try {
    dialogue::read_dialogue(fuzz::text_of(data, size), "fuzz.toml", options);
  } catch (const core::InputError& error) {
    fuzz::check_located(error, "fuzz.toml");
  }
  return 0;
}
