// trace::read_trace (JSON Lines) on arbitrary bytes, as trace-replay reads a trace, and the pull reader
// TraceReader on the same bytes, as `trace-replay diff` walks traces: the header says both read the same way, so
// both must give the same events or the same diagnostic.
#include <optional>
#include <sstream>
#include <vector>

#include "fuzz_input.hpp"
#include "saphari/trace/reader.hpp"

namespace {

using namespace saphari;

struct Reading {
  std::optional<trace::Header> header;
  std::vector<trace::Event> events;
  std::vector<std::uint32_t> lines;
  std::string error;  // core::format of the diagnostic, empty when the trace was read
};

Reading push(const std::string& bytes) {
  Reading reading;
  std::istringstream in(bytes);
  try {
    reading.header = trace::read_trace(in, "fuzz.trace", [&](const trace::Event& event, std::uint32_t line) {
      reading.events.push_back(event);
      reading.lines.push_back(line);
    });
  } catch (const core::InputError& error) {
    fuzz::check_located(error, "fuzz.trace");
    reading.error = core::format(error.diagnostic());
  }
  return reading;
}

Reading pull(const std::string& bytes) {
  Reading reading;
  std::istringstream in(bytes);
  try {
    trace::TraceReader reader(in, "fuzz.trace");
    while (std::optional<trace::Event> event = reader.next()) {
      reading.events.push_back(*event);
      reading.lines.push_back(reader.line());
    }
    reading.header = reader.header();
  } catch (const core::InputError& error) {
    fuzz::check_located(error, "fuzz.trace");
    reading.error = core::format(error.diagnostic());
  }
  return reading;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string bytes(fuzz::text_of(data, size));
  Reading pushed = push(bytes);
  Reading pulled = pull(bytes);
  if (pushed.error != pulled.error)
    fuzz::disagree("read_trace: '" + pushed.error + "', TraceReader: '" + pulled.error + "'");
  // The events before an error need not agree: read_trace may check a line before handing on the one before it.
  if (pushed.error.empty() &&
      (pushed.header != pulled.header || pushed.events != pulled.events || pushed.lines != pulled.lines))
    fuzz::disagree("read_trace and TraceReader read other events");
  return 0;
}
