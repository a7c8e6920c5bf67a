#include "saphari/trace/reader.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <type_traits>

#include "canonical.hpp"
#include "fields.hpp"
#include "saphari/core/atomic_file.hpp"
#include "saphari/core/diagnostic.hpp"

namespace saphari::trace {
namespace {

using nlohmann::json;

// The column (from 1) of the top-level key `key` in the object on `line`, or 1 when it is not found. nlohmann
// keeps no positions, so the line is scanned again; only on the way to an error.
std::uint32_t key_column(std::string_view line, std::string_view key) {
  int depth = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    char c = line[i];
    if (c == '{' || c == '[') {
      ++depth;
    } else if (c == '}' || c == ']') {
      --depth;
    } else if (c == '"') {
      std::size_t start = i;
      for (++i; i < line.size() && line[i] != '"'; ++i) {
        if (line[i] == '\\') ++i;
      }
      if (depth != 1) continue;
      std::size_t after = i + 1;
      while (after < line.size() && (line[after] == ' ' || line[after] == '\t' || line[after] == '\r')) ++after;
      if (after < line.size() && line[after] == ':' && line.substr(start + 1, i - start - 1) == key) {
        return static_cast<std::uint32_t>(start + 1);
      }
    }
  }
  return 1;
}

std::string found(const json& value) {
  switch (value.type()) {
    case json::value_t::null: return "null";
    case json::value_t::object: return "an object";
    case json::value_t::array: return "an array";
    case json::value_t::string: return "a string";
    case json::value_t::boolean: return value.get<bool>() ? "true" : "false";
    default: return value.dump();  // a number: show it
  }
}

// One line being decoded: where it is, for the diagnostics.
class LineDecoder {
 public:
  LineDecoder(const std::string& file, std::uint32_t line, std::string_view text)
      : file_(file), line_(line), text_(text) {}

  [[noreturn]] void fail(std::uint32_t column, std::string message) const {
    throw core::InputError({file_, line_, column}, std::move(message));
  }
  [[noreturn]] void fail_at_key(std::string_view top_key, std::string message) const {
    fail(key_column(text_, top_key), std::move(message));
  }

  json parse() const {
    try {
      return json::parse(text_.begin(), text_.end());
    } catch (const json::parse_error& error) {
      // A NUL byte or bytes that are not UTF-8 are said as such, not as the JSON error they make.
      try {
        core::check_text(text_, file_);
      } catch (const core::InputError& not_text) {
        fail(not_text.diagnostic().location.column, not_text.diagnostic().message);
      }
      // what() reads "[json.exception.parse_error.101] parse error at line 1, column 6: syntax error ...": keep
      // what comes after the position, which this diagnostic gives itself.
      std::string what = error.what();
      std::size_t colon = what.find(": ", what.find("column"));
      std::string reason = colon == std::string::npos ? what : what.substr(colon + 2);
      auto column = static_cast<std::uint32_t>(std::max<std::size_t>(error.byte, 1));
      fail(column, "malformed JSON: " + reason);
    } catch (const json::out_of_range& error) {
      // A number beyond a double (1e400): nlohmann gives its text, not its place; its first occurrence is it.
      std::string what = error.what();
      std::size_t open = what.find('\'');
      std::string number = open == std::string::npos ? "" : what.substr(open + 1, what.size() - open - 2);
      std::size_t at = number.empty() ? std::string_view::npos : text_.find(number);
      fail(static_cast<std::uint32_t>(at == std::string_view::npos ? 1 : at + 1),
           "malformed JSON: number " + number + " is out of range");
    }
  }

  // Fills every member of `item` from `object`, refusing a missing, mistyped or unknown key. `where` names the
  // object in messages ("the \"decision\" event", "candidates[2] of the \"decision\" event"); `top_key` is the
  // key of the line's object that holds it (for the column), empty at the top.
  template <class Item>
  void decode(const json& object, Item& item, const std::string& where, std::string_view top_key) const {
    std::vector<std::string_view> known;
    if (top_key.empty()) known.push_back("event");
    detail::for_each_field(item, [&](const char* key, auto& member) {
      known.push_back(key);
      std::string_view column_key = top_key.empty() ? std::string_view(key) : top_key;
      auto it = object.find(key);
      if (it == object.end()) {
        if constexpr (std::is_same_v<std::decay_t<decltype(member)>, std::optional<double>>) {
          member.reset();
          return;
        }
        fail(top_key.empty() ? 1 : key_column(text_, top_key), fmt::format("missing key \"{}\" in {}", key, where));
      }
      decode_value(*it, member, key, where, column_key);
    });
    for (const auto& entry : object.items()) {
      bool is_known = false;
      for (std::string_view k : known) is_known = is_known || k == entry.key();
      if (!is_known) {
        fail(top_key.empty() ? key_column(text_, entry.key()) : key_column(text_, top_key),
             fmt::format("unknown key \"{}\" in {}", entry.key(), where));
      }
    }
  }

