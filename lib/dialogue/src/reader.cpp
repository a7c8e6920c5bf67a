// The dialogue file reader: toml++ parses, this file checks the schema of docs/dialogue-format.md, resolves the
// names and compiles the graph into a pomdp::Model.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <sstream>

#include "saphari/core/edit_distance.hpp"
#include "saphari/core/toml_table.hpp"
#include "saphari/dialogue/dialogue.hpp"

namespace saphari::dialogue {
namespace {

using Location = core::SourceLocation;

// How far from 1 a sum of the file's probabilities may be and still count as exact (decimal fractions in binary).
constexpr double rounding = 1e-9;

using core::edit_distance;

// core::did_you_mean among `names`, each named by `name_of`.
template <typename Range, typename Name>
std::string suggestion(const Range& names, std::string_view wanted, Name name_of) {
  std::vector<std::string_view> candidates;
  for (const auto& named : names) candidates.push_back(name_of(named));
  return core::did_you_mean(wanted, candidates);
}

using core::TomlTable;
using Item = core::TomlString;

std::optional<double> optional_probability(const TomlTable& table, std::string_view key) {
  std::optional<double> value = table.optional_number(key);
  if (value && (*value < 0 || *value > 1))
    table.fail(key, fmt::format("'{}' must be a probability in [0, 1], not {}", key, *value));
  return value;
}

double probability(const TomlTable& table, std::string_view key) {
  std::optional<double> value = optional_probability(table, key);
  if (!value) table.missing(key);
  return *value;
}

[[noreturn]] void duplicate(const Location& where, std::string_view kind, std::string_view name,
                            const Location& first) {
  core::Diagnostic diagnostic{where, fmt::format("duplicate {} '{}'", kind, name), {{first, "the first is here"}}};
  throw core::InputError(std::move(diagnostic));
}

// Names become parts of state, action and observation names (`requested/bring-glue`, `speech=stop,conf=high`).
void check_name(const Location& where, std::string_view kind, std::string_view name) {
  for (char c : name) {
    if (c == '/' || c == ',' || c == '=' || std::isspace(static_cast<unsigned char>(c)) != 0)
      throw core::InputError(where, fmt::format("{} name '{}' must not contain '/', ',', '=' or spaces", kind, name));
  }
}

std::string row_sum_message(std::string_view what, double sum) {
  return fmt::format("{} sum to {:.6g}, not 1 (tolerance {:g})", what, sum, pomdp::row_sum_tolerance);
}

struct IntentSpec {
  Intent intent;
  Location name_where;
  std::optional<TomlTable> expect;  // the file names its keys: channels
};

struct ChannelSpec {
  Channel channel;
  std::vector<Location> value_where;
  std::size_t none = 0;
  std::optional<double> accuracy;
  std::optional<double> miss;
  std::vector<double> right;                             // P(bin | the intent's own value), per bin
  std::vector<double> wrong;                             // P(bin | another value)
  std::vector<std::optional<std::vector<double>>> rows;  // per intent: an explicit confusion row
  std::vector<std::size_t> expected;                     // per intent: the value heard when interpreted right
};

struct NodeSpec {
  std::string name;
  bool final = false;
  Location where;
};

struct MoveSpec {
  MoveKind kind = MoveKind::Wait;
  std::string name;                  // ask and wait
  std::vector<std::size_t> intents;  // confirm and execute
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  std::vector<Location> edge_where;
  std::optional<double> reward, right, wrong;
  Location where;
};

// Where one action leaves one node.
struct Edge {
  std::size_t move = 0;
  std::size_t to = 0;
  Location where;
};

struct Rewards {
  double right = 0, wrong = 0, ask = 0, confirm = 0, wait = 0, unavailable = 0;
};

class Reader {
 public:
  Reader(const core::TomlDocument& document, const Options& options)
      : top_(document.root({"the dialogue file", {"dialogue", "rewards", "reply", "intent", "channel", "flow"}})),
        file_(document.file()),
        options_(options) {}

  Model read() {
    read_header();
    read_rewards();
    for (const TomlTable& table : top_.tables("intent", {"[[intent]]", {"name", "prior", "task", "expect"}}))
      read_intent(table);
    if (intents_.empty()) throw core::InputError(Location{file_, 0, 0}, "missing [[intent]]: a dialogue needs intents");
    check_priors();
    for (const TomlTable& table :
         top_.tables("channel",
                     {"[[channel]]", {"name", "values", "none", "accuracy", "miss", "confidence", "bin", "confusion"}}))
      read_channel(table);
    if (channels_.empty())
      throw core::InputError(Location{file_, 0, 0}, "missing [[channel]]: a dialogue needs a channel to hear the user");
    for (std::size_t i = 0; i < intents_.size(); ++i) read_expectations(i);
    check_channels();
    const std::optional<TomlTable> reply = top_.optional_table("reply", {"[reply]", {"yes_if_right", "yes_if_wrong"}});
    has_reply_ = reply.has_value();
    if (reply) read_reply(*reply);
    for (const TomlTable& table : top_.tables("flow", {"[[flow]]", {"name", "nodes", "final", "move"}}))
      read_flow(table);
    if (moves_.empty()) throw core::InputError(Location{file_, 0, 0}, "missing [[flow]]: a dialogue needs moves");
    check_graph();
    return compile();
  }

