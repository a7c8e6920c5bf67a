#include "saphari/plan/reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <limits>
#include <nlohmann/json.hpp>
#include <tuple>
#include <unordered_map>
#include <unordered_set>

#include "saphari/core/atomic_file.hpp"
#include "saphari/core/file_header.hpp"

namespace saphari::plan {
namespace {

constexpr std::string_view plan_format = "saphari-plan";
constexpr std::string_view id_expected = "expected an id (a number from 0 to 4294967295)";

// ---- text in lines and words --------------------------------------------------------------------------

struct Line {
  std::string_view text;  // without the newline and a trailing '\r'
  std::uint32_t number = 0;
};

struct Word {
  std::string_view text;
  std::uint32_t column = 0;
};

std::uint32_t clamp32(std::size_t value) {
  return static_cast<std::uint32_t>(std::min<std::size_t>(value, std::numeric_limits<std::uint32_t>::max()));
}

std::vector<Line> split_lines(std::string_view text) {
  std::vector<Line> lines;
  std::size_t start = 0;
  std::uint32_t number = 1;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    bool last = end == std::string_view::npos;
    if (last) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (!(last && line.empty() && start == text.size() && start != 0)) lines.push_back({line, number});
    if (last) break;
    start = end + 1;
    if (number < std::numeric_limits<std::uint32_t>::max()) ++number;
  }
  return lines;
}

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

std::vector<Word> split_words(std::string_view line) {
  std::vector<Word> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_blank(line[i])) ++i;
    if (i == line.size()) break;
    std::size_t start = i;
    while (i < line.size() && !is_blank(line[i])) ++i;
    words.push_back({line.substr(start, i - start), clamp32(start + 1)});
  }
  return words;
}

std::string_view trim(std::string_view text) {
  while (!text.empty() && is_blank(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_blank(text.back())) text.remove_suffix(1);
  return text;
}

bool is_comment_or_blank(std::string_view line) {
  std::string_view t = trim(line);
  return t.empty() || t.starts_with(";;");
}

// A header line names a saphari format: `;; saphari-... ` or `# saphari-...`.
bool looks_like_header(std::string_view line) {
  std::vector<Word> words = split_words(line);
  return words.size() >= 2 && (words[0].text == ";;" || words[0].text == "#") && words[1].text.starts_with("saphari-");
}

std::string_view skip_bom(std::string_view text) {
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
  return text;
}

bool looks_like_json(std::string_view text) {
  std::string_view t = skip_bom(text);
  std::size_t first = t.find_first_not_of(" \t\r\n");
  return first != std::string_view::npos && (t[first] == '{' || t[first] == '[');
}

std::optional<StepId> parse_id(std::string_view text) {
  if (text.empty() || text.size() > 10) return std::nullopt;
  for (char c : text) {
    if (c < '0' || c > '9') return std::nullopt;
  }
  std::uint64_t value = 0;
  std::from_chars(text.data(), text.data() + text.size(), value);
  if (value > std::numeric_limits<StepId>::max()) return std::nullopt;
  return static_cast<StepId>(value);
}

// A decimal number as the plan files write it ("2.5", "-1", "3"); no exponents, no inf or nan.
std::optional<double> parse_number(std::string_view text) {
  if (text.empty() || text.size() > 40) return std::nullopt;
  std::size_t digits = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (c >= '0' && c <= '9') {
      ++digits;
    } else if (!(c == '.' || (c == '-' && i == 0))) {
      return std::nullopt;
    }
  }
  if (digits == 0) return std::nullopt;
  double value = 0;
  auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

// Shows a word of the input in a message; bytes that would garble a terminal are escaped.
std::string shown(std::string_view text) {
  std::string result;
  for (char c : text.substr(0, 80)) {
    auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte == 0x7f) {
      result += fmt::format("\\x{:02x}", byte);
    } else {
      result += c;
    }
  }
  if (text.size() > 80) result += "...";
  return result;
}

// ---- ids, shared by the three formats -------------------------------------------------------------------

// Records where each id is defined and where it is used, and checks both: a definition twice is an error
// at once, a use of an id defined nowhere is an error once the whole plan is read.
class IdRegistry {
 public:
  explicit IdRegistry(std::string file) : file_(std::move(file)) {}

  void define(StepId id, const core::SourceLocation& where) {
    auto [found, inserted] = defined_.emplace(id, Place{where.line, where.column});
    if (!inserted) {
      throw core::InputError(core::Diagnostic{
          where, fmt::format("id {} is used twice", id), {{location(found->second), "first used here"}}});
    }
  }

  void use(StepId id, const core::SourceLocation& where, bool in_root) {
    uses_.push_back({id, {where.line, where.column}, in_root});
  }

  void check_uses() const {
    for (const Use& use : uses_) {
      if (!defined_.contains(use.id)) {
        throw core::InputError(location(use.where), use.in_root ? fmt::format("unknown id {} in root", use.id)
                                                                : fmt::format("unknown subtask id {}", use.id));
      }
    }
  }