 private:
  [[noreturn]] void wrong_type(const json& value, const std::string& what, const std::string& where,
                               std::string_view column_key, const char* expected) const {
    fail_at_key(column_key, fmt::format("{} in {} must be {}, not {}", what, where, expected, found(value)));
  }

  template <class Member>
  void decode_value(const json& value, Member& member, const std::string& key, const std::string& where,
                    std::string_view column_key) const {
    std::string what = "key \"" + key + "\"";
    if constexpr (std::is_same_v<Member, std::string>) {
      if (!value.is_string()) wrong_type(value, what, where, column_key, "a string");
      member = value.get<std::string>();
    } else if constexpr (std::is_same_v<Member, bool>) {
      if (!value.is_boolean()) wrong_type(value, what, where, column_key, "true or false");
      member = value.get<bool>();
    } else if constexpr (std::is_same_v<Member, double> || std::is_same_v<Member, std::optional<double>>) {
      if (!value.is_number()) wrong_type(value, what, where, column_key, "a number");
      member = value.get<double>();
    } else if constexpr (std::is_same_v<Member, std::uint64_t>) {
      if (!value.is_number_unsigned()) wrong_type(value, what, where, column_key, "a non-negative integer");
      member = value.get<std::uint64_t>();
    } else if constexpr (std::is_same_v<Member, int>) {
      bool fits = (value.is_number_unsigned() &&
                   value.get<std::uint64_t>() <= static_cast<std::uint64_t>(std::numeric_limits<int>::max())) ||
                  (value.is_number_integer() && !value.is_number_unsigned() &&
                   value.get<std::int64_t>() >= std::numeric_limits<int>::min());
      if (!fits) wrong_type(value, what, where, column_key, "an integer");
      member = value.get<int>();
    } else {
      // A vector of strings or of nested structs.
      if (!value.is_array()) wrong_type(value, what, where, column_key, "an array");
      member.clear();
      member.reserve(value.size());
      for (std::size_t i = 0; i < value.size(); ++i) {
        const json& element = value[i];
        std::string element_name = fmt::format("{}[{}]", key, i);
        typename Member::value_type decoded{};
        if constexpr (std::is_same_v<typename Member::value_type, std::string>) {
          if (!element.is_string()) wrong_type(element, element_name, where, column_key, "a string");
          decoded = element.get<std::string>();
        } else {
          if (!element.is_object()) wrong_type(element, element_name, where, column_key, "an object");
          decode(element, decoded, element_name + " of " + where, column_key);
        }
        member.push_back(std::move(decoded));
      }
    }
  }

