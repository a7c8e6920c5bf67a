#include "saphari/hatp/world_export.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "saphari/core/file_header.hpp"
#include "saphari/vocabulary/vocabulary.hpp"

namespace saphari::hatp {
namespace {

using htn::ObjectId;

// The grid the places are laid on: far enough apart that what lies at one place is beyond the robot's reach and
// `near` distance (0.6 m each, world::AssessmentSettings) from the next and that the robot (radius 0.25 m) passes
// between two things, near enough to keep walks short; with a margin so that nothing lies on the map's edge.
constexpr double grid_spacing = 2.0;  // m
constexpr double grid_margin = 1.0;   // m

// Comments are wrapped within the repository's 120 columns.
constexpr std::size_t comment_width = 118;

// The first predicate that the vocabulary spells by `rule` (at/2, holding/2), if the domain declares one.
std::optional<htn::PredicateId> predicate_of_rule(const htn::Domain& domain, vocabulary::Rule rule) {
  for (htn::PredicateId p = 0; p < domain.predicates.size(); ++p) {
    const htn::Predicate& predicate = domain.predicates[p];
    if (vocabulary::rule_of(predicate.name, predicate.parameter_types.size()) == rule) return p;
  }
  return std::nullopt;
}

bool contains(const std::vector<ObjectId>& objects, ObjectId o) {
  return std::find(objects.begin(), objects.end(), o) != objects.end();
}

// A TOML basic string: quotes and backslashes escaped, control characters as \uXXXX; UTF-8 passes through.
std::string toml_string(std::string_view text) {
  std::string quoted = "\"";
  for (char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      quoted += '\\';
      quoted += c;
    } else if (byte < 0x20 || byte == 0x7f) {
      quoted += fmt::format("\\u{:04X}", byte);
    } else {
      quoted += c;
    }
  }
  return quoted + "\"";
}

std::string toml_strings(const std::vector<std::string>& texts) {
  std::vector<std::string> quoted;
  for (const std::string& text : texts) quoted.push_back(toml_string(text));
  return fmt::format("[{}]", fmt::join(quoted, ", "));
}

// Writes `text` as `#` comment lines no wider than comment_width, broken at spaces. Each line is written as it
// fills rather than kept in a string that is reset, which GCC 12 mistakes for an overlapping copy (-Wrestrict).
void comment(std::ostream& out, std::string_view text) {
  out << '#';
  std::size_t width = 1;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find(' ', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view word = text.substr(start, end - start);
    if (width > 1 && width + 1 + word.size() > comment_width) {
      out << "\n#";
      width = 1;
    }
    out << ' ' << word;
    width += 1 + word.size();
    start = end + 1;
  }
  out << '\n';
}

std::string base_name(const std::string& path) { return std::filesystem::path(path).filename().string(); }

// "kitchen (domain.hddl)", or the name alone when the text was not read from a file.
std::string source_name(const std::string& name, const std::string& file) {
  const std::string base = base_name(file);
  return base.empty() || base == "-" ? name : fmt::format("{} ({})", name, base);
}

std::string step_text(const plan::Action& step) {
  return step.arguments.empty() ? step.name : fmt::format("{} {}", step.name, fmt::join(step.arguments, " "));
}

// A name that a `when` condition can spell: the condition syntax gives `.`, `(`, `)` and `,` a meaning.
bool spellable(const std::string& name) { return name.find_first_of(".(),") == std::string::npos; }

class WorldWriter {
 public:
  WorldWriter(std::ostream& out, const htn::Domain& domain, const htn::Problem& problem, const plan::Plan* plan,
              const WorldOptions& options)
      : out_(out),
        domain_(domain),
        problem_(problem),
        plan_(plan),
        options_(options),
        things_(world_things(domain, problem)) {
    lay_out();
  }

  void write() {
    header();
    map();
    locations();
    objects();
    robot();
    humans();
    script();
  }

 private:
  struct Point {
    double x = 0;
    double y = 0;
  };

  const std::string& name(ObjectId o) const { return problem_.objects[o].name; }

