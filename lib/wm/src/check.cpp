#include "saphari/wm/check.hpp"

#include <fmt/format.h>

#include <set>

#include "saphari/core/edit_distance.hpp"
#include "saphari/vocabulary/vocabulary.hpp"
#include "saphari/world/simulation.hpp"

namespace saphari::wm {
namespace {

// Besides the words of assess() (world::assessment_words()), those behaviours write: `L.searched`,
// `gotoxy(X,Y).arrived`.
const std::vector<std::string> behaviour_words{"searched", "arrived"};

world::Simulation simulation_of(const Scenario& scenario, std::uint64_t seed) {
  world::World world = scenario.world;
  world::place_randomly(world, seed);
  return world::Simulation(world, seed, {}, {}, 1, scenario.actions);
}

// What a variable's name may be made of: the properties and subjects of what is written.
struct Written {
  std::set<std::string> properties;
  std::set<std::string> subjects;
};

Written written_by(const Scenario& scenario) {
  Written w;
  for (const std::string& word : world::assessment_words()) w.properties.insert(word);
  w.properties.insert(behaviour_words.begin(), behaviour_words.end());
  w.subjects.insert("hand");
  for (const world::Fact& f : simulation_of(scenario, 0).assess()) {
    w.properties.insert(f.property);
    if (!f.subject.empty()) w.subjects.insert(f.subject);
  }
  if (scenario.domain) {
    // The domain's facts, spelled by the one mapping: p(a,b) for most, O.A (holding: an agent's name is the
    // property) and X.at(L).
    for (const htn::Predicate& p : scenario.domain->predicates) {
      if (vocabulary::rule_of(p.name, p.parameter_types.size()) == vocabulary::Rule::Plain) w.properties.insert(p.name);
    }
    if (scenario.problem) {
      for (const htn::Object& o : scenario.problem->objects) {
        w.properties.insert(o.name);
        w.subjects.insert(o.name);
      }
    }
  }
  return w;
}

// The variable a releaser's or goal's literal names: without its negation or comparison; none for "TRUE" and a
// string that is no term.
std::optional<ltm::Term> named_variable(const ltm::Term& literal) {
  if (literal.kind == ltm::Term::Kind::String) {
    if (literal.name == "TRUE") return std::nullopt;
    try {
      return named_variable(ltm::parse_term(literal.name));
    } catch (const core::InputError&) {
      return std::nullopt;  // the releaser reader reports it when the schema is used
    }
  }
  if (literal.kind == ltm::Term::Kind::Compound) {
    if (literal.name == "-" && literal.args.size() == 1) return named_variable(literal.args[0]);
    static const std::set<std::string> comparisons{"==", "<", "=<", "<=", ">", ">="};
    if (literal.args.size() == 2 && comparisons.contains(literal.name)) return named_variable(literal.args[0]);
  }
  return literal;
}

// The first word of `variable` nothing writes, and the words it could have been; nullopt when all are written.
std::optional<std::pair<std::string, std::vector<std::string>>> unwritten(const ltm::Term& variable, const Written& w) {
  const std::vector<std::string> properties(w.properties.begin(), w.properties.end());
  const std::vector<std::string> subjects(w.subjects.begin(), w.subjects.end());
  auto is_name = [](const ltm::Term& t) { return t.kind == ltm::Term::Kind::Atom; };
  if (variable.kind == ltm::Term::Kind::Compound && variable.name == "." && variable.args.size() == 2) {
    const ltm::Term& subject = variable.args[0];
    const ltm::Term& property = variable.args[1];
    if (is_name(subject) && !w.subjects.contains(subject.name)) return std::pair{subject.name, subjects};
    if (property.kind == ltm::Term::Kind::Variable) return std::nullopt;
    if ((is_name(property) || property.kind == ltm::Term::Kind::Compound) && !w.properties.contains(property.name)) {
      return std::pair{property.name, properties};
    }
    return std::nullopt;
  }
  if ((is_name(variable) || variable.kind == ltm::Term::Kind::Compound) && !w.properties.contains(variable.name)) {
    return std::pair{variable.name, properties};
  }
  return std::nullopt;
}

}  // namespace

std::vector<core::Diagnostic> check_variables(const Scenario& scenario) {
  const Written w = written_by(scenario);
  std::vector<core::Diagnostic> found;
  auto check = [&](const std::vector<ltm::Term>& literals, const core::SourceLocation& where, const std::string& what) {
    for (const ltm::Term& literal : literals) {
      const std::optional<ltm::Term> variable = named_variable(literal);
      if (!variable) continue;
      if (auto word = unwritten(*variable, w)) {
        found.push_back(
            {where,
             fmt::format("{} names {}, which nothing writes: no situation assessment and no behaviour "
                         "writes a variable with '{}'{}",
                         what, variable->to_text(), word->first, core::did_you_mean(word->first, word->second)),
             {}});
      }
    }
  };
  for (const ltm::ClauseHead& head : scenario.ltm->clause_heads()) {
    if (head.kind == ltm::ClauseHead::Kind::Goal) {
      check(head.goal, head.location, "the goal of " + head.instance.to_text());
      continue;
    }
    for (std::size_t i = 0; i < head.subschemata.size(); ++i) {
      check(head.releasers[i], head.location,
            fmt::format("the releaser of {} in the schema of {}", head.subschemata[i].to_text(),
                        head.instance.to_text()));
    }
  }
  return found;
}

void write_variables(std::ostream& out, const Scenario& scenario, std::uint64_t seed) {
  out << "# the variables situation assessment writes at the start, with their values\n";
  for (const world::Fact& f : simulation_of(scenario, seed).assess()) {
    out << fmt::format("{} {:g}\n", variable_name(f.subject, f.property, f.arguments), f.value);
  }
  if (scenario.domain) {
    out << "# the domain's facts, which its actions may make true or false (for objects of these types)\n";
    for (const htn::Predicate& p : scenario.domain->predicates) {
      std::vector<std::string> parameters;
      for (std::size_t i = 0; i < p.parameter_types.size(); ++i) {
        parameters.push_back(
            fmt::format("?{}-{}", static_cast<char>('a' + i % 26), scenario.domain->types[p.parameter_types[i]].name));
      }
      const vocabulary::Variable v = vocabulary::variable_of(p.name, parameters);
      out << fmt::format("{}    ; ({}{}{})\n", vocabulary::plain_text(v), p.name, parameters.empty() ? "" : " ",
                         fmt::join(parameters, " "));
    }
  }
  out << "# written by behaviours when they are done\n";
  for (const world::Location& l : scenario.world.locations) out << variable_name(l.name, "searched") << '\n';
  out << "gotoxy(X,Y).arrived\n";
}

}  // namespace saphari::wm