 private:
  void read_header() {
    const TomlTable header = top_.table("dialogue", {"[dialogue]", {"version", "discount", "start"}});
    double version = header.number("version");
    if (version != format_version)
      header.fail("version", fmt::format("unsupported dialogue format version {} (this reader knows version {})",
                                         version, format_version));
    discount_ = header.number("discount");
    if (!(discount_ > 0 && discount_ <= 1))
      header.fail("discount", fmt::format("the discount must be in (0, 1], not {}", discount_));
    discount_where_ = header.at("discount");
    start_ = header.string("start");
    start_where_ = header.at("start");
  }

  void read_rewards() {
    const TomlTable table =
        top_.table("rewards", {"[rewards]", {"right", "wrong", "ask", "confirm", "wait", "unavailable"}});
    rewards_.right = table.number("right");
    rewards_.wrong = table.number("wrong");
    rewards_.ask = table.optional_number("ask").value_or(0);
    rewards_.confirm = table.optional_number("confirm").value_or(0);
    rewards_.wait = table.optional_number("wait").value_or(0);
    rewards_.unavailable = table.optional_number("unavailable").value_or(rewards_.wrong);
  }

  void read_intent(const TomlTable& table) {
    IntentSpec spec;
    spec.intent.name = table.string("name");
    spec.intent.source = table.where();
    spec.name_where = table.at("name");
    check_name(table.at("name"), "intent", spec.intent.name);
    if (const IntentSpec* other = find_intent(spec.intent.name))
      duplicate(table.at("name"), "intent", spec.intent.name, other->name_where);
    spec.intent.prior = probability(table, "prior");
    if (std::optional<std::string> task = table.optional_string("task")) {
      spec.intent.task = parse_task(*task, table.at("task"));
      check_known(*spec.intent.task, table.at("task"));
    }
    spec.expect = table.optional_table(
        "expect", {fmt::format("the expectations of intent '{}'", spec.intent.name), {}, core::OtherKeys::Allowed});
    intents_.push_back(std::move(spec));
  }

  const IntentSpec* find_intent(std::string_view name) const {
    for (const IntentSpec& spec : intents_)
      if (spec.intent.name == name) return &spec;
    return nullptr;
  }
  std::size_t intent_index(std::string_view name, const Location& where) const {
    for (std::size_t i = 0; i < intents_.size(); ++i)
      if (intents_[i].intent.name == name) return i;
    throw core::InputError(
        where, fmt::format("unknown intent '{}'{}", name,
                           suggestion(intents_, name,
                                      [](const IntentSpec& spec) -> std::string_view { return spec.intent.name; })));
  }

  void check_known(const TaskTerm& task, const Location& where) const {
    if (!options_.known_tasks || task.is_stop()) return;
    const std::vector<TaskSignature>& known = *options_.known_tasks;
    for (const TaskSignature& signature : known)
      if (signature.name == task.name && signature.arity == task.args.size()) return;
    std::vector<std::pair<std::size_t, std::string>> nearest;
    for (const TaskSignature& signature : known) {
      std::size_t distance = edit_distance(signature.name, task.name) + (signature.arity != task.args.size() ? 1 : 0);
      nearest.emplace_back(distance, TaskTerm{signature.name, std::vector<std::string>(signature.arity)}.signature());
    }
    std::sort(nearest.begin(), nearest.end());
    nearest.erase(std::unique(nearest.begin(), nearest.end()), nearest.end());
    core::Diagnostic diagnostic{where, fmt::format("unknown task {}", task.signature()), {}};
    if (nearest.empty()) {
      diagnostic.notes.push_back({where, "no task is known"});
    } else {
      std::string names;
      for (std::size_t i = 0; i < nearest.size() && i < 3; ++i) names += (i > 0 ? ", " : "") + nearest[i].second;
      diagnostic.notes.push_back({where, fmt::format("the nearest known tasks are {}", names)});
    }
    throw core::InputError(std::move(diagnostic));
  }

  // A sum of the file's probabilities that must be 1: an error beyond the tolerance, a warning beyond rounding
  // (the caller then divides by the sum, so that the compiled rows sum to 1 up to rounding).
  void check_sum(const Location& where, const std::string& what, double sum) {
    if (std::abs(sum - 1) > pomdp::row_sum_tolerance) throw core::InputError(where, row_sum_message(what, sum));
    if (std::abs(sum - 1) > rounding)
      warnings_.push_back({where,
                           fmt::format("{} sum to {:.9g}, 1 within the tolerance; renormalised", what, sum),
                           {},
                           core::Severity::Warning});
  }

  void check_priors() {
    double sum = 0;
    for (const IntentSpec& spec : intents_) sum += spec.intent.prior;
    check_sum(intents_.front().intent.source, "the intents' priors", sum);
    for (IntentSpec& spec : intents_) spec.intent.prior /= sum;
  }