 private:
  // Line and column only: a plan has many ids and one file name.
  struct Place {
    std::uint32_t line = 0, column = 0;
  };
  struct Use {
    StepId id;
    Place where;
    bool in_root;
  };
  core::SourceLocation location(Place place) const { return {file_, place.line, place.column}; }

  std::string file_;
  std::unordered_map<StepId, Place> defined_;
  std::vector<Use> uses_;
};

// ---- native and IPC: line formats ----------------------------------------------------------------------

class LineReader {
 public:
  LineReader(std::string_view text, const std::string& file) : file_(file), lines_(split_lines(text)), ids_(file) {
    plan_.file = file;
  }

  Plan read() {
    std::optional<std::size_t> header;
    if (!lines_.empty() && looks_like_header(lines_[0].text)) {
      core::FileHeader parsed =
          core::parse_header_line(lines_[0].text, plan_format, plan_format_version, where(lines_[0], 1));
      plan_.seed = parsed.seed;
      version_ = parsed.format_version;
      header = 0;
    }
    if (header) {
      std::size_t next = 1;
      while (next < lines_.size() && is_comment_or_blank(lines_[next].text)) ++next;
      if (next < lines_.size() && trim(lines_[next].text) == "==>") {
        read_ipc_block(next);
      } else {
        read_native(1);
      }
    } else {
      std::size_t open = 0;
      while (open < lines_.size() && trim(lines_[open].text) != "==>") ++open;
      if (open == lines_.size()) {
        throw core::InputError({file_, 1, 1},
                               "no plan found: expected a 'saphari-plan' header line or an IPC plan block "
                               "('==>' ... '<==')");
      }
      read_ipc_block(open);
    }
    ids_.check_uses();
    return std::move(plan_);
  }

 private:
  core::SourceLocation where(const Line& line, std::uint32_t column) const { return {file_, line.number, column}; }
  core::SourceLocation where(const Line& line, const Word& word) const { return where(line, word.column); }
  // Just after the last word of a line, for "expected ... here" errors.
  core::SourceLocation end_of(const Line& line) const { return where(line, clamp32(line.text.size() + 1)); }

  [[noreturn]] void fail(core::SourceLocation location, std::string message) const {
    throw core::InputError(std::move(location), std::move(message));
  }

  StepId id(const Line& line, const Word& word) const {
    std::optional<StepId> value = parse_id(word.text);
    if (!value) fail(where(line, word), fmt::format("{}, found '{}'", id_expected, shown(word.text)));
    return *value;
  }

  // A name in a version 1 line; a `key=value` word is an attribute of a later version.
  std::string name(const Line& line, const Word& word, std::string_view what) const {
    if (native_ && version_ < 2 && word.text.find('=') != std::string_view::npos && word.text.front() != '=') {
      std::string_view key = word.text.substr(0, word.text.find('='));
      fail(where(line, word),
           fmt::format("unknown {} attribute '{}': a version 1 plan has no attributes", what, shown(key)));
    }
    if (!is_plan_name(word.text)) fail(where(line, word), fmt::format("expected a name, found '{}'", shown(word.text)));
    return std::string(word.text);
  }

  bool is_attribute(const Word& word) const {
    return native_ && version_ >= 2 && word.text.find('=') != std::string_view::npos;
  }

  double number(const Line& line, const Word& word, std::string_view text) const {
    std::optional<double> value = parse_number(text);
    if (!value) fail(where(line, word), fmt::format("expected a number, found '{}'", shown(text)));
    return *value;
  }

  // `actors=a,b cost=1 duration=2 start=0 end=2 after=3,4`, each at most once.
  void read_attribute(const Line& line, const Word& word, Action& action) {
    std::size_t equals = word.text.find('=');
    if (equals == std::string_view::npos) {
      fail(where(line, word),
           fmt::format("expected 'key=value' after an action's attributes, found '{}'", shown(word.text)));
    }
    std::string_view key = word.text.substr(0, equals);
    std::string_view value = word.text.substr(equals + 1);
    auto items = [&] {
      std::vector<std::string_view> parts;
      for (std::size_t from = 0;;) {
        std::size_t comma = value.find(',', from);
        parts.push_back(value.substr(from, comma == std::string_view::npos ? value.npos : comma - from));
        if (comma == std::string_view::npos) return parts;
        from = comma + 1;
      }
    };
    plan_.annotated = true;
    if (key == "actors") {
      for (std::string_view part : items()) {
        if (!is_plan_name(part))
          fail(where(line, word), fmt::format("expected an agent name, found '{}'", shown(part)));
        action.actors.emplace_back(part);
      }
    } else if (key == "after") {
      for (std::string_view part : items()) {
        std::optional<StepId> id = parse_id(part);
        if (!id) fail(where(line, word), fmt::format("{}, found '{}'", id_expected, shown(part)));
        action.after.push_back(*id);
        links_.push_back({*id, where(line, word)});
      }
    } else if (key == "cost") {
      action.cost = number(line, word, value);
      action.cost_location = where(line, word);
    } else if (key == "duration") {
      action.duration = number(line, word, value);
      action.duration_location = where(line, word);
    } else if (key == "start") {
      action.start = number(line, word, value);
      action.start_location = where(line, word);
    } else if (key == "end") {
      action.end = number(line, word, value);
      action.end_location = where(line, word);
    } else {
      fail(where(line, word), fmt::format("unknown action attribute '{}' (expected actors, cost, duration, start, "
                                          "end or after)",
                                          shown(key)));
    }
  }