  const std::string& file_;
  std::uint32_t line_;
  std::string_view text_;
};

template <class T>
Event decode_as(const LineDecoder& decoder, const json& object) {
  T item{};
  decoder.decode(object, item, fmt::format("the \"{}\" event", detail::event_name_of<T>()), {});
  return item;
}

using DecodeFunction = Event (*)(const LineDecoder&, const json&);

const std::map<std::string, DecodeFunction, std::less<>>& decoders() {
  static const std::map<std::string, DecodeFunction, std::less<>> table = [] {
    std::map<std::string, DecodeFunction, std::less<>> t;
    auto add = [&]<class T>(T*) { t[detail::event_name_of<T>()] = &decode_as<T>; };
    add(static_cast<TrialBegin*>(nullptr));
    add(static_cast<Placement*>(nullptr));
    add(static_cast<NodeEvent*>(nullptr));
    add(static_cast<Activation*>(nullptr));
    add(static_cast<Contention*>(nullptr));
    add(static_cast<Dispatch*>(nullptr));
    add(static_cast<Completion*>(nullptr));
    add(static_cast<WmvChange*>(nullptr));
    add(static_cast<WorldEvent*>(nullptr));
    add(static_cast<Supervision*>(nullptr));
    add(static_cast<Decision*>(nullptr));
    add(static_cast<DialogueMove*>(nullptr));
    add(static_cast<TrialEnd*>(nullptr));
    return t;
  }();
  return table;
}

// The "event" value of an object, refusing what is not an event.
std::string event_kind(const LineDecoder& decoder, const json& object) {
  if (!object.is_object()) decoder.fail(1, "expected an event (a JSON object), not " + found(object));
  auto it = object.find("event");
  if (it == object.end()) decoder.fail(1, "missing key \"event\"");
  if (!it->is_string()) decoder.fail_at_key("event", "key \"event\" must be a string, not " + found(*it));
  return it->get<std::string>();
}

Header decode_header(const LineDecoder& decoder, const json& object) {
  std::string kind = event_kind(decoder, object);
  if (kind != "header") {
    decoder.fail(
        1, fmt::format("the first line must be the trace header (\"event\":\"header\"), not a \"{}\" event", kind));
  }
  // Format and version first: a newer version may have other keys, and deserves the clearer message.
  auto format = object.find("format");
  if (format != object.end() && format->is_string() && format->get<std::string>() != trace_format) {
    decoder.fail_at_key("format", fmt::format("not a saphari trace: format \"{}\" (expected \"{}\")",
                                              format->get<std::string>(), trace_format));
  }
  auto version = object.find("version");
  if (version != object.end() && version->is_number_integer() && version->get<std::int64_t>() > trace_format_version) {
    decoder.fail_at_key("version",
                        fmt::format("trace format version {} is newer than this reader's ({}): use a newer saphari",
                                    version->dump(), trace_format_version));
  }
  Header header;
  decoder.decode(object, header, "the \"header\" event", {});
  if (header.version < 1) {
    decoder.fail_at_key("version", fmt::format("trace format version {} does not exist", header.version));
  }
  return header;
}

// The structure of a trace file: one header, then trials that begin and end, each once.
class Structure {
 public:
  Structure(const std::string& file, const Header& header) : file_(file), header_(header) {}

  void accept(const Event& event, std::uint32_t line) {
    if (const auto* begin = std::get_if<TrialBegin>(&event)) {
      if (open_) {
        fail(line, fmt::format("trial {} begins inside trial {}, which has not ended", begin->trial, open_->trial),
             open_->line, fmt::format("trial {} begins here", open_->trial));
      }
      if (auto seen = seen_.find(begin->trial); seen != seen_.end()) {
        fail(line, fmt::format("trial {} again: a trial is in a file once", begin->trial), seen->second,
             fmt::format("trial {} begins here first", begin->trial));
      }
      if (begin->trial < header_.first_trial || begin->trial - header_.first_trial >= header_.trial_count) {
        fail(line, fmt::format("trial {} is not among the header's trials ({} from {})", begin->trial,
                               header_.trial_count, header_.first_trial));
      }
      seen_[begin->trial] = line;
      open_ = Open{begin->trial, line};
      return;
    }
    if (!open_) {
      if (std::holds_alternative<Header>(event)) fail(line, "a second header: the header is the first line only");
      fail(line, fmt::format("a \"{}\" event outside a trial (after an \"end\", before the next \"trial\")",
                             event_name(event)));
    }
    if (const auto* end = std::get_if<TrialEnd>(&event)) {
      if (end->trial != open_->trial) {
        fail(line, fmt::format("the \"end\" of trial {} inside trial {}", end->trial, open_->trial), open_->line,
             fmt::format("trial {} begins here", open_->trial));
      }
      open_.reset();
      return;
    }
    if (std::holds_alternative<Header>(event)) fail(line, "a second header: the header is the first line only");
  }

  void finish(std::uint32_t last_line) {
    std::uint32_t end_line = last_line + 1;
    if (open_) {
      fail(end_line,
           fmt::format("the file ends inside trial {}, which has no \"end\" event (truncated?)", open_->trial),
           open_->line, fmt::format("trial {} begins here", open_->trial));
    }
    if (seen_.size() != header_.trial_count) {
      fail(end_line, fmt::format("the header announces {} trial{}, the file has {} (truncated?)", header_.trial_count,
                                 header_.trial_count == 1 ? "" : "s", seen_.size()));
    }
  }

 private:
  struct Open {
    std::uint64_t trial;
    std::uint32_t line;
  };

  [[noreturn]] void fail(std::uint32_t line, std::string message, std::uint32_t note_line = 0,
                         std::string note = {}) const {
    core::Diagnostic diagnostic{{file_, line, 1}, std::move(message), {}, core::Severity::Error};
    if (note_line != 0) diagnostic.notes.push_back({{file_, note_line, 1}, std::move(note)});
    throw core::InputError(std::move(diagnostic));
  }

