#include "saphari/trace/writer.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <type_traits>

#include "fields.hpp"

namespace saphari::trace {
namespace {

void append_string(std::string& line, const std::string& text) {
  // nlohmann's escaping is the one its parser (the reader) undoes; invalid UTF-8 is replaced rather than
  // thrown, so that a strange file name on the command line cannot stop a run.
  line += nlohmann::json(text).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

template <class Value>
void append_value(std::string& line, const Value& value);

template <class Item>
void append_fields(std::string& line, const Item& item, bool first) {
  detail::for_each_field(item, [&](const char* key, const auto& value) {
    using V = std::decay_t<decltype(value)>;
    if constexpr (std::is_same_v<V, std::optional<double>>) {
      if (!value) return;
    }
    if (!first) line += ',';
    first = false;
    line += '"';
    line += key;
    line += "\":";
    append_value(line, value);
  });
}

template <class Value>
void append_value(std::string& line, const Value& value) {
  if constexpr (std::is_same_v<Value, std::string>) {
    append_string(line, value);
  } else if constexpr (std::is_same_v<Value, bool>) {
    line += value ? "true" : "false";
  } else if constexpr (std::is_same_v<Value, double>) {
    line += format_number(value);
  } else if constexpr (std::is_same_v<Value, std::optional<double>>) {
    line += format_number(*value);
  } else if constexpr (std::is_integral_v<Value>) {
    line += fmt::format("{}", value);
  } else if constexpr (std::is_same_v<Value, std::vector<std::string>>) {
    line += '[';
    for (std::size_t i = 0; i < value.size(); ++i) {
      if (i > 0) line += ',';
      append_string(line, value[i]);
    }
    line += ']';
  } else {
    // A vector of nested structs (inputs, parameters, candidates).
    line += '[';
    for (std::size_t i = 0; i < value.size(); ++i) {
      if (i > 0) line += ',';
      line += '{';
      append_fields(line, value[i], true);
      line += '}';
    }
    line += ']';
  }
}

}  // namespace

std::string format_number(double x) {
  if (!std::isfinite(x)) throw std::invalid_argument(fmt::format("trace: cannot write the number {}", x));
  double rounded = round6(x);
  // Whole numbers without a point: what a reader of any language parses back to the same double.
  if (rounded == std::trunc(rounded) && std::fabs(rounded) < 1e15) {
    return fmt::format("{}", static_cast<long long>(rounded));
  }
  std::string text = fmt::format("{:.6f}", rounded);
  while (text.back() == '0') text.pop_back();
  if (text.back() == '.') text.pop_back();
  return text;
}

std::string to_line(const Event& event) {
  std::string line;
  std::visit(
      [&](const auto& e) {
        line += "{\"event\":\"";
        line += detail::event_name_of<std::decay_t<decltype(e)>>();
        line += '"';
        append_fields(line, e, false);
        line += '}';
      },
      event);
  return line;
}

Writer::Writer(std::ostream& out) : out_(out) {}

void Writer::write(const Event& event) {
  line_ = to_line(event);
  line_ += '\n';
  out_.write(line_.data(), static_cast<std::streamsize>(line_.size()));
}

}  // namespace saphari::trace