  // The version 2 lines of an annotated plan: `cost`, `action-cost`, `penalty`, `makespan`, `optimality`,
  // `stream`. False for another keyword.
  bool read_annotation(const Line& line, const std::vector<Word>& words) {
    std::string_view keyword = words[0].text;
    if (version_ < 2) return false;
    auto one_number = [&](double& into, core::SourceLocation& location) {
      if (words.size() != 2)
        fail(words.size() < 2 ? end_of(line) : where(line, words[2]), fmt::format("expected '{} NUMBER'", keyword));
      into = number(line, words[1], words[1].text);
      location = where(line, words[0]);
    };
    if (keyword == "cost") {
      one_number(plan_.cost, plan_.cost_location);
    } else if (keyword == "action-cost") {
      one_number(plan_.action_cost, plan_.action_cost_location);
    } else if (keyword == "makespan") {
      one_number(plan_.makespan, plan_.makespan_location);
    } else if (keyword == "penalty") {
      if (words.size() != 3)
        fail(words.size() < 3 ? end_of(line) : where(line, words[3]), "expected 'penalty RULE NUMBER'");
      plan_.penalties.push_back(
          {name(line, words[1], "penalty"), number(line, words[2], words[2].text), where(line, words[0])});
    } else if (keyword == "optimality") {
      if (words.size() < 2) fail(end_of(line), "expected 'optimality proven' or why it is not");
      std::string_view text = trim(line.text);
      plan_.optimality = std::string(trim(text.substr(std::string_view("optimality").size())));
    } else if (keyword == "stream") {
      if (words.size() < 2) fail(end_of(line), "expected 'stream AGENT IDS...'");
      Stream stream;
      stream.agent = name(line, words[1], "stream");
      for (std::size_t i = 2; i < words.size(); ++i) {
        stream.actions.push_back(id(line, words[i]));
        links_.push_back({stream.actions.back(), where(line, words[i])});
      }
      plan_.streams.push_back(std::move(stream));
    } else {
      return false;
    }
    plan_.annotated = true;
    return true;
  }

  // Every id named by a stream or a link is an action of the plan.
  void check_annotation_ids() const {
    std::unordered_set<StepId> actions;
    for (const Action& a : plan_.actions) actions.insert(a.id);
    for (const auto& [id, location] : links_) {
      if (!actions.contains(id)) fail(location, fmt::format("{} is not the id of an action of the plan", id));
    }
  }

  void read_root(const Line& line, const std::vector<Word>& words) {
    if (root_line_ != nullptr) {
      throw core::InputError(core::Diagnostic{
          where(line, words[0]), "a second 'root' line", {{where(*root_line_, 1), "the first is here"}}});
    }
    root_line_ = &line;
    plan_.root_location = where(line, words[0]);
    for (std::size_t i = 1; i < words.size(); ++i) {
      plan_.root.push_back(id(line, words[i]));
      ids_.use(plan_.root.back(), where(line, words[i]), true);
    }
  }

  // `ID NAME ARGS...`, the words from `first` on.
  void read_action(const Line& line, const std::vector<Word>& words, std::size_t first) {
    if (words.size() < first + 2) fail(end_of(line), "expected an action 'ID NAME ARGUMENTS...'");
    Action action;
    action.id = id(line, words[first]);
    action.location = where(line, words[0]);
    action.name = name(line, words[first + 1], "action");
    std::size_t i = first + 2;
    for (; i < words.size() && !is_attribute(words[i]); ++i) action.arguments.push_back(name(line, words[i], "action"));
    for (; i < words.size(); ++i) read_attribute(line, words[i], action);
    ids_.define(action.id, where(line, words[first]));
    plan_.actions.push_back(std::move(action));
  }

  // `ID TASK ARGS... -> METHOD SUBTASK-IDS...`, the words from `first` on.
  void read_decomposition(const Line& line, const std::vector<Word>& words, std::size_t first) {
    auto arrow = std::find_if(words.begin() + static_cast<std::ptrdiff_t>(first), words.end(),
                              [](const Word& w) { return w.text == "->"; });
    if (words.size() < first + 2 || arrow - words.begin() < static_cast<std::ptrdiff_t>(first + 2)) {
      fail(words.size() < first + 2 ? end_of(line) : where(line, words[std::min(words.size() - 1, first + 1)]),
           "expected a decomposition 'ID TASK ARGUMENTS... -> METHOD SUBTASK-IDS...'");
    }
    if (arrow == words.end()) fail(end_of(line), "expected '->' and a method after the task");
    if (arrow + 1 == words.end()) fail(where(line, *arrow), "expected a method name after '->'");
    Decomposition d;
    d.id = id(line, words[first]);
    d.location = where(line, words[0]);
    d.task = name(line, words[first + 1], "task");
    auto arrow_index = static_cast<std::size_t>(arrow - words.begin());
    for (std::size_t i = first + 2; i < arrow_index; ++i) d.arguments.push_back(name(line, words[i], "task"));
    d.method = name(line, words[arrow_index + 1], "task");
    for (std::size_t i = arrow_index + 2; i < words.size(); ++i) {
      d.subtasks.push_back(id(line, words[i]));
      ids_.use(d.subtasks.back(), where(line, words[i]), false);
    }
    ids_.define(d.id, where(line, words[first]));
    plan_.decompositions.push_back(std::move(d));
  }