  void read_channel(const TomlTable& table) {
    ChannelSpec spec;
    Channel& channel = spec.channel;
    channel.name = table.string("name");
    channel.source = table.where();
    check_name(table.at("name"), "channel", channel.name);
    if (channel.name == "reply" || channel.name == "none")
      table.fail("name", fmt::format("the channel name '{}' is reserved for what confirm and execute moves hear",
                                     channel.name));
    check_factor(table.at("name"), channel.name);
    for (Item& item : table.strings("values")) {
      check_name(item.where, "value", item.text);
      auto it = std::find(channel.values.begin(), channel.values.end(), item.text);
      if (it != channel.values.end())
        duplicate(item.where, fmt::format("value of channel '{}'", channel.name), item.text,
                  spec.value_where[static_cast<std::size_t>(it - channel.values.begin())]);
      channel.values.push_back(std::move(item.text));
      spec.value_where.push_back(item.where);
    }
    if (channel.values.size() < 2)
      table.fail("values", fmt::format("channel '{}' needs at least two values", channel.name));
    channel.none = table.optional_string("none").value_or("none");
    spec.none = value_index(spec, channel.none, table.at(table.has("none") ? "none" : "values"));
    spec.accuracy = optional_probability(table, "accuracy");
    spec.miss = optional_probability(table, "miss");
    if (spec.miss && !spec.accuracy) table.fail("miss", "'miss' needs 'accuracy'");
    if (spec.accuracy && spec.miss && *spec.accuracy + *spec.miss > 1 + pomdp::row_sum_tolerance)
      table.fail("miss", fmt::format("'accuracy' + 'miss' is {:.6g}, more than 1", *spec.accuracy + *spec.miss));
    read_bins(table, spec);
    spec.rows.resize(intents_.size());
    const std::optional<TomlTable> confusion = table.optional_table(
        "confusion", {fmt::format("the confusion of channel '{}'", channel.name), {}, core::OtherKeys::Allowed});
    if (confusion) read_confusion(*confusion, spec);
    channels_.push_back(std::move(spec));
  }

  // Channel names and confidence labels are the factors of observation names: they must differ.
  void check_factor(const Location& where, const std::string& name) {
    for (const Item& factor : factors_)
      if (factor.text == name) duplicate(where, "channel or confidence label", name, factor.where);
    factors_.push_back({name, where});
  }

  std::size_t value_index(const ChannelSpec& spec, std::string_view value, const Location& where) const {
    const std::vector<std::string>& values = spec.channel.values;
    auto it = std::find(values.begin(), values.end(), value);
    if (it != values.end()) return static_cast<std::size_t>(it - values.begin());
    throw core::InputError(
        where, fmt::format("'{}' is not a value of channel '{}'{}", value, spec.channel.name,
                           suggestion(values, value, [](const std::string& v) -> std::string_view { return v; })));
  }

  void read_bins(const TomlTable& table, ChannelSpec& spec) {
    Channel& channel = spec.channel;
    const std::vector<TomlTable> bins = table.tables(
        "bin", {fmt::format("a [[channel.bin]] of channel '{}'", channel.name), {"name", "min", "right", "wrong"}});
    if (bins.empty()) {
      if (table.has("confidence"))
        table.fail("confidence", "'confidence' labels bins, and the channel has no [[channel.bin]]");
      return;
    }
    channel.confidence = table.optional_string("confidence").value_or("conf");
    Location label_where = table.at(table.has("confidence") ? "confidence" : "bin");
    check_name(label_where, "confidence label", channel.confidence);
    check_factor(label_where, channel.confidence);
    std::vector<Location> bin_where;
    for (std::size_t index = 0; index < bins.size(); ++index) {
      const TomlTable& bin = bins[index];
      Channel::Bin entry{bin.string("name"), optional_probability(bin, "min").value_or(0)};
      check_name(bin.at("name"), "bin", entry.name);
      for (std::size_t b = 0; b < channel.bins.size(); ++b)
        if (channel.bins[b].name == entry.name)
          duplicate(bin.at("name"), fmt::format("bin of channel '{}'", channel.name), entry.name, bin_where[b]);
      if (!channel.bins.empty() && entry.min >= channel.bins.back().min)
        bin.fail("min", fmt::format("bin '{}' of channel '{}' must have a smaller 'min' than the bin before it ({})",
                                    entry.name, channel.name, channel.bins.back().min));
      if (index + 1 == bins.size() && entry.min != 0)
        bin.fail("min",
                 fmt::format("the last bin of channel '{}' must have min = 0, so that every confidence has a bin",
                             channel.name));
      spec.right.push_back(probability(bin, "right"));
      spec.wrong.push_back(probability(bin, "wrong"));
      bin_where.push_back(bin.where());
      channel.bins.push_back(std::move(entry));
    }
    double right = 0, wrong = 0;
    for (std::size_t b = 0; b < spec.right.size(); ++b) {
      right += spec.right[b];
      wrong += spec.wrong[b];
    }
    check_sum(bin_where.front(), fmt::format("the bins' 'right' probabilities of channel '{}'", channel.name), right);
    check_sum(bin_where.front(), fmt::format("the bins' 'wrong' probabilities of channel '{}'", channel.name), wrong);
    for (std::size_t b = 0; b < spec.right.size(); ++b) {
      spec.right[b] /= right;
      spec.wrong[b] /= wrong;
    }
  }

