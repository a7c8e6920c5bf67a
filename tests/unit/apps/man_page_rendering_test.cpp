// Every page of man/ as man(1) shows it: rendered with `man -l` at a fixed width, in the C locale, piped (so no
// pager), and read for the mistakes roff does not stop at: its warnings, an option entry that lost its .TP (it
// is then run into the paragraph before), and words run together by an alternating-font request such as
// `.BR a ; b c`, whose arguments are joined without spaces. Skipped when man or groff is not installed
// (scripts/install-deps.sh installs man-db and groff-base).

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli_test.hpp"

namespace saphari {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> pages() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(fs::path(SAPHARI_SOURCE_DIR) / "man"))
    if (entry.is_regular_file()) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

bool installed(const char* program) {
  return std::system((std::string("command -v ") + program + " > /dev/null 2>&1").c_str()) == 0;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// One character of a page rendered with its fonts, as grotty overstrikes them: "c\bc" bold, "_\bc" italic.
struct Cell {
  char c = 0;
  char font = 'R';
};

std::vector<Cell> decode_overstrike(const std::string& text) {
  std::vector<Cell> cells;
  for (std::size_t i = 0; i < text.size(); ++i) {
    Cell cell{text[i], 'R'};
    while (i + 2 < text.size() && text[i + 1] == '\b') {
      cell.font = cell.c == '_' && text[i + 2] != '_' ? 'I' : 'B';
      cell.c = text[i + 2];
      i += 2;
    }
    cells.push_back(cell);
  }
  return cells;
}

bool is_word_character(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; }

class ManPage : public test::CliTest, public ::testing::WithParamInterface<std::string> {
 protected:
  void SetUp() override {
    test::CliTest::SetUp();
    if (!installed("man") || !installed("groff"))
      GTEST_SKIP() << "man or groff is not installed (scripts/install-deps.sh installs man-db and groff-base)";
  }

  std::string path() const { return "man/" + GetParam(); }

  // `man -l` as a person's terminal would show the page, but 80 columns wide, ASCII, and without a pager.
  test::ToolRun render(const std::string& extra_environment, const std::string& flags = "") const {
    return run("env", "-u MAN_KEEP_FORMATTING -u MANROFFSEQ -u MANOPT LC_ALL=C MANWIDTH=80 " + extra_environment +
                          " man " + flags + " -l " + path());
  }

  // The plain text of the page's section `name` (from its heading to the next one).
  std::vector<std::string> section(const std::string& name) const {
    std::vector<std::string> lines;
    bool inside = false;
    for (const std::string& line : lines_of(render("").out)) {
      if (!line.empty() && line[0] != ' ') {
        inside = line == name;
        continue;
      }
      if (inside) lines.push_back(line);
    }
    return lines;
  }
};

TEST_P(ManPage, RendersWithoutRoffWarnings) {
  const test::ToolRun man = render("", "--warnings=w");
  EXPECT_EQ(man.status, 0) << man.err;
  EXPECT_EQ(man.err, "") << "man --warnings=w -l " << path();
  EXPECT_NE(man.out, "");
  const test::ToolRun groff = run("groff", "-ww -z -man " + path());
  EXPECT_EQ(groff.status, 0) << groff.err;
  EXPECT_EQ(groff.err, "") << "groff -ww -z -man " << path();
}

// An option entry is a tagged paragraph: its name at the tag's indent, its text below. Without the .TP, the
// entry's first line is set as a sentence of the paragraph before: "... counts them all.  --nodes ID,ID...".
// No sentence in OPTIONS begins with an option name otherwise.
TEST_P(ManPage, StartsEveryOptionEntryWithATaggedParagraph) {
  const std::vector<std::string> options = section("OPTIONS");
  if (options.empty()) GTEST_SKIP() << path() << " has no OPTIONS section";
  const std::regex inside_a_paragraph(R"([.!?:]\s+(--?[A-Za-z][-A-Za-z]*))");
  const std::regex at_a_line_start(R"(^\s{8,}(--?[A-Za-z][-A-Za-z]*))");
  std::string previous;
  for (const std::string& line : options) {
    std::smatch m;
    const bool after_a_sentence = !previous.empty() && std::string(".!?:").find(previous.back()) != std::string::npos;
    if (std::regex_search(line, m, inside_a_paragraph) ||
        (after_a_sentence && std::regex_search(line, m, at_a_line_start))) {
      ADD_FAILURE() << path() << ": in OPTIONS, " << m[1] << " begins a sentence inside another entry: a .TP is "
                    << "missing before it\n  " << line;
    }
    if (!line.empty()) previous = line;
  }
}

// .BR, .BI, .IR and the others alternate two fonts over their arguments and join them without spaces, so that
// `.BR \-\-max\-nodes ,` sets the comma upright against the name. Words given to them as separate arguments run
// together: two letters or digits side by side in different fonts. The fonts show where an argument ended, so
// this rendering keeps them (MAN_KEEP_FORMATTING, overstruck rather than in colour).
TEST_P(ManPage, RunsNoWordsTogether) {
  const test::ToolRun man = render("MAN_KEEP_FORMATTING=1 GROFF_NO_SGR=1");
  ASSERT_EQ(man.status, 0) << man.err;
  ASSERT_NE(man.out.find('\b'), std::string::npos) << "the rendering of " << path() << " carries no fonts";
  const std::vector<Cell> cells = decode_overstrike(man.out);
  std::size_t line = 1;
  std::size_t reported_line = 0;
  for (std::size_t i = 1; i < cells.size(); ++i) {
    if (cells[i - 1].c == '\n') ++line;
    const Cell& a = cells[i - 1];
    const Cell& b = cells[i];
    if (a.font == b.font || !is_word_character(a.c) || !is_word_character(b.c) || line == reported_line) continue;
    std::size_t begin = i;
    std::size_t end = i;
    while (begin > 0 && cells[begin - 1].c != '\n') --begin;
    while (end < cells.size() && cells[end].c != '\n') ++end;
    std::string text;
    for (std::size_t k = begin; k < end; ++k) text += cells[k].c;
    ADD_FAILURE() << path() << ": line " << line << " of the rendered page runs words together at '" << a.c << b.c
                  << "' (an alternating-font request given words as separate arguments)\n  " << text;
    reported_line = line;
  }
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = info.param;
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(EveryPage, ManPage, ::testing::ValuesIn(pages()), test_name);

}  // namespace
}  // namespace saphari