  void read_native(std::size_t from) {
    native_ = true;
    const Line* length_line = nullptr;
    std::size_t length = 0;
    Word length_word;
    const Line* domain_line = nullptr;
    const Line* problem_line = nullptr;
    auto once = [&](const Line*& seen, const Line& line, std::string_view keyword) {
      if (seen != nullptr) {
        throw core::InputError(core::Diagnostic{
            where(line, 1), fmt::format("a second '{}' line", keyword), {{where(*seen, 1), "the first is here"}}});
      }
      seen = &line;
    };
    for (std::size_t n = from; n < lines_.size(); ++n) {
      const Line& line = lines_[n];
      if (is_comment_or_blank(line.text)) continue;
      std::vector<Word> words = split_words(line.text);
      std::string_view keyword = words[0].text;
      if (keyword == "action") {
        read_action(line, words, 1);
      } else if (keyword == "task") {
        read_decomposition(line, words, 1);
      } else if (keyword == "root") {
        read_root(line, words);
      } else if (keyword == "domain" || keyword == "problem") {
        once(keyword == "domain" ? domain_line : problem_line, line, keyword);
        if (words.size() != 2)
          fail(words.size() < 2 ? end_of(line) : where(line, words[2]), fmt::format("expected '{} NAME'", keyword));
        (keyword == "domain" ? plan_.domain : plan_.problem) = name(line, words[1], std::string(keyword));
      } else if (keyword == "length") {
        once(length_line, line, keyword);
        if (words.size() != 2) fail(words.size() < 2 ? end_of(line) : where(line, words[2]), "expected 'length N'");
        std::optional<StepId> value = parse_id(words[1].text);
        if (!value)
          fail(where(line, words[1]), fmt::format("expected a number of actions, found '{}'", shown(words[1].text)));
        length = *value;
        length_word = words[1];
      } else if (!read_annotation(line, words)) {
        fail(where(line, words[0]), fmt::format("expected 'action', 'task' or 'root' (or 'domain', 'problem', "
                                                "'length'), found '{}'",
                                                shown(keyword)));
      }
    }
    if (root_line_ == nullptr) fail(end_of_text(), "the plan has no 'root' line");
    check_annotation_ids();
    if (length_line != nullptr && length != plan_.actions.size()) {
      fail(where(*length_line, length_word), fmt::format("length {} does not match the {} action line{}", length,
                                                         plan_.actions.size(), plan_.actions.size() == 1 ? "" : "s"));
    }
  }

  void read_ipc_block(std::size_t open) {
    const Line& opener = lines_[open];
    for (std::size_t n = open + 1; n < lines_.size(); ++n) {
      const Line& line = lines_[n];
      std::string_view text = trim(line.text);
      if (text.empty()) continue;
      if (text == "<==") {
        if (root_line_ == nullptr) fail(where(line, 1), "the plan block has no 'root' line");
        return;
      }
      if (text == "==>") {
        throw core::InputError(core::Diagnostic{
            where(line, 1), "'==>' inside a plan block", {{where(opener, 1), "the block opened here is not closed"}}});
      }
      std::vector<Word> words = split_words(line.text);
      bool decomposition = std::any_of(words.begin(), words.end(), [](const Word& w) { return w.text == "->"; });
      if (words[0].text == "root") {
        read_root(line, words);
      } else if (decomposition) {
        read_decomposition(line, words, 0);
      } else if (!parse_id(words[0].text)) {
        fail(where(line, words[0]), fmt::format("expected an action 'ID NAME ARGUMENTS...', 'root IDS...' or a "
                                                "decomposition 'ID TASK ARGUMENTS... -> METHOD SUBTASK-IDS...', "
                                                "found '{}'",
                                                shown(words[0].text)));
      } else if (root_line_ != nullptr) {
        fail(where(line, words[0]),
             "an action after 'root': expected a decomposition "
             "'ID TASK ARGUMENTS... -> METHOD SUBTASK-IDS...'");
      } else {
        read_action(line, words, 0);
      }
    }
    fail(where(opener, 1), "the plan block has no closing '<=='");
  }

  core::SourceLocation end_of_text() const {
    if (lines_.empty()) return {file_, 1, 1};
    return end_of(lines_.back());
  }

  std::string file_;
  std::vector<Line> lines_;
  Plan plan_;
  IdRegistry ids_;
  const Line* root_line_ = nullptr;
  bool native_ = false;
  int version_ = 1;
  std::vector<std::pair<StepId, core::SourceLocation>> links_;  // ids named by streams and `after`
};