  void read_confusion(const TomlTable& confusion, ChannelSpec& spec) {
    for (const Item& key : confusion.keys()) {
      std::size_t intent = intent_index(key.text, key.where);
      if (spec.rows[intent])
        throw core::InputError(
            key.where, fmt::format("duplicate confusion row '{}' in channel '{}'", key.text, spec.channel.name));
      if (confusion.kind(key.text) != core::TomlKind::Table)
        confusion.fail(key.text, fmt::format("the confusion row '{}' of channel '{}' must be a table of probabilities, "
                                             "not {}",
                                             key.text, spec.channel.name, describe(confusion.kind(key.text))));
      const TomlTable row =
          confusion.table(key.text, {fmt::format("the confusion row '{}' of channel '{}'", key.text, spec.channel.name),
                                     {},
                                     core::OtherKeys::Allowed});
      std::vector<double> probabilities(spec.channel.values.size(), 0.0);
      double sum = 0;
      for (const Item& value : row.keys()) {
        std::size_t v = value_index(spec, value.text, value.where);
        probabilities[v] = probability(row, value.text);
        sum += probabilities[v];
      }
      check_sum(confusion.at(key.text),
                fmt::format("the probabilities of confusion row '{}' of channel '{}'", key.text, spec.channel.name),
                sum);
      for (double& p : probabilities) p /= sum;
      spec.rows[intent] = std::move(probabilities);
    }
  }

  // An intent's own value on each channel: `expect`, else the value named after the intent, else none.
  void read_expectations(std::size_t i) {
    const IntentSpec& intent = intents_[i];
    for (ChannelSpec& channel : channels_) {
      const std::vector<std::string>& values = channel.channel.values;
      auto it = std::find(values.begin(), values.end(), intent.intent.name);
      channel.expected.push_back(it != values.end() ? static_cast<std::size_t>(it - values.begin()) : channel.none);
    }
    if (!intent.expect) return;
    for (const Item& key : intent.expect->keys()) {
      auto channel = std::find_if(channels_.begin(), channels_.end(),
                                  [&](const ChannelSpec& c) { return c.channel.name == key.text; });
      if (channel == channels_.end()) {
        throw core::InputError(
            key.where, fmt::format("unknown channel '{}'{}", key.text,
                                   suggestion(channels_, key.text, [](const ChannelSpec& c) -> std::string_view {
                                     return c.channel.name;
                                   })));
      }
      channel->expected[i] = value_index(*channel, intent.expect->string(key.text), intent.expect->at(key.text));
    }
  }

  void check_channels() const {
    for (const ChannelSpec& channel : channels_) {
      if (channel.accuracy) continue;
      for (std::size_t i = 0; i < intents_.size(); ++i)
        if (!channel.rows[i])
          throw core::InputError(channel.channel.source,
                                 fmt::format("channel '{}' needs 'accuracy' or a confusion row for intent '{}'",
                                             channel.channel.name, intents_[i].intent.name));
    }
  }

  void read_reply(const TomlTable& table) {
    yes_if_right_ = probability(table, "yes_if_right");
    yes_if_wrong_ = probability(table, "yes_if_wrong");
  }

  std::size_t node_of(const std::vector<std::size_t>& flow_nodes, const std::string& flow, const Item& item) const {
    for (std::size_t n : flow_nodes)
      if (nodes_[n].name == item.text) return n;
    std::string message = fmt::format("unknown node '{}' in flow '{}'", item.text, flow);
    for (const NodeSpec& node : nodes_)
      if (node.name == item.text) {
        core::Diagnostic diagnostic{
            item.where,
            message,
            {{node.where, fmt::format("a node of another flow: list it in the nodes of flow '{}' "
                                      "to connect the flows",
                                      flow)}}};
        throw core::InputError(std::move(diagnostic));
      }
    throw core::InputError(
        item.where,
        message + suggestion(flow_nodes, item.text, [&](std::size_t n) -> std::string_view { return nodes_[n].name; }));
  }

  void read_flow(const TomlTable& table) {
    std::string name = table.string("name");
    check_name(table.at("name"), "flow", name);
    for (const Item& flow : flows_)
      if (flow.text == name) duplicate(table.at("name"), "flow", name, flow.where);
    flows_.push_back({name, table.at("name")});
    std::vector<std::size_t> flow_nodes;
    for (Item& item : table.strings("nodes")) {
      check_name(item.where, "node", item.text);
      for (std::size_t n : flow_nodes)
        if (nodes_[n].name == item.text)
          duplicate(item.where, fmt::format("node in flow '{}'", name), item.text, nodes_[n].where);
      auto it =
          std::find_if(nodes_.begin(), nodes_.end(), [&](const NodeSpec& node) { return node.name == item.text; });
      if (it == nodes_.end()) {
        nodes_.push_back({item.text, false, item.where});
        it = nodes_.end() - 1;
      }
      flow_nodes.push_back(static_cast<std::size_t>(it - nodes_.begin()));
    }
    for (const Item& item : table.optional_strings("final")) nodes_[node_of(flow_nodes, name, item)].final = true;
    const std::vector<TomlTable> moves =
        table.tables("move", {fmt::format("a [[flow.move]] of flow '{}'", name),
                              {"kind", "name", "intents", "edges", "reward", "right", "wrong"}});
    if (moves.empty()) table.missing("move");
    for (const TomlTable& move : moves) read_move(move, name, flow_nodes);
  }

