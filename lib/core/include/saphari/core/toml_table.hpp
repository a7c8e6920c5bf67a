#pragma once
/// The one TOML table reader of saphari: every TOML file (worlds, dialogues, the executive's parameters) is read
/// through it, so that every file gets the same located errors and the same "did you mean".
///
/// A TomlDocument parses a file; a TomlTable is one of its tables, opened under a TomlSchema: the keys it may
/// hold, checked when it is opened (an unknown key is an error at the key, naming the nearest allowed key), and
/// the name messages give it. Its values are checked when read: a missing key is an error at the table, a value
/// of the wrong type or range an error at the value.
///
///     core::TomlDocument document(text, "w.world.toml");
///     core::TomlTable top = document.root({"the world file", {"map", "robot"}});
///     core::TomlTable robot = top.table("robot", {"[robot]", {"name", "speed"}});
///     double speed = robot.number("speed");  // w.world.toml:3:9: error: 'speed' must be a number, not a string
///     if (speed <= 0) robot.fail("speed", "the robot's speed must be positive");
///
/// It checks the shape of a file, not its meaning: the readers give the names in it their sense. toml++ stays
/// behind it, out of this header. Dates and times, which no saphari file holds, have no accessor.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "saphari/core/diagnostic.hpp"

namespace saphari::core {

/// What a table does with a key its schema does not list.
enum class OtherKeys {
  Refused,          ///< an error at the key, naming the nearest listed key when one is near
  RefusedWhenNear,  ///< left to other readers of the file, unless near a listed key: then taken for a misspelling
  Allowed,          ///< the file chooses the keys (a confusion table's intents): read them by keys()
};

/// The kind of a TOML value.
enum class TomlKind { Nothing, Table, Array, String, Integer, FloatingPoint, Boolean, Date, Time, DateTime };

/// The kind as messages name it: "a table", "an array", "a string", "an integer", "a floating-point number",
/// "a boolean", "a date", "a time", "a date-time", "nothing".
std::string_view describe(TomlKind kind);

/// The keys a table may hold and how messages name it.
struct TomlSchema {
  std::string context;                 ///< "[map]", "[[object]]", "the world file": `missing key 'x' in [map]`
  std::vector<std::string_view> keys;  ///< the keys it may hold (views of literals: not owned)
  OtherKeys others = OtherKeys::Refused;
};

/// A string of the file with its place: a key, or an element of an array of strings.
struct TomlString {
  std::string text;
  SourceLocation where;
};

class TomlDocument;

/// One table of a TomlDocument, checked against its schema. A view: it must not outlive its document.
/// Every accessor throws InputError, worded as in its comment.
class TomlTable {
 public:
  /// The name messages give the table (its schema's context).
  const std::string& context() const noexcept { return context_; }
  /// The table's place: its header (`[map]`, `[[object]]`), the brace of an inline table, the file (no line) for
  /// the top level.
  SourceLocation where() const;
  /// The place of the value of `key`, or where() when it has none.
  SourceLocation at(std::string_view key) const;
  bool has(std::string_view key) const;
  /// The kind of the value of `key`, Nothing when absent: for a reader's own message about a value.
  TomlKind kind(std::string_view key) const;
  /// The table's keys, each at its place, in the order of their names (toml++'s order, not the file's).
  std::vector<TomlString> keys() const;

  /// An integer or a floating-point number: `'x' must be a number, not a string`, `'x' must be a finite number`;
  /// absent: `missing key 'x' in [map]` at the table.
  double number(std::string_view key) const;
  std::optional<double> optional_number(std::string_view key) const;
  /// An integer only: `'x' must be an integer, not a floating-point number`.
  std::int64_t integer(std::string_view key) const;
  std::optional<std::int64_t> optional_integer(std::string_view key) const;
  /// A string that is not empty: `'x' must be a string, not an integer`, `'x' must not be empty`.
  std::string string(std::string_view key) const;
  std::optional<std::string> optional_string(std::string_view key) const;
  /// `'x' must be a boolean, not an integer`.
  bool boolean(std::string_view key) const;
  std::optional<bool> optional_boolean(std::string_view key) const;
  /// An array of strings that are not empty, each at its place: `'x' must be an array of strings, not a string`,
  /// at an element `'x' must hold strings, not an integer` and `'x' must not hold ''`. strings() also refuses an
  /// empty array (`'x' must not be empty`); optional_strings() gives none for an absent key or an empty array.
  std::vector<TomlString> strings(std::string_view key) const;
  std::vector<TomlString> optional_strings(std::string_view key) const;

  /// A table (`[robot]` at the top level, `expect = {...}` in a table), opened under `schema`: `'x' must be a
  /// table ([x]), not an integer` at the top level, `'x' must be a table, not an integer` below; absent:
  /// `missing table [x]` at the file (top level), `missing key 'x' in [[intent]]` at the table (below).
  TomlTable table(std::string_view key, TomlSchema schema) const;
  std::optional<TomlTable> optional_table(std::string_view key, TomlSchema schema) const;
  /// The tables of an array of tables (`[[object]]`), each opened under `schema`; none when absent:
  /// `'x' must be an array of tables ([[x]]), not an array of values`.
  std::vector<TomlTable> tables(std::string_view key, const TomlSchema& schema) const;
  /// The same table under another schema: for a table whose keys depend on one of its values (a move's kind).
  TomlTable reopened(TomlSchema schema) const;

  /// Throws InputError(at(key), message): for the readers' own checks of a value.
  [[noreturn]] void fail(std::string_view key, std::string message) const;
  /// Throws `missing key 'x' in [map]` at the table.
  [[noreturn]] void missing(std::string_view key) const;

 private:
  friend class TomlDocument;
  // `table` is a toml::table of the document, held as void so that toml++ stays out of this header.
  TomlTable(const void* table, const std::string& file, TomlSchema schema, bool top_level);
  const void* table_;
  const std::string* file_;
  std::string context_;
  bool top_level_;
};

/// A parsed TOML file: it owns the tables its TomlTables view.
class TomlDocument {
 public:
  /// Parses `text`, read from `file` (the name every location carries). Throws InputError at toml++'s location
  /// for malformed TOML, with toml++'s description.
  TomlDocument(std::string_view text, std::string file);
  ~TomlDocument();
  TomlDocument(TomlDocument&&) noexcept;
  TomlDocument& operator=(TomlDocument&&) noexcept;

  /// The top-level table, opened under `schema` (its keys are the file's tables: `unknown key 'mapp' in the
  /// world file (did you mean 'map'?)`).
  TomlTable root(TomlSchema schema) const;
  const std::string& file() const;

 private:
  struct Parsed;
  std::unique_ptr<Parsed> parsed_;
};

}  // namespace saphari::core
