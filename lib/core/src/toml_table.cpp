#include "saphari/core/toml_table.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>

#include "saphari/core/edit_distance.hpp"

namespace saphari::core {

struct TomlDocument::Parsed {
  std::string file;
  toml::table root;
};

namespace {

SourceLocation location(const std::string& file, const toml::source_region& region) {
  return {file, region.begin.line, region.begin.column};
}

TomlKind kind_of_node(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table: return TomlKind::Table;
    case toml::node_type::array: return TomlKind::Array;
    case toml::node_type::string: return TomlKind::String;
    case toml::node_type::integer: return TomlKind::Integer;
    case toml::node_type::floating_point: return TomlKind::FloatingPoint;
    case toml::node_type::boolean: return TomlKind::Boolean;
    case toml::node_type::date: return TomlKind::Date;
    case toml::node_type::time: return TomlKind::Time;
    case toml::node_type::date_time: return TomlKind::DateTime;
    default: return TomlKind::Nothing;
  }
}

std::string_view kind_of(const toml::node& node) { return describe(kind_of_node(node)); }

const toml::table& table_of(const void* table) { return *static_cast<const toml::table*>(table); }

// A key of a table defined by a dotted header (`[channel.confusion]` for `glue`) may carry no place of its own:
// its value's place is the nearest one then.
SourceLocation key_location(const std::string& file, const toml::key& key, const toml::node& value) {
  return location(file, key.source().begin.line != 0 ? key.source() : value.source());
}

}  // namespace

std::string_view describe(TomlKind kind) {
  switch (kind) {
    case TomlKind::Nothing: return "nothing";
    case TomlKind::Table: return "a table";
    case TomlKind::Array: return "an array";
    case TomlKind::String: return "a string";
    case TomlKind::Integer: return "an integer";
    case TomlKind::FloatingPoint: return "a floating-point number";
    case TomlKind::Boolean: return "a boolean";
    case TomlKind::Date: return "a date";
    case TomlKind::Time: return "a time";
    case TomlKind::DateTime: return "a date-time";
  }
  return "nothing";
}

TomlTable::TomlTable(const void* table, const std::string& file, TomlSchema schema, bool top_level)
    : table_(table), file_(&file), context_(std::move(schema.context)), top_level_(top_level) {
  if (schema.others == OtherKeys::Allowed) return;
  for (auto&& [key, node] : table_of(table_)) {
    const std::string_view name = key.str();
    if (std::find(schema.keys.begin(), schema.keys.end(), name) != schema.keys.end()) continue;
    const std::string hint = did_you_mean(name, schema.keys);
    if (schema.others == OtherKeys::RefusedWhenNear && hint.empty()) continue;
    throw InputError(key_location(*file_, key, node), fmt::format("unknown key '{}' in {}{}", name, context_, hint));
  }
}

SourceLocation TomlTable::where() const {
  // The top level has no header; toml++ places it at the file's first byte, which names no line of the file.
  if (top_level_) return {*file_, 0, 0};
  return location(*file_, table_of(table_).source());
}

SourceLocation TomlTable::at(std::string_view key) const {
  const toml::node* node = table_of(table_).get(key);
  return node != nullptr ? location(*file_, node->source()) : where();
}

bool TomlTable::has(std::string_view key) const { return table_of(table_).contains(key); }

TomlKind TomlTable::kind(std::string_view key) const {
  const toml::node* node = table_of(table_).get(key);
  return node != nullptr ? kind_of_node(*node) : TomlKind::Nothing;
}

std::vector<TomlString> TomlTable::keys() const {
  std::vector<TomlString> keys;
  for (auto&& [key, node] : table_of(table_)) keys.push_back({std::string(key.str()), key_location(*file_, key, node)});
  return keys;
}

namespace {

[[noreturn]] void wrong_type(const std::string& file, std::string_view key, const toml::node& node,
                             std::string_view expected) {
  throw InputError(location(file, node.source()), fmt::format("'{}' must be {}, not {}", key, expected, kind_of(node)));
}

}  // namespace

std::optional<double> TomlTable::optional_number(std::string_view key) const {
  const toml::node* node = table_of(table_).get(key);
  if (node == nullptr) return std::nullopt;
  if (const auto* integer = node->as_integer()) return static_cast<double>(integer->get());
  if (const auto* floating = node->as_floating_point()) {
    // TOML writes inf and nan; no quantity of a saphari file is either.
    if (!std::isfinite(floating->get())) fail(key, fmt::format("'{}' must be a finite number", key));
    return floating->get();
  }
  wrong_type(*file_, key, *node, "a number");
}

double TomlTable::number(std::string_view key) const {
  const std::optional<double> value = optional_number(key);
  if (!value) missing(key);
  return *value;
}

std::optional<std::int64_t> TomlTable::optional_integer(std::string_view key) const {
  const toml::node* node = table_of(table_).get(key);
  if (node == nullptr) return std::nullopt;
  if (const auto* integer = node->as_integer()) return integer->get();
  wrong_type(*file_, key, *node, "an integer");
}