  // `t` is checked against the keys of every kind of move; once its kind is known, against those of its kind.
  void read_move(const TomlTable& t, const std::string& flow, const std::vector<std::size_t>& flow_nodes) {
    std::string kind_text = t.string("kind");
    MoveSpec move;
    if (kind_text == "ask") {
      move.kind = MoveKind::Ask;
    } else if (kind_text == "confirm") {
      move.kind = MoveKind::Confirm;
    } else if (kind_text == "execute") {
      move.kind = MoveKind::Execute;
    } else if (kind_text == "wait") {
      move.kind = MoveKind::Wait;
    } else {
      t.fail("kind", fmt::format("unknown move kind '{}' (a move is ask, confirm, execute or wait)", kind_text));
    }
    std::string context =
        fmt::format("{} move of flow '{}'",
                    (move.kind == MoveKind::Ask || move.kind == MoveKind::Execute) ? fmt::format("an {}", kind_text)
                                                                                   : fmt::format("a {}", kind_text),
                    flow);
    const bool per_intent = move.kind == MoveKind::Confirm || move.kind == MoveKind::Execute;
    const TomlTable table =
        t.reopened({std::move(context),
                    per_intent ? (move.kind == MoveKind::Execute
                                      ? std::vector<std::string_view>{"kind", "intents", "edges", "right", "wrong"}
                                      : std::vector<std::string_view>{"kind", "intents", "edges", "reward"})
                               : std::vector<std::string_view>{"kind", "name", "edges", "reward"}});
    move.where = table.where();
    if (!per_intent) {
      move.name = table.optional_string("name").value_or(kind_text);
      check_name(table.at("name"), "move", move.name);
    } else if (table.has("intents")) {
      for (const Item& item : table.strings("intents")) {
        std::size_t i = intent_index(item.text, item.where);
        if (move.kind == MoveKind::Execute && !intents_[i].intent.task)
          throw core::InputError(item.where, fmt::format("intent '{}' has no task to execute", item.text));
        if (std::find(move.intents.begin(), move.intents.end(), i) != move.intents.end())
          throw core::InputError(item.where, fmt::format("intent '{}' is listed twice", item.text));
        move.intents.push_back(i);
      }
    } else {
      for (std::size_t i = 0; i < intents_.size(); ++i)
        if (intents_[i].intent.task) move.intents.push_back(i);
      if (move.intents.empty())
        throw core::InputError(move.where, fmt::format("no intent has a task to {}", kind_text));
    }
    move.reward = table.optional_number("reward");
    move.right = table.optional_number("right");
    move.wrong = table.optional_number("wrong");
    for (const Item& item : table.strings("edges")) {
      std::size_t arrow = item.text.find("->");
      auto trim = [](std::string_view text) {
        while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front())) != 0) text.remove_prefix(1);
        while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back())) != 0) text.remove_suffix(1);
        return std::string(text);
      };
      std::string from = arrow == std::string::npos ? "" : trim(std::string_view(item.text).substr(0, arrow));
      std::string to = arrow == std::string::npos ? "" : trim(std::string_view(item.text).substr(arrow + 2));
      if (from.empty() || to.empty())
        throw core::InputError(item.where, fmt::format("an edge is written \"from -> to\", not \"{}\"", item.text));
      std::size_t source = node_of(flow_nodes, flow, {from, item.where});
      std::size_t target = node_of(flow_nodes, flow, {to, item.where});
      if (nodes_[source].final)
        throw core::InputError(item.where, fmt::format("the edge leaves the final node '{}'", from));
      move.edges.emplace_back(source, target);
      move.edge_where.push_back(item.where);
    }
    moves_.push_back(std::move(move));
  }

  void check_graph() const {
    auto start = std::find_if(nodes_.begin(), nodes_.end(), [&](const NodeSpec& node) { return node.name == start_; });
    if (start == nodes_.end())
      throw core::InputError(
          start_where_,
          fmt::format("unknown start node '{}'{}", start_,
                      suggestion(nodes_, start_, [](const NodeSpec& node) -> std::string_view { return node.name; })));
    if (start->final) throw core::InputError(start_where_, fmt::format("the start node '{}' is final", start_));
    std::vector<bool> reached(nodes_.size(), false);
    std::vector<std::size_t> frontier{static_cast<std::size_t>(start - nodes_.begin())};
    reached[frontier.front()] = true;
    while (!frontier.empty()) {
      std::size_t node = frontier.back();
      frontier.pop_back();
      for (const MoveSpec& move : moves_)
        for (auto [from, to] : move.edges)
          if (from == node && !reached[to]) {
            reached[to] = true;
            frontier.push_back(to);
          }
    }
    for (std::size_t n = 0; n < nodes_.size(); ++n)
      if (!reached[n])
        throw core::InputError(nodes_[n].where, fmt::format("node '{}' cannot be reached from the start node '{}'",
                                                            nodes_[n].name, start_));
    if (!has_reply_)
      for (const MoveSpec& move : moves_)
        if (move.kind == MoveKind::Confirm)
          throw core::InputError(move.where,
                                 "missing table [reply]: a confirm move needs the user's yes/no error rates");
  }

  // P(o | intent) over the product of the channels, first channel most significant.
  std::vector<double> interpretation(std::size_t intent) const {
    std::vector<double> joint{1.0};
    for (const ChannelSpec& channel : channels_) {
      const std::size_t values = channel.channel.values.size();
      std::vector<double> p(values, 0.0);
      const std::size_t own = channel.expected[intent];
      if (channel.rows[intent]) {
        p = *channel.rows[intent];
      } else {
        const double accuracy = *channel.accuracy;
        p[own] = accuracy;
        double rest = 1 - accuracy;
        const bool missing = channel.miss && own != channel.none;
        if (missing) {
          p[channel.none] = *channel.miss;
          rest -= *channel.miss;
        }
        std::size_t others = values - 1 - (missing ? 1 : 0);
        for (std::size_t v = 0; v < values; ++v)
          if (v != own && !(missing && v == channel.none)) p[v] += rest / static_cast<double>(others);
        if (others == 0) p[channel.none] += rest;
      }
      const std::size_t bins = std::max<std::size_t>(1, channel.channel.bins.size());
      std::vector<double> next;
      next.reserve(joint.size() * values * bins);
      for (double before : joint)
        for (std::size_t v = 0; v < values; ++v)
          for (std::size_t b = 0; b < bins; ++b) {
            double bin = channel.channel.bins.empty() ? 1.0 : (v == own ? channel.right[b] : channel.wrong[b]);
            next.push_back(before * p[v] * bin);
          }
      joint = std::move(next);
    }
    return joint;
  }

  std::vector<std::string> interpretation_names() const {
    std::vector<std::string> names{""};
    for (const ChannelSpec& channel : channels_) {
      std::vector<std::string> next;
      for (const std::string& before : names)
        for (const std::string& value : channel.channel.values) {
          std::string name = fmt::format("{}{}{}={}", before, before.empty() ? "" : ",", channel.channel.name, value);
          if (channel.channel.bins.empty()) next.push_back(name);
          for (const Channel::Bin& bin : channel.channel.bins)
            next.push_back(fmt::format("{},{}={}", name, channel.channel.confidence, bin.name));
        }
      names = std::move(next);
    }
    return names;
  }

  void check_observation_count() const {
    std::uint64_t count = 1;
    std::string factors;
    bool overflow = false;
    auto factor = [&](const std::string& name, std::size_t size) {
      if (count > std::numeric_limits<std::uint64_t>::max() / size) overflow = true;
      count *= size;
      factors += fmt::format("{}{} {}", factors.empty() ? "" : " x ", name, size);
    };
    for (const ChannelSpec& channel : channels_) {
      factor(channel.channel.name, channel.channel.values.size());
      if (!channel.channel.bins.empty()) factor(channel.channel.confidence, channel.channel.bins.size());
    }
    if (overflow || count + 3 > options_.observation_limit)
      throw core::InputError(channels_.front().channel.source,
                             fmt::format("the channels make {} observations ({} + 3), more than the limit of {}; use "
                                         "fewer values or bins",
                                         overflow ? std::string("too many") : std::to_string(count + 3), factors,
                                         options_.observation_limit));
  }

  Model compile() {
    check_observation_count();
    Model model;
    pomdp::Model& pomdp = model.pomdp;
    pomdp.source = {file_, 0, 0};
    pomdp.discount = discount_;
    pomdp.discount_location = discount_where_;
    for (const IntentSpec& spec : intents_) model.intents.push_back(spec.intent);
    for (const NodeSpec& node : nodes_) model.nodes.push_back(node.name);
    model.start = start_;
    for (const ChannelSpec& channel : channels_) model.channels.push_back(channel.channel);

    // States: the reachable (node, intent) pairs. Every node is reachable (check_graph) and edges do not depend
    // on the intent, so these are the non-final nodes times the intents that can be drawn.
    std::vector<std::vector<std::optional<std::size_t>>> state_of(
        nodes_.size(), std::vector<std::optional<std::size_t>>(intents_.size()));
    for (std::size_t n = 0; n < nodes_.size(); ++n) {
      if (nodes_[n].final) continue;
      for (std::size_t i = 0; i < intents_.size(); ++i) {
        if (intents_[i].intent.prior <= 0) continue;
        state_of[n][i] = pomdp.states.size();
        pomdp.states.push_back(fmt::format("{}/{}", nodes_[n].name, intents_[i].intent.name));
        model.state_node.push_back(n);
        model.state_intent.push_back(i);
      }
    }
    const std::size_t start = static_cast<std::size_t>(
        std::find_if(nodes_.begin(), nodes_.end(), [&](const NodeSpec& node) { return node.name == start_; }) -
        nodes_.begin());
    const std::size_t S = pomdp.states.size();
    pomdp.start = pomdp::Vector::Zero(static_cast<Eigen::Index>(S));
    for (std::size_t i = 0; i < intents_.size(); ++i)
      if (state_of[start][i]) pomdp.start[static_cast<Eigen::Index>(*state_of[start][i])] = intents_[i].intent.prior;

    // Actions, in kind order, and where each leaves each node.
    std::vector<std::vector<std::optional<Edge>>> leaves;
    auto add_action = [&](Move move, const Location& where) {
      for (std::size_t a = 0; a < model.moves.size(); ++a)
        if (model.moves[a].name == move.name) {
          if (model.moves[a].kind != move.kind)
            throw core::InputError(where, fmt::format("'{}' names both an {} and a {} move", move.name,
                                                      kind_name(model.moves[a].kind), kind_name(move.kind)));
          return a;
        }
      model.moves.push_back(std::move(move));
      leaves.emplace_back(nodes_.size());
      return model.moves.size() - 1;
    };
    std::vector<std::vector<std::size_t>> actions_of_move(moves_.size());
    for (MoveKind kind : {MoveKind::Ask, MoveKind::Confirm, MoveKind::Execute, MoveKind::Wait}) {
      const bool per_intent = kind == MoveKind::Confirm || kind == MoveKind::Execute;
      for (std::size_t i = 0; i < (per_intent ? intents_.size() : 1); ++i)
        for (std::size_t m = 0; m < moves_.size(); ++m) {
          const MoveSpec& spec = moves_[m];
          if (spec.kind != kind) continue;
          if (!per_intent) {
            actions_of_move[m].push_back(add_action({kind, spec.name, std::nullopt, std::nullopt}, spec.where));
          } else if (std::find(spec.intents.begin(), spec.intents.end(), i) != spec.intents.end()) {
            Move move{kind, fmt::format("{}/{}", kind_name(kind), intents_[i].intent.name), i, std::nullopt};
            if (kind == MoveKind::Execute) move.task = intents_[i].intent.task;
            actions_of_move[m].push_back(add_action(std::move(move), spec.where));
          }
        }
    }
    for (std::size_t m = 0; m < moves_.size(); ++m)
      for (std::size_t a : actions_of_move[m])
        for (std::size_t e = 0; e < moves_[m].edges.size(); ++e) {
          auto [from, to] = moves_[m].edges[e];
          std::optional<Edge>& edge = leaves[a][from];
          if (edge) {
            core::Diagnostic diagnostic{
                moves_[m].edge_where[e],
                fmt::format("'{}' already leaves node '{}'", model.moves[a].name, nodes_[from].name),
                {{edge->where, "the first edge is here"}}};
            throw core::InputError(std::move(diagnostic));
          }
          edge = Edge{m, to, moves_[m].edge_where[e]};
        }
    for (const Move& move : model.moves) pomdp.actions.push_back(move.name);

    // Observations: the channels' product, the replies to a confirm, and the silence after an execute.
    pomdp.observations = interpretation_names();
    const std::size_t heard = pomdp.observations.size();
    pomdp.observations.push_back("reply=yes");
    pomdp.observations.push_back("reply=no");
    pomdp.observations.push_back("none");
    const std::size_t O = pomdp.observations.size();
    std::vector<std::vector<double>> interpretations;
    for (std::size_t i = 0; i < intents_.size(); ++i) interpretations.push_back(interpretation(i));

    const std::size_t A = model.moves.size();
    pomdp.reward = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(S), static_cast<Eigen::Index>(A));
    for (std::size_t a = 0; a < A; ++a) {
      const Move& move = model.moves[a];
      std::vector<Eigen::Triplet<double>> t, o;
      for (std::size_t s = 0; s < S; ++s) {
        const std::size_t node = model.state_node[s], intent = model.state_intent[s];
        const std::optional<Edge>& edge = leaves[a][node];
        double reward = rewards_.unavailable;
        if (!edge) {
          t.emplace_back(static_cast<int>(s), static_cast<int>(s), 1.0);
        } else {
          const MoveSpec& spec = moves_[edge->move];
          if (nodes_[edge->to].final) {
            for (std::size_t i = 0; i < intents_.size(); ++i)
              if (state_of[start][i])
                t.emplace_back(static_cast<int>(s), static_cast<int>(*state_of[start][i]), intents_[i].intent.prior);
          } else {
            t.emplace_back(static_cast<int>(s), static_cast<int>(*state_of[edge->to][intent]), 1.0);
          }
          switch (move.kind) {
            case MoveKind::Ask: reward = spec.reward.value_or(rewards_.ask); break;
            case MoveKind::Confirm: reward = spec.reward.value_or(rewards_.confirm); break;
            case MoveKind::Wait:
              // Under an idle intent (nothing asked) waiting is the right move.
              reward = intents_[intent].intent.task ? spec.reward.value_or(rewards_.wait) : 0.0;
              break;
            case MoveKind::Execute:
              reward =
                  *move.intent == intent ? spec.right.value_or(rewards_.right) : spec.wrong.value_or(rewards_.wrong);
              break;
          }
        }
        pomdp.reward(static_cast<Eigen::Index>(s), static_cast<Eigen::Index>(a)) = reward;
        // O(o | s', a): s here is the next state.
        switch (move.kind) {
          case MoveKind::Ask:
          case MoveKind::Wait:
            for (std::size_t k = 0; k < heard; ++k)
              if (interpretations[intent][k] > 0)
                o.emplace_back(static_cast<int>(s), static_cast<int>(k), interpretations[intent][k]);
            break;
          case MoveKind::Confirm: {
            double yes = *move.intent == intent ? yes_if_right_ : yes_if_wrong_;
            if (yes > 0) o.emplace_back(static_cast<int>(s), static_cast<int>(heard), yes);
            if (yes < 1) o.emplace_back(static_cast<int>(s), static_cast<int>(heard + 1), 1 - yes);
            break;
          }
          case MoveKind::Execute: o.emplace_back(static_cast<int>(s), static_cast<int>(heard + 2), 1.0); break;
        }
      }
      pomdp::SparseMatrix transition(static_cast<Eigen::Index>(S), static_cast<Eigen::Index>(S));
      transition.setFromTriplets(t.begin(), t.end());
      pomdp.transition.push_back(std::move(transition));
      pomdp::SparseMatrix observation(static_cast<Eigen::Index>(S), static_cast<Eigen::Index>(O));
      observation.setFromTriplets(o.begin(), o.end());
      pomdp.observation.push_back(std::move(observation));
    }
    // The file's sums were renormalised (check_sum), so the compiled rows sum to 1 up to rounding: validate's
    // warnings about renormalising them are noise here, and the located warnings are check_sum's.
    std::vector<core::Diagnostic> rounding_warnings;
    pomdp::validate(pomdp, rounding_warnings);
    model.warnings = std::move(warnings_);
    return model;
  }

  const TomlTable top_;
  const std::string& file_;
  const Options& options_;
  double discount_ = 0;
  Location discount_where_;
  std::string start_;
  Location start_where_;
  Rewards rewards_;
  double yes_if_right_ = 1, yes_if_wrong_ = 0;
  std::vector<core::Diagnostic> warnings_;
  bool has_reply_ = false;
  std::vector<IntentSpec> intents_;
  std::vector<ChannelSpec> channels_;
  std::vector<Item> factors_;
  std::vector<Item> flows_;
  std::vector<NodeSpec> nodes_;
  std::vector<MoveSpec> moves_;
};

}  // namespace