// ---- JSON ---------------------------------------------------------------------------------------------

// Where the values of a JSON text are. nlohmann's values carry no positions, so this scans the text (which
// nlohmann has accepted) once and records the offsets of the values a plan has, down to `max_depth`
// (the ids inside a decomposition's subtasks); deeper values are skipped.
struct JsonPlace {
  std::size_t key = std::string_view::npos;  // the member's key, in objects
  std::string_view key_text;                 // as written, without quotes
  std::size_t value = 0;
  std::vector<JsonPlace> items;  // members or elements
};

class JsonPlaces {
 public:
  explicit JsonPlaces(std::string_view text) : text_(text) {
    std::size_t i = skip_space(text.starts_with("\xEF\xBB\xBF") ? 3 : 0);
    root_ = place(i, 0);
  }
  const JsonPlace& root() const { return root_; }

 private:
  static constexpr int max_depth = 4;

  std::size_t skip_space(std::size_t i) const {
    while (i < text_.size() && (text_[i] == ' ' || text_[i] == '\t' || text_[i] == '\n' || text_[i] == '\r')) ++i;
    return i;
  }

  std::size_t skip_string(std::size_t i) const {  // i at the opening quote; returns past the closing one
    ++i;
    while (i < text_.size() && text_[i] != '"') i += text_[i] == '\\' ? 2 : 1;
    return std::min(i + 1, text_.size());
  }

  // Skips any value without recursion: strings are skipped whole, brackets counted.
  std::size_t skip_value(std::size_t i) const {
    std::size_t depth = 0;
    while (i < text_.size()) {
      char c = text_[i];
      if (c == '"') {
        i = skip_string(i);
      } else if (c == '{' || c == '[') {
        ++depth;
        ++i;
      } else if (c == '}' || c == ']') {
        if (depth == 0) return i;
        --depth;
        ++i;
      } else if (c == ',' || c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == ':') {
        if (depth == 0) return i;
        ++i;
      } else {
        ++i;
      }
      if (depth == 0 && (c == '"' || c == '}' || c == ']')) return i;
    }
    return i;
  }

  // Reads the value at i (after white space) into a place; `next_` is left just after it.
  JsonPlace place(std::size_t i, int depth) {
    JsonPlace result;
    result.value = i;
    if (i >= text_.size() || depth >= max_depth || (text_[i] != '{' && text_[i] != '[')) {
      next_ = skip_value(i);
      return result;
    }
    bool object = text_[i] == '{';
    char close = object ? '}' : ']';
    i = skip_space(i + 1);
    while (i < text_.size() && text_[i] != close) {
      std::size_t key = std::string_view::npos;
      std::string_view key_text;
      if (object) {
        key = i;
        std::size_t end = skip_string(i);
        key_text = text_.substr(i + 1, end >= i + 2 ? end - i - 2 : 0);
        i = skip_space(end);
        if (i < text_.size() && text_[i] == ':') ++i;
        i = skip_space(i);
      }
      JsonPlace item = place(i, depth + 1);
      item.key = key;
      item.key_text = key_text;
      result.items.push_back(std::move(item));
      i = skip_space(next_);
      if (i < text_.size() && text_[i] == ',') i = skip_space(i + 1);
      if (i == next_ && i < text_.size() && text_[i] != close) ++i;  // never stall on unexpected bytes
    }
    next_ = std::min(i + 1, text_.size());
    return result;
  }

  std::string_view text_;
  JsonPlace root_;
  std::size_t next_ = 0;
};

class JsonReader {
 public:
  JsonReader(std::string_view text, const std::string& file) : text_(text), file_(file) {
    for (std::size_t i = 0; i < text.size(); ++i) {
      if (text[i] == '\n') line_starts_.push_back(i + 1);
    }
  }