std::int64_t TomlTable::integer(std::string_view key) const {
  const std::optional<std::int64_t> value = optional_integer(key);
  if (!value) missing(key);
  return *value;
}

std::optional<std::string> TomlTable::optional_string(std::string_view key) const {
  const toml::node* node = table_of(table_).get(key);
  if (node == nullptr) return std::nullopt;
  const auto* text = node->as_string();
  if (text == nullptr) wrong_type(*file_, key, *node, "a string");
  // Every string of a saphari file names something or is parsed; an empty one is always a mistake.
  if (text->get().empty()) fail(key, fmt::format("'{}' must not be empty", key));
  return text->get();
}

std::string TomlTable::string(std::string_view key) const {
  std::optional<std::string> value = optional_string(key);
  if (!value) missing(key);
  return std::move(*value);
}

std::optional<bool> TomlTable::optional_boolean(std::string_view key) const {
  const toml::node* node = table_of(table_).get(key);
  if (node == nullptr) return std::nullopt;
  if (const auto* flag = node->as_boolean()) return flag->get();
  wrong_type(*file_, key, *node, "a boolean");
}

bool TomlTable::boolean(std::string_view key) const {
  const std::optional<bool> value = optional_boolean(key);
  if (!value) missing(key);
  return *value;
}

std::vector<TomlString> TomlTable::optional_strings(std::string_view key) const {
  std::vector<TomlString> strings;
  const toml::node* node = table_of(table_).get(key);
  if (node == nullptr) return strings;
  const toml::array* array = node->as_array();
  if (array == nullptr) wrong_type(*file_, key, *node, "an array of strings");
  for (const toml::node& element : *array) {
    const auto* text = element.as_string();
    const SourceLocation place = location(*file_, element.source());
    if (text == nullptr) throw InputError(place, fmt::format("'{}' must hold strings, not {}", key, kind_of(element)));
    if (text->get().empty()) throw InputError(place, fmt::format("'{}' must not hold ''", key));
    strings.push_back({text->get(), place});
  }
  return strings;
}

std::vector<TomlString> TomlTable::strings(std::string_view key) const {
  if (!has(key)) missing(key);
  std::vector<TomlString> strings = optional_strings(key);
  if (strings.empty()) fail(key, fmt::format("'{}' must not be empty", key));
  return strings;
}

std::optional<TomlTable> TomlTable::optional_table(std::string_view key, TomlSchema schema) const {
  const toml::node* node = table_of(table_).get(key);
  if (node == nullptr) return std::nullopt;
  const toml::table* table = node->as_table();
  if (table == nullptr) {
    // A top-level table is written `[key]`; one below may be written several ways (inline, dotted header).
    wrong_type(*file_, key, *node, top_level_ ? fmt::format("a table ([{}])", key) : "a table");
  }
  return TomlTable(table, *file_, std::move(schema), false);
}

TomlTable TomlTable::table(std::string_view key, TomlSchema schema) const {
  std::optional<TomlTable> table = optional_table(key, std::move(schema));
  if (!table) {
    if (top_level_) throw InputError(SourceLocation{*file_, 0, 0}, fmt::format("missing table [{}]", key));
    missing(key);
  }
  return std::move(*table);
}

std::vector<TomlTable> TomlTable::tables(std::string_view key, const TomlSchema& schema) const {
  std::vector<TomlTable> tables;
  const toml::node* node = table_of(table_).get(key);
  if (node == nullptr) return tables;
  const toml::array* array = node->as_array();
  if (array == nullptr || !array->is_array_of_tables()) {
    throw InputError(location(*file_, node->source()),
                     fmt::format("'{}' must be an array of tables ([[{}]]), not {}", key, key,
                                 array != nullptr ? "an array of values" : kind_of(*node)));
  }
  for (const toml::node& element : *array) tables.push_back(TomlTable(element.as_table(), *file_, schema, false));
  return tables;
}

TomlTable TomlTable::reopened(TomlSchema schema) const {
  return TomlTable(table_, *file_, std::move(schema), top_level_);
}

void TomlTable::fail(std::string_view key, std::string message) const { throw InputError(at(key), std::move(message)); }

void TomlTable::missing(std::string_view key) const {
  throw InputError(where(), fmt::format("missing key '{}' in {}", key, context_));
}

TomlDocument::TomlDocument(std::string_view text, std::string file) : parsed_(std::make_unique<Parsed>()) {
  parsed_->file = std::move(file);
  try {
    parsed_->root = toml::parse(text, parsed_->file);
  } catch (const toml::parse_error& error) {
    throw InputError(location(parsed_->file, error.source()), std::string(error.description()));
  }
}

TomlDocument::~TomlDocument() = default;
TomlDocument::TomlDocument(TomlDocument&&) noexcept = default;
TomlDocument& TomlDocument::operator=(TomlDocument&&) noexcept = default;

TomlTable TomlDocument::root(TomlSchema schema) const {
  return TomlTable(&parsed_->root, parsed_->file, std::move(schema), true);
}

const std::string& TomlDocument::file() const { return parsed_->file; }

}  // namespace saphari::core
