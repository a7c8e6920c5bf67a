#include "saphari/pomdp/policy.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string_view>

#include "saphari/core/atomic_file.hpp"
#include "saphari/core/file_header.hpp"

namespace saphari::pomdp {
namespace {

constexpr std::string_view policy_format = "saphari-policy";
constexpr int policy_version = 1;

// Ten significant digits: far below any tolerance a policy is used with, and short enough to diff by eye.
std::string number(double value) { return fmt::format("{:.10g}", value); }

void write_names(std::ostream& out, std::string_view key, const std::vector<std::string>& names) {
  out << key << ' ' << names.size();
  for (const std::string& name : names) out << ' ' << name;
  out << '\n';
}

struct Token {
  std::string_view text;
  std::uint32_t line = 0, column = 0;
};

// The policy file, one line at a time, each split into whitespace-separated tokens with their positions.
// Blank lines and comment lines (after the header) are skipped.
class LineReader {
 public:
  LineReader(std::string text, std::string file) : text_(std::move(text)), file_(std::move(file)) {}

  bool next_line() {
    while (position_ < text_.size()) {
      std::size_t end = text_.find('\n', position_);
      if (end == std::string::npos) end = text_.size();
      const std::string_view line(text_.data() + position_, end - position_);
      position_ = end + 1;
      ++line_number_;
      tokens_.clear();
      for (std::size_t i = 0; i < line.size();) {
        if (line[i] == ' ' || line[i] == '\t' || line[i] == '\r') {
          ++i;
          continue;
        }
        const std::size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
        tokens_.push_back({line.substr(start, i - start), line_number_, static_cast<std::uint32_t>(start + 1)});
      }
      const bool comment = !tokens_.empty() && tokens_[0].text.front() == '#' && line_number_ > 1;
      if (!tokens_.empty() && !comment) return true;
    }
    return false;
  }

  const std::vector<Token>& tokens() const { return tokens_; }
  core::SourceLocation at(const Token& token) const { return {file_, token.line, token.column}; }
  core::SourceLocation end_of_file() const { return {file_, line_number_ + 1, 1}; }
  std::string_view raw_first_line() const {
    return std::string_view(text_).substr(0, std::min(text_.find('\n'), text_.size()));
  }

  [[noreturn]] void fail(const Token& token, std::string message) const {
    throw core::InputError(at(token), std::move(message));
  }

  const std::vector<Token>& expect(std::string_view key) {
    if (!next_line()) throw core::InputError(end_of_file(), fmt::format("the policy ends before its '{}' line", key));
    if (tokens_[0].text != key) fail(tokens_[0], fmt::format("expected '{}', found '{}'", key, tokens_[0].text));
    return tokens_;
  }

  double number_at(const Token& token) const {
    double value = 0;
    auto [end, error] = std::from_chars(token.text.data(), token.text.data() + token.text.size(), value);
    if (error != std::errc() || end != token.text.data() + token.text.size() || !std::isfinite(value))
      fail(token, fmt::format("expected a number, found '{}'", token.text));
    return value;
  }

  std::size_t count_at(const Token& token, std::size_t limit) const {
    std::size_t value = 0;
    auto [end, error] = std::from_chars(token.text.data(), token.text.data() + token.text.size(), value);
    if (error != std::errc() || end != token.text.data() + token.text.size())
      fail(token, fmt::format("expected a count, found '{}'", token.text));
    if (value > limit) fail(token, fmt::format("the count {} is larger than {}", value, limit));
    return value;
  }