std::size_t Channel::bin_of(double level) const {
  for (std::size_t b = 0; b < bins.size(); ++b)
    if (level >= bins[b].min) return b;
  return bins.size() - 1;
}

std::optional<std::size_t> Model::observation(std::span<const Percept> percepts) const {
  std::vector<std::optional<std::pair<std::size_t, std::size_t>>> heard(channels.size());
  for (const Percept& percept : percepts) {
    auto channel =
        std::find_if(channels.begin(), channels.end(), [&](const Channel& c) { return c.name == percept.channel; });
    if (channel == channels.end()) return std::nullopt;
    const std::size_t c = static_cast<std::size_t>(channel - channels.begin());
    if (heard[c]) return std::nullopt;
    auto value = std::find(channel->values.begin(), channel->values.end(), percept.value);
    if (value == channel->values.end()) return std::nullopt;
    heard[c] = {static_cast<std::size_t>(value - channel->values.begin()),
                channel->bins.empty() ? 0 : channel->bin_of(percept.confidence)};
  }
  std::size_t index = 0;
  for (std::size_t c = 0; c < channels.size(); ++c) {
    const Channel& channel = channels[c];
    const std::size_t bins = std::max<std::size_t>(1, channel.bins.size());
    std::pair<std::size_t, std::size_t> digit;
    if (heard[c]) {
      digit = *heard[c];
    } else {
      auto none = std::find(channel.values.begin(), channel.values.end(), channel.none);
      digit = {static_cast<std::size_t>(none - channel.values.begin()), channel.bins.empty() ? 0 : channel.bin_of(1.0)};
    }
    index = (index * channel.values.size() + digit.first) * bins + digit.second;
  }
  return index;
}

std::size_t Model::reply_observation(bool yes) const { return pomdp.observation_count() - (yes ? 3 : 2); }

std::size_t Model::none_observation() const { return pomdp.observation_count() - 1; }

std::optional<std::size_t> Model::action(std::string_view name) const {
  for (std::size_t a = 0; a < moves.size(); ++a)
    if (moves[a].name == name) return a;
  return std::nullopt;
}

std::optional<std::size_t> Model::state(std::string_view node, std::string_view intent) const {
  for (std::size_t s = 0; s < state_node.size(); ++s)
    if (nodes[state_node[s]] == node && intents[state_intent[s]].name == intent) return s;
  return std::nullopt;
}

Model read_dialogue(std::string_view text, const std::string& file, const Options& options) {
  const core::TomlDocument document(text, file);
  return Reader(document, options).read();
}

Model read_dialogue_file(const std::string& path, const Options& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::InputError(Location{path, 0, 0}, "cannot open the dialogue file");
  std::ostringstream text;
  text << in.rdbuf();
  return read_dialogue(text.str(), path, options);
}

}  // namespace saphari::dialogue