  Plan read() {
    using nlohmann::ordered_json;
    check_nesting();
    ordered_json document;
    try {
      document = ordered_json::parse(text_.begin(), text_.end());
    } catch (const ordered_json::parse_error& error) {
      fail(error.byte == 0 ? 0 : error.byte - 1, "invalid JSON: " + describe(error));
    } catch (const ordered_json::out_of_range& error) {
      // A number beyond a double (1e400): nlohmann gives its text, not its place; its first occurrence is it.
      std::string what = error.what();
      std::size_t open = what.find('\'');
      std::string number = open == std::string::npos ? "" : what.substr(open + 1, what.size() - open - 2);
      std::size_t at = number.empty() ? std::string_view::npos : text_.find(number);
      fail(at == std::string_view::npos ? 0 : at, "invalid JSON: number " + number + " is out of range");
    }
    JsonPlaces places(text_);
    Plan plan;
    plan.file = file_;
    if (!document.is_object()) fail(places.root().value, "expected a JSON object (a saphari-plan)");
    Object top(*this, document, places.root());
    // The format and its version first, so that another file or a newer plan is named as such.
    top.check_keys({"format"});
    const ordered_json& format = top.get("format");
    if (!format.is_string()) fail(top.place("format"), "'format' must be a string");
    if (format.get<std::string>() != plan_format) {
      fail(top.place("format"),
           fmt::format("this is a '{}' file, expected '{}'", shown(format.get<std::string>()), plan_format));
    }
    top.check_keys({"format", "version"});
    const ordered_json& version = top.get("version");
    if (!version.is_number_integer()) fail(top.place("version"), "'version' must be a whole number");
    if (!version.is_number_unsigned() || version.get<std::uint64_t>() < 1 ||
        version.get<std::uint64_t>() > static_cast<std::uint64_t>(plan_format_version)) {
      fail(top.place("version"),
           fmt::format("unsupported {} format version {} (this saphari {} reads versions 1 to {})", plan_format,
                       version.dump(), core::saphari_version(), plan_format_version));
    }
    top.check_keys({"format", "version", "tool", "tool_version", "seed", "domain", "problem", "actions", "root",
                    "decompositions"});
    top.allow_keys({"cost", "action_cost", "penalties", "makespan", "optimality", "streams"});
    top.check_unknown_keys();
    if (!top.get("tool").is_string()) fail(top.place("tool"), "'tool' must be a string");
    if (!top.get("tool_version").is_string()) fail(top.place("tool_version"), "'tool_version' must be a string");
    if (!top.get("seed").is_number_unsigned())
      fail(top.place("seed"), "'seed' must be a whole number from 0 to 18446744073709551615");
    plan.seed = top.get("seed").get<std::uint64_t>();
    plan.domain = optional_name(top, "domain");
    plan.problem = optional_name(top, "problem");

    IdRegistry ids(file_);
    const JsonPlace& actions_place = top.place_of("actions");
    const ordered_json& actions = top.get("actions");
    if (!actions.is_array()) fail(actions_place.value, "'actions' must be an array");
    for (std::size_t i = 0; i < actions.size(); ++i) {
      const JsonPlace& place = item(actions_place, i);
      if (!actions[i].is_object()) fail(place.value, "an action must be an object {\"id\", \"name\", \"arguments\"}");
      Object entry(*this, actions[i], place);
      entry.check_keys({"id", "name", "arguments"});
      entry.allow_keys({"actors", "cost", "duration", "start", "end", "after"});
      entry.check_unknown_keys();
      Action action;
      action.id = id(entry.get("id"), entry.place("id"));
      action.name = name(entry.get("name"), entry.place("name"));
      action.arguments = names(entry.get("arguments"), entry.place_of("arguments"));
      if (entry.has("actors")) action.actors = names(entry.get("actors"), entry.place_of("actors"));
      for (auto [key, field, location] : {std::tuple{"cost", &Action::cost, &Action::cost_location},
                                          std::tuple{"duration", &Action::duration, &Action::duration_location},
                                          std::tuple{"start", &Action::start, &Action::start_location},
                                          std::tuple{"end", &Action::end, &Action::end_location}}) {
        if (!entry.has(key)) continue;
        action.*field = number(entry.get(key), entry.place(key));
        action.*location = where(entry.place(key));
      }
      if (entry.has("after")) action.after = plain_ids(entry.get("after"), entry.place_of("after"));
      action.location = where(place.value);
      ids.define(action.id, where(entry.place("id")));
      plan.actions.push_back(std::move(action));
    }

    const JsonPlace& root_place = top.place_of("root");
    plan.root = id_list(top.get("root"), root_place, "root", ids, true);
    plan.root_location = where(root_place.value);

    const JsonPlace& decompositions_place = top.place_of("decompositions");
    const ordered_json& decompositions = top.get("decompositions");
    if (!decompositions.is_array()) fail(decompositions_place.value, "'decompositions' must be an array");
    for (std::size_t i = 0; i < decompositions.size(); ++i) {
      const JsonPlace& place = item(decompositions_place, i);
      if (!decompositions[i].is_object()) {
        fail(place.value,
             "a decomposition must be an object {\"id\", \"task\", \"arguments\", \"method\", \"subtasks\"}");
      }
      Object entry(*this, decompositions[i], place);
      entry.check_keys({"id", "task", "arguments", "method", "subtasks"});
      entry.check_unknown_keys();
      Decomposition d;
      d.id = id(entry.get("id"), entry.place("id"));
      d.task = name(entry.get("task"), entry.place("task"));
      d.arguments = names(entry.get("arguments"), entry.place_of("arguments"));
      d.method = name(entry.get("method"), entry.place("method"));
      d.subtasks = id_list(entry.get("subtasks"), entry.place_of("subtasks"), "subtasks", ids, false);
      d.location = where(place.value);
      ids.define(d.id, where(entry.place("id")));
      plan.decompositions.push_back(std::move(d));
    }
    ids.check_uses();
    read_annotations(top, plan);
    return plan;
  }

 private:
  using Json = nlohmann::ordered_json;

  double number(const Json& value, std::size_t place) const {
    if (!value.is_number()) fail(place, "expected a number");
    return value.get<double>();
  }