 private:
  std::string text_;
  std::string file_;
  std::size_t position_ = 0;
  std::uint32_t line_number_ = 0;
  std::vector<Token> tokens_;
};

// A count larger than the file could hold (each entity takes at least two bytes) is refused before allocating.
std::vector<std::string> read_names(LineReader& reader, std::string_view key, std::size_t limit,
                                    core::SourceLocation& at) {
  const std::vector<Token>& tokens = reader.expect(key);
  at = reader.at(tokens[0]);
  if (tokens.size() < 2) reader.fail(tokens[0], fmt::format("'{}' needs a count", key));
  const std::size_t count = reader.count_at(tokens[1], limit);
  if (count == 0) reader.fail(tokens[1], fmt::format("a policy needs at least one of its {}", key));
  if (tokens.size() != count + 2)
    reader.fail(tokens.size() > count + 2 ? tokens[count + 2] : tokens.back(),
                fmt::format("'{}' announces {} names but lists {}", key, count, tokens.size() - 2));
  std::vector<std::string> names;
  for (std::size_t i = 2; i < tokens.size(); ++i) names.emplace_back(tokens[i].text);
  return names;
}

}  // namespace

Policy make_policy(const Model& model, Solution solution) {
  Policy policy;
  policy.states = model.states;
  policy.actions = model.actions;
  policy.observations = model.observations;
  policy.discount = model.discount;
  policy.lower = solution.lower;
  policy.upper = solution.upper;
  policy.status = std::string(describe(solution.status));
  policy.vectors = std::move(solution.vectors);
  return policy;
}

void write_policy(std::ostream& out, const Policy& policy, const std::string& header) {
  out << header << '\n';
  write_names(out, "states", policy.states);
  write_names(out, "actions", policy.actions);
  write_names(out, "observations", policy.observations);
  out << "discount " << number(policy.discount) << '\n';
  std::string status = policy.status;
  for (char& c : status)
    if (c == ' ') c = '-';
  out << "bounds " << number(policy.lower) << ' ' << number(policy.upper) << ' ' << status << '\n';
  out << "vectors " << policy.vectors.size() << '\n';
  for (const AlphaVector& vector : policy.vectors) {
    out << "vector " << policy.actions[vector.action];
    for (Eigen::Index s = 0; s < vector.values.size(); ++s) out << ' ' << number(vector.values[s]);
    out << '\n';
  }
}

void write_alpha(std::ostream& out, const Policy& policy) {
  for (const AlphaVector& vector : policy.vectors) {
    out << vector.action << '\n';
    for (Eigen::Index s = 0; s < vector.values.size(); ++s) out << (s > 0 ? " " : "") << number(vector.values[s]);
    out << "\n\n";
  }
}

Policy read_policy(std::istream& in, const std::string& file_name) {
  std::ostringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  if (text.find('\0') != std::string::npos)
    throw core::InputError({file_name, 1, 1}, "a policy is a text file; this one holds a NUL byte");
  const std::size_t limit = text.size() / 2 + 1;
  LineReader reader(std::move(text), file_name);
  core::parse_header_line(reader.raw_first_line(), policy_format, policy_version, {file_name, 1, 1}, "#");
  reader.next_line();  // the header
  Policy policy;
  policy.states = read_names(reader, "states", limit, policy.states_at);
  policy.actions = read_names(reader, "actions", limit, policy.actions_at);
  policy.observations = read_names(reader, "observations", limit, policy.observations_at);
  {
    const std::vector<Token>& tokens = reader.expect("discount");
    if (tokens.size() != 2) reader.fail(tokens[0], "'discount' takes one number");
    policy.discount = reader.number_at(tokens[1]);
  }
  {
    const std::vector<Token>& tokens = reader.expect("bounds");
    if (tokens.size() != 4) reader.fail(tokens[0], "'bounds' takes the lower bound, the upper bound and a status");
    policy.lower = reader.number_at(tokens[1]);
    policy.upper = reader.number_at(tokens[2]);
    policy.status = std::string(tokens[3].text);
  }
  const std::vector<Token>& count_line = reader.expect("vectors");
  if (count_line.size() != 2) reader.fail(count_line[0], "'vectors' takes a count");
  const std::size_t count = reader.count_at(count_line[1], limit);
  if (count == 0) reader.fail(count_line[1], "a policy needs at least one vector");
  const std::size_t S = policy.states.size();
  for (std::size_t v = 0; v < count; ++v) {
    const std::vector<Token>& tokens = reader.expect("vector");
    if (tokens.size() < 2) reader.fail(tokens[0], "'vector' needs an action and the values");
    std::size_t action = policy.actions.size();
    for (std::size_t a = 0; a < policy.actions.size(); ++a)
      if (policy.actions[a] == tokens[1].text) action = a;
    if (action == policy.actions.size()) reader.fail(tokens[1], fmt::format("unknown action '{}'", tokens[1].text));
    if (tokens.size() != S + 2)
      reader.fail(tokens.size() > S + 2 ? tokens[S + 2] : tokens.back(),
                  fmt::format("a vector needs {} values, one per state; this one has {}", S, tokens.size() - 2));
    AlphaVector vector{Vector(static_cast<Eigen::Index>(S)), action};
    for (std::size_t s = 0; s < S; ++s) vector.values[static_cast<Eigen::Index>(s)] = reader.number_at(tokens[s + 2]);
    policy.vectors.push_back(std::move(vector));
  }
  if (reader.next_line())
    reader.fail(reader.tokens()[0], fmt::format("the policy announced {} vectors; this line is one too many", count));
  return policy;
}

Policy read_policy_file(const std::string& path) {
  std::istringstream in(core::read_text_file(path));
  return read_policy(in, path);
}

void check_policy_matches(const Policy& policy, const Model& model, const std::string& policy_file) {
  const auto compare = [&](std::string_view what, const std::vector<std::string>& ours,
                           const std::vector<std::string>& theirs, const core::SourceLocation& at) {
    if (ours == theirs) return;
    std::string detail = fmt::format("{} {} in the policy, {} in the model", ours.size(), what, theirs.size());
    for (std::size_t i = 0; i < std::min(ours.size(), theirs.size()); ++i)
      if (ours[i] != theirs[i]) {
        detail = fmt::format("its {} {} is '{}', the model's is '{}'", what, i, ours[i], theirs[i]);
        break;
      }
    throw core::InputError(core::Diagnostic{at.file.empty() ? core::SourceLocation{policy_file, 0, 0} : at,
                                            fmt::format("the policy was solved for another model: {}", detail),
                                            {{model.source, "the model"}}});
  };
  compare("states", policy.states, model.states, policy.states_at);
  compare("actions", policy.actions, model.actions, policy.actions_at);
  compare("observations", policy.observations, model.observations, policy.observations_at);
}

}  // namespace saphari::pomdp