  // Every location, and every agent that :init puts nowhere, gets a cell of the grid, in that order: as square
  // as the count allows, filled row by row from the lower left.
  void lay_out() {
    std::vector<ObjectId> cells = things_.locations;
    for (const WorldThings::Placed& agent : things_.agents) {
      if (agent.location == htn::none) cells.push_back(agent.object);
    }
    if (things_.agents.empty()) {
      robot_name_ = placeholder_robot_name();
      cells.push_back(htn::none);  // the placeholder robot's cell
    }
    columns_ = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(cells.size()))));
    rows_ = (cells.size() + columns_ - 1) / columns_;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      Point p{grid_margin + grid_spacing * static_cast<double>(i % columns_),
              grid_margin + grid_spacing * static_cast<double>(i / columns_)};
      if (cells[i] == htn::none) {
        placeholder_position_ = p;
      } else {
        cell_[cells[i]] = p;
      }
    }
  }

  // "robot", or "robot-2", ... when the problem names an object so: the robot's name must be its own.
  std::string placeholder_robot_name() const {
    std::string candidate = "robot";
    for (int n = 2; problem_.find_object(candidate); ++n) candidate = fmt::format("robot-{}", n);
    return candidate;
  }

  Point position_of(const WorldThings::Placed& placed) const {
    if (placed.location != htn::none) return cell_.at(placed.location);
    if (placed.holder != htn::none) {
      for (const WorldThings::Placed& agent : things_.agents) {
        if (agent.object == placed.holder) return position_of(agent);
      }
    }
    return cell_.at(placed.object);
  }

  void point(Point p) { out_ << fmt::format("x = {:.1f}\ny = {:.1f}\n", p.x, p.y); }

  void header() {
    out_ << core::header_line({std::string(world_format), world_format_version, "hatp-plan",
                               std::string(core::saphari_version()), options_.seed},
                              "#")
         << "\n#\n";
    comment(out_, fmt::format("The world of problem {} of domain {}, generated by hatp-plan --emit-world as the start "
                              "of a new scenario. It loads as it is: edit the places, the colours and the speeds, add "
                              "obstacles, and uncomment what the humans should do. wm-run runs it with the domain, "
                              "the problem, a plan and an LTM:",
                              source_name(problem_.name, problem_.file), source_name(domain_.name, domain_.file)));
    out_ << "#   hatp-plan DOMAIN PROBLEM -o P.plan\n"
            "#   hatp-plan DOMAIN PROBLEM --emit-ltm -o L.pl\n"
            "#   wm-run --ltm L.pl --domain DOMAIN --problem PROBLEM --plan P.plan --world THIS.toml\n";
    comment(out_, fmt::format("The locations lie on a grid, {:.0f} m apart, in the problem's order; an object or an "
                              "agent lies at the location where the problem's :init puts it.",
                              grid_spacing));
  }

  void map() {
    out_ << fmt::format("\n[map]\nwidth = {:.1f}\nheight = {:.1f}\n",
                        2 * grid_margin + grid_spacing * static_cast<double>(columns_ - 1),
                        2 * grid_margin + grid_spacing * static_cast<double>(rows_ - 1));
  }

  void locations() {
    if (things_.locations.empty()) {
      out_ << '\n';
      comment(out_, "The domain declares no location (no at/2, no type named location): no [[location]].");
    }
    for (ObjectId l : things_.locations) {
      out_ << fmt::format("\n[[location]]\nname = {}\n", toml_string(name(l)));
      point(cell_.at(l));
    }
  }

  void objects() {
    for (const WorldThings::Placed& object : things_.objects) {
      out_ << '\n';
      if (object.holder != htn::none) {
        comment(out_,
                fmt::format("{} holds {} at the start ({}): a world file cannot say that an object starts held, so "
                            "the world starts it lying at {}'s place.",
                            name(object.holder), name(object.object),
                            vocabulary::plain_text(
                                vocabulary::variable_of("holding", {name(object.holder), name(object.object)})),
                            name(object.holder)));
      }
      out_ << fmt::format("[[object]]\nname = {}\ncolour = \"grey\"  # a placeholder: the problem gives no colour\n",
                          toml_string(name(object.object)));
      if (object.location != htn::none) {
        out_ << fmt::format("location = {}\n", toml_string(name(object.location)));
      } else {
        point(position_of(object));
      }
    }
    if (!things_.left_out.empty()) {
      std::vector<std::string> names;
      for (ObjectId o : things_.left_out) names.push_back(name(o));
      out_ << '\n';
      comment(out_, fmt::format("Not in the world, as the problem's :init puts them at no location and no agent holds "
                                "them (slots, abstract items, numbers): {}. They stay facts of the problem, which "
                                "wm-run reads with the world.",
                                fmt::join(names, ", ")));
    }
  }

  void robot() {
    out_ << '\n';
    if (things_.agents.empty()) {
      comment(out_,
              "The domain has no agents: a placeholder robot, since a world needs one. wm-run given the domain and "
              "the problem wants every thing of the world to be an object of the problem: run it without them, or "
              "rename the robot after one.");
      out_ << fmt::format("[robot]\nname = {}\n", toml_string(robot_name_));
    } else {
      const WorldThings::Placed& robot = things_.agents.front();
      if (robot.location == htn::none)
        comment(out_, "The problem's :init puts the robot at no location: a cell of its own.");
      out_ << fmt::format("[robot]\nname = {}\n", toml_string(name(robot.object)));
    }
    out_ << "speed = 0.5  # m/s, a default to edit\n"
            "radius = 0.25  # m, a default to edit\n";
    point(things_.agents.empty() ? placeholder_position_ : position_of(things_.agents.front()));
  }

  void humans() {
    for (std::size_t i = 1; i < things_.agents.size(); ++i) {
      const WorldThings::Placed& human = things_.agents[i];
      out_ << '\n';
      if (human.location == htn::none) {
        comment(out_,
                fmt::format("The problem's :init puts {} at no location: a cell of its own.", name(human.object)));
      }
      out_ << fmt::format("[[human]]\nname = {}\n", toml_string(name(human.object)));
      point(position_of(human));
      out_ << "speed = 1.0  # m/s, a default to edit\n";
    }
  }

  void script() {
    out_ << '\n';
    const std::string no_plan = options_.no_plan.empty() ? std::string("no plan was found")
                                                         : fmt::format("no plan was found ({})", options_.no_plan);
    if (things_.agents.size() < 2) {
      comment(out_, plan_ != nullptr ? std::string("The problem has no humans: no [[script]].")
                                     : fmt::format("The problem has no humans: no [[script]]; {} either.", no_plan));
      return;
    }
    if (plan_ == nullptr) {
      comment(out_, fmt::format("No human script: {}. Plan the problem with hatp-plan (other options, larger limits) "
                                "and emit the world again, or write the [[script]] entries by hand.",
                                no_plan));
      return;
    }
    comment(out_,
            "The humans' script, from the plan: each human's steps in the order of its stream, as [[script]] entries "
            "to uncomment (remove the leading '# ') for the human to do them. They all start at time 0 and keep their "
            "order; an entry with `when` waits for what the other agents' steps it follows in the plan add and it "
            "needs.");
    for (std::size_t i = 0; i < plan_->actions.size(); ++i) step_index_[plan_->actions[i].id] = i;
    for (std::size_t i = 1; i < things_.agents.size(); ++i) human_script(name(things_.agents[i].object));
  }

  void human_script(const std::string& human) {
    std::vector<plan::StepId> steps;
    for (const plan::Stream& stream : plan_->streams) {
      if (stream.agent == human) steps = stream.actions;
    }
    out_ << "#\n";
    if (steps.empty()) {
      comment(out_, fmt::format("{} has no step in the plan.", human));
      return;
    }
    std::vector<std::string> moves;
    for (plan::StepId id : steps) {
      if (is_move(step_of(id))) moves.push_back(fmt::format("{}", id));
    }
    comment(out_,
            fmt::format("{}: {} step{}. {}", human, steps.size(), steps.size() == 1 ? "" : "s",
                        moves.empty() ? "None is a move."
                                      : fmt::format("Its moves (step{} {}): wm-run observes a human's move with its "
                                                    "next step, since a human walks to what it takes or works on; "
                                                    "their entries may stay commented.",
                                                    moves.size() == 1 ? "" : "s", fmt::join(moves, ", "))));
    for (plan::StepId id : steps) entry(human, step_of(id));
  }

  const plan::Action& step_of(plan::StepId id) const { return plan_->actions[step_index_.at(id)]; }

  const htn::Action* action_of(const plan::Action& step) const {
    for (const htn::Action& action : domain_.actions) {
      if (action.name == step.name && action.parameter_count == step.arguments.size()) return &action;
    }
    return nullptr;
  }

  // The ground atom of a lifted one, its variables bound to the step's arguments; none when it names a variable
  // that is no parameter (a quantified one) or a name that is no object.
  std::optional<htn::GroundAtom> ground(const htn::Atom& atom, const htn::Action& action,
                                        const plan::Action& step) const {
    htn::GroundAtom ground{atom.predicate, {}};
    for (const htn::Term& term : atom.arguments) {
      if (!term.is_variable()) {
        ground.arguments.push_back(term.index);
        continue;
      }
      if (term.index >= action.parameter_count) return std::nullopt;
      std::optional<ObjectId> o = problem_.find_object(step.arguments[term.index]);
      if (!o) return std::nullopt;
      ground.arguments.push_back(*o);
    }
    return ground;
  }

  // The atoms a step adds for sure: its unconditional, unquantified positive effects.
  std::vector<htn::GroundAtom> adds(const plan::Action& step) const {
    std::vector<htn::GroundAtom> atoms;
    const htn::Action* action = action_of(step);
    if (action == nullptr) return atoms;
    for (const htn::Effect& effect : action->effects) {
      if (effect.negative || !effect.bound.empty() || effect.condition.kind != htn::Formula::Kind::True) continue;
      if (std::optional<htn::GroundAtom> atom = ground(effect.atom, *action, step)) atoms.push_back(*atom);
    }
    return atoms;
  }

  // The atoms a step's precondition needs true, the conjunction's plain atoms (not those under a negation, a
  // disjunction or a quantifier, which need not hold each).
  void needs(const htn::Formula& formula, const htn::Action& action, const plan::Action& step,
             std::vector<htn::GroundAtom>& atoms) const {
    if (formula.kind == htn::Formula::Kind::And) {
      for (const htn::Formula& child : formula.children) needs(child, action, step, atoms);
    } else if (formula.kind == htn::Formula::Kind::Atom) {
      if (std::optional<htn::GroundAtom> atom = ground(formula.atom, action, step)) atoms.push_back(*atom);
    }
  }

  // A move puts its actor somewhere else: an unconditional at/2 effect on one of its actors.
  bool is_move(const plan::Action& step) const {
    const htn::Action* action = action_of(step);
    if (action == nullptr) return false;
    for (const htn::Effect& effect : action->effects) {
      const htn::Predicate& predicate = domain_.predicates[effect.atom.predicate];
      if (effect.negative || !effect.bound.empty() || effect.condition.kind != htn::Formula::Kind::True ||
          vocabulary::rule_of(predicate.name, predicate.parameter_types.size()) != vocabulary::Rule::At) {
        continue;
      }
      const htn::Term& subject = effect.atom.arguments[0];
      if (subject.is_variable() &&
          std::find(action->actors.begin(), action->actors.end(), subject.index) != action->actors.end()) {
        return true;
      }
    }
    return false;
  }

  // What the entry waits for: the facts the linked steps add that the step needs, or, when it needs none of
  // them (the link is a threat protected, not a fact supplied), all they add.
  std::vector<std::string> when(const plan::Action& step) const {
    std::vector<htn::GroundAtom> supplied;
    for (plan::StepId id : step.after) {
      for (const htn::GroundAtom& atom : adds(step_of(id))) {
        if (std::find(supplied.begin(), supplied.end(), atom) == supplied.end()) supplied.push_back(atom);
      }
    }
    std::vector<htn::GroundAtom> needed;
    if (const htn::Action* action = action_of(step)) needs(action->precondition, *action, step, needed);
    std::vector<htn::GroundAtom> chosen;
    for (const htn::GroundAtom& atom : supplied) {
      if (std::find(needed.begin(), needed.end(), atom) != needed.end()) chosen.push_back(atom);
    }
    if (chosen.empty()) chosen = supplied;
    std::vector<std::string> facts;
    for (const htn::GroundAtom& atom : chosen) {
      const vocabulary::Variable v = vocabulary::variable_of(domain_, problem_, atom);
      const bool plain = spellable(v.subject) && spellable(v.property) &&
                         std::all_of(v.arguments.begin(), v.arguments.end(), spellable);
      if (plain) facts.push_back(vocabulary::plain_text(v));
    }
    return facts;
  }

  void entry(const std::string& human, const plan::Action& step) {
    std::string why;
    if (step.actors.size() > 1) {
      std::vector<std::string> others;
      for (const std::string& actor : step.actors) {
        if (actor != human) others.push_back(actor);
      }
      why = fmt::format(": a joint action with {}", fmt::join(others, ", "));
    }
    std::vector<std::string> links;
    for (plan::StepId id : step.after) {
      const plan::Action& linked = step_of(id);
      links.push_back(fmt::format("step {} of {} ({})", id, fmt::join(linked.actors, " and "), step_text(linked)));
    }
    const std::vector<std::string> facts = when(step);
    if (!links.empty()) {
      why += fmt::format("{} after {}", why.empty() ? ":" : ";", fmt::join(links, ", "));
      if (facts.empty()) why += ", which adds nothing it can wait for";
    }
    out_ << "#\n";
    comment(out_, fmt::format("Step {}, {}{}.", step.id, step_text(step), why));
    out_ << fmt::format("# [[script]]\n# time = 0.0\n# human = {}\n# action = {}\n", toml_string(human),
                        toml_string(step.name));
    if (!step.arguments.empty()) out_ << fmt::format("# arguments = {}\n", toml_strings(step.arguments));
    if (!facts.empty()) out_ << fmt::format("# when = {}\n", toml_strings(facts));
  }

  std::ostream& out_;
  const htn::Domain& domain_;
  const htn::Problem& problem_;
  const plan::Plan* plan_;
  const WorldOptions& options_;
  WorldThings things_;
  std::map<ObjectId, Point> cell_;
  std::size_t columns_ = 1;
  std::size_t rows_ = 1;
  std::string robot_name_;  // the placeholder robot's, when the domain has no agents
  Point placeholder_position_;
  std::map<plan::StepId, std::size_t> step_index_;
};

}  // namespace