  std::vector<StepId> plain_ids(const Json& value, const JsonPlace& place) const {
    if (!value.is_array()) fail(place.value, "expected an array of ids");
    std::vector<StepId> result;
    for (std::size_t i = 0; i < value.size(); ++i) result.push_back(id(value[i], item(place, i).value));
    return result;
  }

  template <typename Object>
  void read_annotations(const Object& top, Plan& plan) const {
    bool any = false;
    for (auto [key, field, location] : {std::tuple{"cost", &Plan::cost, &Plan::cost_location},
                                        std::tuple{"action_cost", &Plan::action_cost, &Plan::action_cost_location},
                                        std::tuple{"makespan", &Plan::makespan, &Plan::makespan_location}}) {
      if (!top.has(key)) continue;
      plan.*field = number(top.get(key), top.place(key));
      plan.*location = where(top.place(key));
      any = true;
    }
    if (top.has("optimality")) {
      if (!top.get("optimality").is_string()) fail(top.place("optimality"), "'optimality' must be a string");
      plan.optimality = top.get("optimality").template get<std::string>();
      any = true;
    }
    if (top.has("penalties")) {
      const Json& list = top.get("penalties");
      const JsonPlace& place = top.place_of("penalties");
      if (!list.is_array()) fail(place.value, "'penalties' must be an array");
      for (std::size_t i = 0; i < list.size(); ++i) {
        if (!list[i].is_object()) fail(item(place, i).value, "a penalty must be an object {\"rule\", \"penalty\"}");
        Object entry(*this, list[i], item(place, i));
        entry.check_keys({"rule", "penalty"});
        entry.check_unknown_keys();
        plan.penalties.push_back({name(entry.get("rule"), entry.place("rule")),
                                  number(entry.get("penalty"), entry.place("penalty")), where(entry.place("penalty"))});
      }
      any = true;
    }
    std::unordered_set<StepId> actions;
    for (const Action& a : plan.actions) actions.insert(a.id);
    if (top.has("streams")) {
      const Json& list = top.get("streams");
      const JsonPlace& place = top.place_of("streams");
      if (!list.is_array()) fail(place.value, "'streams' must be an array");
      for (std::size_t i = 0; i < list.size(); ++i) {
        if (!list[i].is_object()) fail(item(place, i).value, "a stream must be an object {\"agent\", \"actions\"}");
        Object entry(*this, list[i], item(place, i));
        entry.check_keys({"agent", "actions"});
        entry.check_unknown_keys();
        Stream stream{name(entry.get("agent"), entry.place("agent")),
                      plain_ids(entry.get("actions"), entry.place_of("actions"))};
        for (std::size_t k = 0; k < stream.actions.size(); ++k) {
          if (!actions.contains(stream.actions[k])) {
            fail(item(entry.place_of("actions"), k).value,
                 fmt::format("{} is not the id of an action of the plan", stream.actions[k]));
          }
        }
        plan.streams.push_back(std::move(stream));
      }
      any = true;
    }
    for (const Action& a : plan.actions) {
      for (StepId id : a.after) {
        if (!actions.contains(id)) {
          throw core::InputError(a.location,
                                 fmt::format("action {} waits for {}, which is not an action of the plan", a.id, id));
        }
      }
    }
    plan.annotated = any;
  }

  // An object with the places of its members, checked for duplicate, missing and unknown keys.
  class Object {
   public:
    Object(const JsonReader& reader, const Json& value, const JsonPlace& place)
        : reader_(reader), value_(value), place_(place) {
      std::unordered_map<std::string_view, std::size_t> first;
      for (std::size_t i = 0; i < place.items.size(); ++i) {
        auto [found, inserted] = first.emplace(place.items[i].key_text, i);
        if (!inserted) {
          throw core::InputError(
              core::Diagnostic{reader_.where(place.items[i].key),
                               fmt::format("duplicate key '{}'", shown(place.items[i].key_text)),
                               {{reader_.where(place.items[found->second].key), "first given here"}}});
        }
      }
    }

    void check_keys(std::vector<std::string_view> keys) {
      known_ = std::move(keys);
      for (std::string_view key : known_) {
        if (!value_.contains(std::string(key))) reader_.fail(place_.value, fmt::format("missing key '{}'", key));
      }
    }

    /// Keys that may be there (the version 2 annotations); `has` tells whether one is.
    void allow_keys(std::initializer_list<std::string_view> keys) { known_.insert(known_.end(), keys); }
    bool has(std::string_view key) const { return value_.contains(std::string(key)); }

    void check_unknown_keys() const {
      for (const JsonPlace& member : place_.items) {
        if (std::find(known_.begin(), known_.end(), member.key_text) == known_.end()) {
          reader_.fail(member.key, fmt::format("unknown key '{}'", shown(member.key_text)));
        }
      }
      // A key written with escapes is not found by its text; nlohmann decoded it.
      for (const auto& [key, member] : value_.items()) {
        if (std::find(known_.begin(), known_.end(), key) == known_.end()) {
          reader_.fail(place_.value, fmt::format("unknown key '{}'", shown(key)));
        }
      }
    }

    const Json& get(std::string_view key) const { return value_.at(std::string(key)); }

