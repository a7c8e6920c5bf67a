// The manual pages say what the code does: trace-replay(1) lists every exit status, saphari-formats(5) every
// event and every key a trace can hold.

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "sample_events.hpp"
#include "saphari/core/exit_code.hpp"
#include "saphari/trace/writer.hpp"
#include "test_paths.hpp"

namespace saphari::trace {
namespace {

std::string page(const char* name) {
  std::ifstream in(saphari::test::source_path(name));
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(TraceReplayManPage, ListsEveryExitStatus) {
  std::string text = page("man/trace-replay.1");
  ASSERT_FALSE(text.empty());
  for (const auto& entry : core::exit_code_table) {
    EXPECT_NE(text.find(".B " + std::to_string(core::to_int(entry.code)) + "\n"), std::string::npos)
        << "exit status " << core::to_int(entry.code);
  }
}

TEST(TraceFormatManPage, DocumentsEveryEventAndEveryKey) {
  std::string text = page("man/saphari-formats.5");
  std::string section = text.substr(text.find(".SH TRACE FILES"));
  ASSERT_NE(section.find(".SS Events"), std::string::npos);
  std::vector<std::string> lines{to_line(test::sample_header())};
  for (const auto& [event, line] : test::sample_events()) lines.push_back(line);
  std::set<std::string> keys;
  std::regex key_pattern("\"(\\w+)\":");
  for (const std::string& line : lines) {
    for (std::sregex_iterator it(line.begin(), line.end(), key_pattern), end; it != end; ++it) keys.insert((*it)[1]);
    std::string kind = line.substr(10, line.find('"', 10) - 10);
    EXPECT_NE(section.find("\n.B " + kind + "\n"), std::string::npos) << "event " << kind;
  }
  for (const std::string& key : keys) {
    bool documented = section.find(".B " + key + "\n") != std::string::npos ||
                      section.find(".BR " + key + " ") != std::string::npos ||
                      section.find(".BR " + key + "\n") != std::string::npos;
    EXPECT_TRUE(documented) << "key " << key;
  }
}

}  // namespace
}  // namespace saphari::trace