  const std::string& file_;
  const Header& header_;
  std::optional<Open> open_;
  std::map<std::uint64_t, std::uint32_t> seen_;  // trial -> line of its "trial" event
};

}  // namespace

struct TraceReader::State {
  State(std::istream& input, std::string name) : in(input), file(std::move(name)) {}

  std::unique_ptr<std::ifstream> owned;  // the file opened by path, when the reader opened it
  std::istream& in;
  std::string file;
  std::string text;
  std::uint32_t line = 0;
  Header header;
  std::optional<Structure> structure;  // refers to file and header, which never move: State lives on the heap
  bool ended = false;

  void read_header() {
    if (!std::getline(in, text)) throw core::InputError({file, 1, 1}, "empty file: expected the trace header");
    ++line;
    LineDecoder decoder(file, line, text);
    header = decode_header(decoder, decoder.parse());
    structure.emplace(file, header);
  }
};

namespace {

std::istream& open_trace(const std::string& path, std::unique_ptr<std::ifstream>& owned) {
  if (path == "-") return std::cin;
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) throw core::InputError({path, 0, 0}, "is a directory, not a file");
  owned = std::make_unique<std::ifstream>(path, std::ios::binary);
  if (!*owned) throw core::InputError({path, 0, 0}, std::string("cannot open file: ") + std::strerror(errno));
  return *owned;
}

}  // namespace

TraceReader::TraceReader(const std::string& path) {
  std::unique_ptr<std::ifstream> owned;
  std::istream& in = open_trace(path, owned);
  state_ = std::make_unique<State>(in, input_name(path));
  state_->owned = std::move(owned);
  state_->read_header();
}

TraceReader::TraceReader(std::istream& in, std::string file) : state_(std::make_unique<State>(in, std::move(file))) {
  state_->read_header();
}

TraceReader::~TraceReader() = default;
TraceReader::TraceReader(TraceReader&&) noexcept = default;
TraceReader& TraceReader::operator=(TraceReader&&) noexcept = default;

const Header& TraceReader::header() const noexcept { return state_->header; }
const std::string& TraceReader::file() const noexcept { return state_->file; }
std::uint32_t TraceReader::line() const noexcept { return state_->line; }

std::optional<Event> TraceReader::next() {
  State& s = *state_;
  if (s.ended) return std::nullopt;
  if (!std::getline(s.in, s.text)) {
    if (s.in.bad()) throw core::InputError({s.file, s.line, 0}, std::string("read error: ") + std::strerror(errno));
    s.structure->finish(s.line);
    s.ended = true;
    return std::nullopt;
  }
  ++s.line;
  Event event;
  if (detail::decode_canonical(s.text, event)) {
    s.structure->accept(event, s.line);
    return event;
  }
  LineDecoder decoder(s.file, s.line, s.text);
  json object = decoder.parse();
  std::string kind = event_kind(decoder, object);
  if (kind == "header") {
    event = Header{};
  } else {
    auto decode = decoders().find(kind);
    if (decode == decoders().end()) decoder.fail_at_key("event", fmt::format("unknown event \"{}\"", kind));
    event = decode->second(decoder, object);
  }
  s.structure->accept(event, s.line);
  return event;
}

Header read_trace(std::istream& in, const std::string& file, const EventHandler& on_event) {
  TraceReader reader(in, file);
  while (std::optional<Event> event = reader.next()) on_event(*event, reader.line());
  return reader.header();
}

Trace read_trace(std::istream& in, const std::string& file) {
  Trace trace;
  trace.file = file;
  trace.header = read_trace(in, file, [&](const Event& event, std::uint32_t line) {
    trace.events.push_back(event);
    trace.lines.push_back(line);
  });
  return trace;
}

std::string input_name(const std::string& path) { return path == "-" ? "<stdin>" : path; }

Header read_trace_file(const std::string& path, const EventHandler& on_event) {
  TraceReader reader(path);
  while (std::optional<Event> event = reader.next()) on_event(*event, reader.line());
  return reader.header();
}

Trace read_trace_file(const std::string& path) {
  Trace trace;
  trace.file = input_name(path);
  trace.header = read_trace_file(path, [&](const Event& event, std::uint32_t line) {
    trace.events.push_back(event);
    trace.lines.push_back(line);
  });
  return trace;
}

}  // namespace saphari::trace