    const JsonPlace& place_of(std::string_view key) const {
      for (const JsonPlace& member : place_.items) {
        if (member.key_text == key) return member;
      }
      return place_;
    }
    std::size_t place(std::string_view key) const { return place_of(key).value; }

   private:
    const JsonReader& reader_;
    const Json& value_;
    const JsonPlace& place_;
    std::vector<std::string_view> known_;
  };

  // A plan nests four levels deep. Deeper texts are refused before nlohmann sees them: copying and
  // destroying its values recurses over the nesting.
  void check_nesting() const {
    constexpr std::size_t max_nesting = 64;
    std::size_t depth = 0;
    bool in_string = false;
    for (std::size_t i = 0; i < text_.size(); ++i) {
      char c = text_[i];
      if (in_string) {
        if (c == '\\')
          ++i;
        else if (c == '"')
          in_string = false;
      } else if (c == '"') {
        in_string = true;
      } else if (c == '{' || c == '[') {
        if (++depth > max_nesting) fail(i, fmt::format("JSON nested more than {} levels deep", max_nesting));
      } else if ((c == '}' || c == ']') && depth > 0) {
        --depth;
      }
    }
  }

  static std::string describe(const Json::parse_error& error) {
    std::string_view what = error.what();
    std::size_t column = what.find("column ");
    std::size_t colon = column == std::string_view::npos ? std::string_view::npos : what.find(": ", column);
    if (colon != std::string_view::npos) return std::string(what.substr(colon + 2));
    std::size_t bracket = what.find("] ");
    return std::string(bracket == std::string_view::npos ? what : what.substr(bracket + 2));
  }

  core::SourceLocation where(std::size_t offset) const {
    auto after = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
    std::size_t line = static_cast<std::size_t>(after - line_starts_.begin());
    std::size_t column = offset - line_starts_[line - 1] + 1;
    return {file_, clamp32(line), clamp32(column)};
  }

  [[noreturn]] void fail(std::size_t offset, std::string message) const {
    throw core::InputError(where(offset), std::move(message));
  }

  static const JsonPlace& item(const JsonPlace& array, std::size_t i) {
    return i < array.items.size() ? array.items[i] : array;
  }

  StepId id(const Json& value, std::size_t offset) const {
    if (!value.is_number_unsigned() || value.get<std::uint64_t>() > std::numeric_limits<StepId>::max()) {
      fail(offset, std::string(id_expected));
    }
    return static_cast<StepId>(value.get<std::uint64_t>());
  }

  std::string name(const Json& value, std::size_t offset) const {
    if (!value.is_string() || !is_plan_name(value.get_ref<const std::string&>())) {
      fail(offset, "expected a name (a non-empty string without spaces, control characters, '=' or ';')");
    }
    return value.get<std::string>();
  }

  std::string optional_name(const Object& object, std::string_view key) const {
    const Json& value = object.get(key);
    if (value.is_string() && value.get_ref<const std::string&>().empty()) return {};
    return name(value, object.place(key));
  }

  std::vector<std::string> names(const Json& value, const JsonPlace& place) const {
    if (!value.is_array()) fail(place.value, "expected an array of names");
    std::vector<std::string> result;
    for (std::size_t i = 0; i < value.size(); ++i) result.push_back(name(value[i], item(place, i).value));
    return result;
  }

  std::vector<StepId> id_list(const Json& value, const JsonPlace& place, std::string_view key, IdRegistry& ids,
                              bool in_root) const {
    if (!value.is_array()) fail(place.value, fmt::format("'{}' must be an array of ids", key));
    std::vector<StepId> result;
    for (std::size_t i = 0; i < value.size(); ++i) {
      result.push_back(id(value[i], item(place, i).value));
      ids.use(result.back(), where(item(place, i).value), in_root);
    }
    return result;
  }

  std::string_view text_;
  std::string file_;
  std::vector<std::size_t> line_starts_{0};
};

}  // namespace

std::optional<PlanFormat> detect_plan_format(std::string_view text) {
  std::vector<Line> lines = split_lines(text);
  if (!lines.empty() && looks_like_header(lines[0].text)) {
    std::size_t next = 1;
    while (next < lines.size() && is_comment_or_blank(lines[next].text)) ++next;
    return next < lines.size() && trim(lines[next].text) == "==>" ? PlanFormat::Ipc : PlanFormat::Native;
  }
  if (looks_like_json(text)) return PlanFormat::Json;
  for (const Line& line : lines) {
    if (trim(line.text) == "==>") return PlanFormat::Ipc;
  }
  return std::nullopt;
}

Plan read_plan(std::string_view text, const std::string& file) {
  core::check_text(text, file);  // a plan's names go into JSON plans and traces, which take only UTF-8
  std::vector<Line> first = split_lines(text.substr(0, text.find('\n')));
  if (!(first.size() == 1 && looks_like_header(first[0].text)) && looks_like_json(text)) {
    return JsonReader(text, file).read();
  }
  return LineReader(text, file).read();
}

Plan read_plan_file(const std::string& path) { return read_plan(core::read_text_file(path), path); }

}  // namespace saphari::plan