WorldThings world_things(const htn::Domain& domain, const htn::Problem& problem) {
  WorldThings things;
  const std::optional<htn::PredicateId> at = predicate_of_rule(domain, vocabulary::Rule::At);
  const std::optional<htn::PredicateId> holding = predicate_of_rule(domain, vocabulary::Rule::Holding);

  std::vector<ObjectId> agents;
  if (domain.agent_type) agents = htn::objects_of_type(domain, problem, *domain.agent_type);
  if (at) {
    const htn::TypeId place = domain.predicates[*at].parameter_types[1];
    if (place == 0) {
      // An untyped `at` would make every object a location: the places are those :init puts something at.
      for (const htn::GroundAtom& atom : problem.init) {
        if (atom.predicate == *at && !contains(things.locations, atom.arguments[1])) {
          things.locations.push_back(atom.arguments[1]);
        }
      }
      std::sort(things.locations.begin(), things.locations.end());
    } else {
      things.locations = htn::objects_of_type(domain, problem, place);
    }
  } else if (std::optional<htn::TypeId> location = domain.find_type("location")) {
    things.locations = htn::objects_of_type(domain, problem, *location);
  }
  std::erase_if(things.locations, [&](ObjectId o) { return contains(agents, o); });

  // Where :init first puts a thing (at/2, at a location), and who first holds it (holding/2, an agent).
  auto location_of = [&](ObjectId o) {
    for (const htn::GroundAtom& atom : problem.init) {
      if (at && atom.predicate == *at && atom.arguments[0] == o && contains(things.locations, atom.arguments[1])) {
        return atom.arguments[1];
      }
    }
    return htn::none;
  };
  auto holder_of = [&](ObjectId o) {
    for (const htn::GroundAtom& atom : problem.init) {
      if (holding && atom.predicate == *holding && atom.arguments[1] == o && contains(agents, atom.arguments[0])) {
        return atom.arguments[0];
      }
    }
    return htn::none;
  };

  if (!agents.empty()) {
    ObjectId robot = agents.front();
    if (std::optional<htn::TypeId> robot_type = domain.find_type("robot")) {
      for (ObjectId a : agents) {
        if (htn::has_type(domain, problem, a, *robot_type)) {
          robot = a;
          break;
        }
      }
    }
    things.agents.push_back({robot, location_of(robot), htn::none});
    for (ObjectId a : agents) {
      if (a != robot) things.agents.push_back({a, location_of(a), htn::none});
    }
  }

  for (ObjectId o = 0; o < problem.objects.size(); ++o) {
    if (contains(things.locations, o) || contains(agents, o)) continue;
    if (ObjectId l = location_of(o); l != htn::none) {
      things.objects.push_back({o, l, htn::none});
    } else if (ObjectId a = holder_of(o); a != htn::none) {
      things.objects.push_back({o, location_of(a), a});
    } else {
      things.left_out.push_back(o);
    }
  }
  return things;
}

void write_world(std::ostream& out, const htn::Domain& domain, const htn::Problem& problem, const plan::Plan* plan,
                 const WorldOptions& options) {
  WorldWriter(out, domain, problem, plan, options).write();
}

}  // namespace saphari::hatp
