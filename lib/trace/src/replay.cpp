#include "saphari/trace/replay.hpp"

#include <fmt/format.h>

#include <map>
#include <optional>
#include <set>
#include <variant>

#include "saphari/behaviour/table.hpp"
#include "saphari/trace/reader.hpp"
#include "saphari/trace/writer.hpp"

namespace saphari::trace {
namespace {

using behaviour::BehaviourKind;
using behaviour::Role;

// The arguments of a behaviour instance as written (`take(robot1,'glue-bottle',table)`), quotes removed.
std::pair<std::string, std::vector<std::string>> split_term(const std::string& text) {
  const std::size_t open = text.find('(');
  if (open == std::string::npos || text.back() != ')') return {text, {}};
  std::vector<std::string> args;
  std::string current;
  bool quoted = false;
  for (std::size_t i = open + 1; i + 1 < text.size(); ++i) {
    const char c = text[i];
    if (c == '\'') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      args.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  args.push_back(current);
  return {text.substr(0, open), args};
}

std::string unquote(const std::string& name) {
  return name.size() >= 2 && name.front() == '\'' && name.back() == '\'' ? name.substr(1, name.size() - 2) : name;
}

std::string quote(const std::string& name) {
  bool plain = !name.empty() && name[0] >= 'a' && name[0] <= 'z';
  for (char c : name) plain = plain && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
  return plain ? name : "'" + name + "'";
}

// The part of the world a recorded variable speaks of: while an action on that part runs, the world may already
// show its effect (or not yet), so the variable is compared only once no action on it is under way.
struct Subject {
  enum Kind { Object, Slot, RobotPlace } kind;
  std::string name;  // the object, the slot; empty for the robot's place
  auto operator<=>(const Subject&) const = default;
};

// A variable the replay predicts: `O.A` / `hand.O` (A holds O), `S.cleaned|pasted|installed`, `R.at(L)`.
struct Fact {
  Subject subject;
  std::string detail;  // the holder, the slot's flag, the location
};

// A completed robot behaviour read through the behaviour table: its kind and the things its arguments name.
struct RobotAct {
  BehaviourKind kind = BehaviourKind::Wait;
  std::string object, slot, location, human;
};

// A go or a look that is done leaves the robot at its location.
bool has_destination(const RobotAct& act) {
  return (act.kind == BehaviourKind::Go || act.kind == BehaviourKind::Look) && !act.location.empty();
}

// The behaviours that can drive the robot: all but waiting, receiving (the giver comes) and the avoid reflex.
bool may_drive(BehaviourKind kind) {
  return kind != BehaviourKind::Wait && kind != BehaviourKind::Receive && kind != BehaviourKind::Avoid;
}

class Replayer {
 public:
  Replayer(std::string file, std::size_t max_errors) : file_(std::move(file)), max_errors_(max_errors) {}

  void header(const Header& header) {
    for (const Parameter& p : header.parameters)
      if (p.name == "tick") lag_ = p.value * 1.5;
  }

  void accept(const Event& event, std::uint32_t line) {
    line_ = line;
    std::visit([&](const auto& e) { on(e); }, event);
  }

  ReplayReport take() { return std::move(report_); }

 private:
  struct Recorded {
    bool value = false;
    std::uint32_t line = 0;
    bool reported = false;
  };

  struct Mismatch {
    double since = 0;
    std::uint32_t action_line = 0;
  };

  void on(const TrialBegin&) {
    ++report_.trials;
    objects_.clear();
    agents_.clear();
    slots_.clear();
    locations_.clear();
    robot_.clear();
    holder_.clear();
    flags_.clear();
    robot_at_.reset();
    recorded_.clear();
    mismatches_.clear();
    last_action_line_.clear();
    running_.clear();
    human_doing_.clear();
    started_ = false;
  }

  void on(const Placement& e) {
    if (e.kind == "object") objects_.insert(e.name);
    if (e.kind == "robot") robot_ = e.name, agents_.insert(e.name);
    if (e.kind == "human") agents_.insert(e.name);
    if (e.kind == "location") locations_.insert(e.name);
  }

  void on(const WmvChange& e) {
    advance(e.t);
    if (!started_) learn_slot(e.name);
    const std::optional<Fact> fact = read_fact(e.name);
    if (!fact) return;
    recorded_[e.name] = {e.value != 0, line_, false};
    // The first values are the world as placed: the state starts from them.
    if (!started_) {
      adopt(*fact, e.value != 0);
      return;
    }
    if (fact->subject.kind == Subject::RobotPlace && !robot_at_ && running_[fact->subject] == 0) {
      adopt(*fact, e.value != 0);
      return;
    }
    ++report_.checked;
    compare(e.name, e.t);
  }

  void on(const Dispatch& e) {
    advance(e.t);
    if (const std::optional<RobotAct> act = read_robot_act(e.behaviour)) {
      for (const Subject& s : subjects_of(*act)) begin(s);
    }
  }

  void on(const Completion& e) {
    advance(e.t);
    const std::optional<RobotAct> act = read_robot_act(e.behaviour);
    if (!act) return;
    if (e.outcome == "done") apply_robot(*act);
    if (may_drive(act->kind) && !(e.outcome == "done" && has_destination(*act))) {
      // Where a search, an approach or an interrupted drive left the robot is the world's say: the replay learns
      // the next place recorded, and checks from there on that it stays until the robot drives again.
      robot_at_.reset();
    }
    for (const Subject& s : subjects_of(*act)) end(s, e.t);
  }

  void on(const WorldEvent& e) {
    advance(e.t);
    static const std::set<std::string> starts{"idle", "leave",   "move",  "take", "place",
                                              "give", "receive", "clean", "glue", "attach"};
    static const std::set<std::string> ends{"took", "received", "gave", "placed", "worked", "blocked", "left"};
    if (starts.count(e.what)) {
      // A human does one thing at a time: a new script entry ends the last one, even one that came to nothing.
      finish_human(e.agent, e.t);
      HumanDoing& doing = human_doing_[e.agent];
      doing.what = e.what;
      for (const std::string& a : e.arguments) {
        if (objects_.count(a)) doing.subjects.push_back({Subject::Object, a});
        if (slots_.count(a)) doing.subjects.push_back({Subject::Slot, a});
      }
      for (const Subject& s : doing.subjects) begin(s);
      return;
    }
    if (!ends.count(e.what)) return;
    apply_human(e);
    finish_human(e.agent, e.t);
  }

  void on(const TrialEnd& e) {
    advance(e.t + 2 * lag_);
    mismatches_.clear();
  }

  template <class E>
  void on(const E& e) {
    if constexpr (requires { e.t; }) advance(e.t);
  }

  // ---- the state and its changes ----

  // The names with `.cleaned` at the start are the slots (the world writes the three flags of each).
  void learn_slot(const std::string& name) {
    static const std::string suffix = ".cleaned";
    if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
      slots_.insert(unquote(name.substr(0, name.size() - suffix.size())));
    }
  }

  void adopt(const Fact& fact, bool value) {
    switch (fact.subject.kind) {
      case Subject::Object:
        if (value) holder_[fact.subject.name] = fact.detail;
        break;
      case Subject::Slot: flags_[fact.subject.name][fact.detail] = value; break;
      case Subject::RobotPlace:
        if (value && !robot_at_) robot_at_ = fact.detail;
        break;
    }
  }

  void apply_robot(const RobotAct& act) {
    switch (act.kind) {
      case BehaviourKind::Pick:
      case BehaviourKind::Receive: hold(act.object, robot_); break;
      case BehaviourKind::Place: hold(act.object, ""); break;
      case BehaviourKind::Give:
      case BehaviourKind::Handover:
        if (!act.human.empty()) hold(act.object, act.human);
        break;
      case BehaviourKind::Clean: flag(act.slot, "cleaned"); break;
      case BehaviourKind::Glue: flag(act.slot, "pasted"); break;
      case BehaviourKind::Attach:
        flag(act.slot, "installed");
        if (!act.object.empty()) hold(act.object, "");
        break;
      case BehaviourKind::Go:
      case BehaviourKind::Look:
        if (!act.location.empty()) {
          ++report_.actions;
          robot_at_ = act.location;
          last_action_line_[{Subject::RobotPlace, ""}] = line_;
        }
        break;
      default: break;
    }
  }

  void apply_human(const WorldEvent& e) {
    if (e.arguments.empty()) return;
    const std::string& first = e.arguments.front();
    if (e.what == "took" || e.what == "received") hold(first, e.agent);
    if (e.what == "gave") hold(first, robot_);
    if (e.what == "placed") hold(first, "");
    if (e.what != "worked") return;
    const std::string& what = human_doing_[e.agent].what;
    const std::string& slot = e.arguments.back();
    if (what == "clean") flag(slot, "cleaned");
    if (what == "glue") flag(slot, "pasted");
    if (what == "attach") {
      flag(slot, "installed");
      if (e.arguments.size() == 2) hold(first, "");
    }
  }

  void hold(const std::string& object, const std::string& holder) {
    if (!objects_.count(object)) return;
    ++report_.actions;
    holder_[object] = holder;
    last_action_line_[{Subject::Object, object}] = line_;
  }

  void flag(const std::string& slot, const std::string& which) {
    if (slot.empty()) return;
    ++report_.actions;
    slots_.insert(slot);
    flags_[slot][which] = true;
    last_action_line_[{Subject::Slot, slot}] = line_;
  }

  // ---- actions under way ----

  void begin(const Subject& subject) {
    ++running_[subject];
    for (auto it = mismatches_.begin(); it != mismatches_.end();) {
      const std::optional<Fact> fact = read_fact(it->first);
      it = fact && fact->subject == subject ? mismatches_.erase(it) : std::next(it);
    }
  }

  void end(const Subject& subject, double t) {
    int& count = running_[subject];
    if (count > 0) --count;
    for (const auto& [name, value] : recorded_) {
      const std::optional<Fact> fact = read_fact(name);
      if (fact && fact->subject == subject) compare(name, t);
    }
  }

  void finish_human(const std::string& human, double t) {
    auto it = human_doing_.find(human);
    if (it == human_doing_.end()) return;
    const std::vector<Subject> subjects = std::move(it->second.subjects);
    it->second.subjects.clear();
    for (const Subject& s : subjects) end(s, t);
  }

  std::vector<Subject> subjects_of(const RobotAct& act) const {
    std::vector<Subject> subjects;
    if (!act.object.empty()) subjects.push_back({Subject::Object, act.object});
    if (!act.slot.empty()) subjects.push_back({Subject::Slot, act.slot});
    if (may_drive(act.kind)) subjects.push_back({Subject::RobotPlace, ""});
    return subjects;
  }

  // ---- comparing ----

  // Time moved on to t: the state is started, and any disagreement older than one cycle is an error.
  void advance(double t) {
    if (t > 0) started_ = true;
    for (auto it = mismatches_.begin(); it != mismatches_.end();) {
      if (t - it->second.since > lag_ + 1e-9) {
        Recorded& recorded = recorded_[it->first];
        recorded.reported = true;  // one error per recorded value, however many actions touch it later
        error(recorded.line,
              fmt::format("the trace records {} = {}, but replaying its actions {}", it->first, recorded.value ? 1 : 0,
                          describe(*read_fact(it->first))),
              it->second.action_line);
        it = mismatches_.erase(it);
      } else {
        ++it;
      }
    }
  }

  void compare(const std::string& name, double t) {
    auto recorded = recorded_.find(name);
    if (recorded == recorded_.end() || recorded->second.reported) return;
    const std::optional<Fact> fact = read_fact(name);
    if (!fact || running_[fact->subject] > 0) return;
    const std::optional<bool> expected = predicted(*fact);
    if (!expected || recorded->second.value == *expected) {
      mismatches_.erase(name);
    } else if (!mismatches_.count(name)) {
      const auto action = last_action_line_.find(fact->subject);
      mismatches_[name] = {t, action == last_action_line_.end() ? 0u : action->second};
    }
  }

  // What the replayed state says of the fact; nothing when it does not know (the robot's place after a search,
  // another location than the one it is at, which may overlap it).
  std::optional<bool> predicted(const Fact& fact) const {
    switch (fact.subject.kind) {
      case Subject::Object: {
        auto it = holder_.find(fact.subject.name);
        return it != holder_.end() && it->second == fact.detail;
      }
      case Subject::Slot: {
        auto slot = flags_.find(fact.subject.name);
        if (slot == flags_.end()) return std::nullopt;
        auto it = slot->second.find(fact.detail);
        return it == slot->second.end() ? std::nullopt : std::optional<bool>(it->second);
      }
      case Subject::RobotPlace:
        if (robot_at_ && *robot_at_ == fact.detail) return true;
        return std::nullopt;
    }
    return std::nullopt;
  }

  std::string describe(const Fact& fact) const {
    switch (fact.subject.kind) {
      case Subject::Object: {
        auto it = holder_.find(fact.subject.name);
        const std::string who = it == holder_.end() || it->second.empty() ? "nobody" : it->second;
        return fmt::format("{} holds {}", who, fact.subject.name);
      }
      case Subject::Slot:
        return fmt::format("{} is {}{}", fact.subject.name, *predicted(fact) ? "" : "not ", fact.detail);
      case Subject::RobotPlace: return fmt::format("{} is at {}", robot_, *robot_at_);
    }
    return {};
  }

  // ---- reading names ----

  // A fact set field by field: returned as a braced temporary (`Fact{{kind, name}, detail}`) into the optional,
  // GCC 12.2 at -O3 warns that destroying the temporary's name may read it uninitialised (-Wmaybe-uninitialized
  // inside std::string, a false positive).
  static Fact fact(Subject::Kind kind, std::string name, std::string detail) {
    Fact made;
    made.subject.kind = kind;
    made.subject.name = std::move(name);
    made.detail = std::move(detail);
    return made;
  }

  std::optional<Fact> read_fact(const std::string& name) const {
    if (name.rfind("hand.", 0) == 0) {
      const std::string object = unquote(name.substr(5));
      if (objects_.count(object)) return fact(Subject::Object, object, robot_);
      return std::nullopt;
    }
    const std::string at_prefix = quote(robot_) + ".at(";
    if (!robot_.empty() && name.rfind(at_prefix, 0) == 0 && name.back() == ')') {
      const std::string location = unquote(name.substr(at_prefix.size(), name.size() - at_prefix.size() - 1));
      if (locations_.count(location)) return fact(Subject::RobotPlace, "", location);
      return std::nullopt;
    }
    const std::size_t dot = name.rfind('.');
    if (dot == std::string::npos) return std::nullopt;
    const std::string owner = unquote(name.substr(0, dot));
    const std::string what = unquote(name.substr(dot + 1));
    if (objects_.count(owner) && agents_.count(what)) return fact(Subject::Object, owner, what);
    if (slots_.count(owner) && (what == "cleaned" || what == "pasted" || what == "installed")) {
      return fact(Subject::Slot, owner, what);
    }
    return std::nullopt;
  }

  // The robot's behaviour instance read by the behaviour table; nothing for a name the table lacks.
  std::optional<RobotAct> read_robot_act(const std::string& text) const {
    auto [name, args] = split_term(text);
    const behaviour::BehaviourSpec* spec = behaviour::find_behaviour(name, args.size());
    if (!spec) return std::nullopt;
    RobotAct act{spec->kind, {}, {}, {}, {}};
    std::vector<std::string> agents;
    for (std::size_t i = 0; i < args.size(); ++i) {
      const std::string arg = unquote(args[i]);
      switch (spec->parameters[i]) {
        case Role::Object: act.object = arg; break;
        case Role::Slot: act.slot = arg; break;
        case Role::Location: act.location = arg; break;
        case Role::Human: act.human = arg; break;
        case Role::Agent: agents.push_back(arg); break;
        default: break;
      }
    }
    // A handover names giver and receiver: the object goes to the receiver (the last agent).
    if (act.kind == BehaviourKind::Handover && agents.size() == 2) act.human = agents[1];
    return act;
  }

  void error(std::uint32_t line, std::string message, std::uint32_t action_line) {
    if (report_.errors.size() >= max_errors_) return;
    core::Diagnostic d;  // set field by field, as fact() is, for the same warning
    d.location = {file_, line, 1};
    d.message = std::move(message);
    if (action_line != 0) {
      d.notes.emplace_back();
      d.notes.back().location = {file_, action_line, 1};
      d.notes.back().message = "the last action that changed it";
    }
    report_.errors.push_back(std::move(d));
  }

  struct HumanDoing {
    std::string what;               // the script entry under way: take, clean, ...
    std::vector<Subject> subjects;  // what it acts on
  };

  std::string file_;
  std::size_t max_errors_;
  ReplayReport report_;
  std::uint32_t line_ = 0;
  double lag_ = 0.015;
  bool started_ = false;
  std::set<std::string> objects_, agents_, slots_, locations_;
  std::string robot_;
  std::map<std::string, std::string> holder_;                 // object -> agent ("" nobody)
  std::map<std::string, std::map<std::string, bool>> flags_;  // slot -> flag -> value
  std::optional<std::string> robot_at_;                       // where the robot is, when known
  std::map<std::string, Recorded> recorded_;                  // fact -> its last recorded value
  std::map<std::string, Mismatch> mismatches_;                // fact -> since when it disagrees
  std::map<Subject, std::uint32_t> last_action_line_;         // line of the last action that changed it
  std::map<Subject, int> running_;                            // actions on it under way
  std::map<std::string, HumanDoing> human_doing_;             // human -> the script entry under way
};

}  // namespace

ReplayReport replay_file(const std::string& path, std::size_t max_errors) {
  Replayer replayer(input_name(path), max_errors);
  TraceReader reader(path);
  replayer.header(reader.header());
  while (std::optional<Event> event = reader.next()) replayer.accept(*event, reader.line());
  return replayer.take();
}

}  // namespace saphari::trace
