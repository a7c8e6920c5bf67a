#include "saphari/hatp/ltm_export.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "saphari/core/file_header.hpp"

namespace saphari::hatp {
namespace {

using htn::Formula;
using htn::Term;
using htn::VariableIndex;

bool is_lower(char c) { return c >= 'a' && c <= 'z'; }
bool is_letter(char c) { return is_lower(c) || (c >= 'A' && c <= 'Z'); }
bool is_word_char(char c) { return is_letter(c) || (c >= '0' && c <= '9') || c == '_'; }

// An HDDL name as a Prolog atom: as it is when it is a plain atom, quoted otherwise. Names are kept exactly,
// since the planner's plans and the trace name them the same way.
std::string prolog_atom(std::string_view name) {
  if (!name.empty() && is_lower(name[0]) && std::all_of(name.begin(), name.end(), is_word_char)) {
    return std::string(name);
  }
  std::string quoted = "'";
  for (char c : name) {
    if (c == '\'' || c == '\\') {
      quoted += '\\';
      quoted += c;
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      quoted += fmt::format("\\x{:x}\\", static_cast<unsigned char>(c));
    } else {
      quoted += c;  // UTF-8 bytes pass through: SWI-Prolog reads source files as UTF-8
    }
  }
  return quoted + "'";
}

// `?from-place` -> `From_place`: a Prolog variable starts with a capital and holds only letters, digits and '_'.
// A name that does not start with a letter gets a `V` in front rather than a leading '_', which would make it a
// variable Prolog does not warn about.
std::string prolog_variable(std::string_view hddl) {
  if (hddl.starts_with('?')) hddl.remove_prefix(1);
  std::string name;
  for (char c : hddl) name += is_word_char(c) ? c : '_';
  if (name.empty() || !is_letter(name[0])) return "V" + name;
  if (is_lower(name[0])) name[0] = static_cast<char>(name[0] - 'a' + 'A');
  return name;
}

// A clause's text with its variables left open, named once the clause is whole: names are unique within the
// clause (`X`, `X_2`, ... when two HDDL variables map to one name), and a variable that occurs once is written
// `_X`, as Prolog wants of singletons.
class ClauseText {
 public:
  explicit ClauseText(const std::vector<htn::Variable>& variables) : variables_(variables) {}

  ClauseText& operator<<(std::string_view text) {
    if (pieces_.empty() || pieces_.back().variable != htn::none) pieces_.push_back({});
    pieces_.back().text += text;
    return *this;
  }
  void variable(VariableIndex v) { pieces_.push_back({{}, v}); }

  // Names the variables; call once, after the last piece.
  void name_variables() {
    std::map<VariableIndex, int> occurrences;
    for (const Piece& p : pieces_) {
      if (p.variable != htn::none) ++occurrences[p.variable];
    }
    std::set<std::string> bases;
    for (const auto& [v, count] : occurrences) bases.insert(prolog_variable(variables_[v].name));
    std::set<std::string> taken;
    for (const auto& [v, count] : occurrences) {
      std::string base = prolog_variable(variables_[v].name);
      std::string name = base;
      // A suffixed name must not be the plain name of another variable of the clause either.
      for (int k = 2; taken.contains(name) || (name != base && bases.contains(name)); ++k) {
        name = fmt::format("{}_{}", base, k);
      }
      taken.insert(name);
      names_[v] = count == 1 ? "_" + name : name;
    }
  }

  const std::string& name(VariableIndex v) const { return names_.at(v); }
  bool mentions(VariableIndex v) const { return names_.contains(v); }

  std::string render() const {
    std::string text;
    for (const Piece& p : pieces_) text += p.variable == htn::none ? p.text : names_.at(p.variable);
    return text;
  }

 private:
  struct Piece {
    std::string text;
    VariableIndex variable = htn::none;
  };
  const std::vector<htn::Variable>& variables_;
  std::vector<Piece> pieces_;
  std::map<VariableIndex, std::string> names_;
};

// Writes one domain's LTM; the variables of the schema being written are `variables_`.
class LtmWriter {
 public:
  LtmWriter(std::ostream& out, const htn::Domain& domain) : out_(out), domain_(domain) {}

  void schemata() {
    out_ << "% Schemata: one per method, in the domain's order; the methods of a task are its alternatives.\n";
    for (const htn::Method& method : domain_.methods) {
      if (!method.auxiliary) schema(method);
    }
  }

  void primitives() {
    out_ << "\n% Primitive behaviours: one per action.\n";
    for (const htn::Action& action : domain_.actions) {
      ClauseText clause(action.variables);
      clause << "primitive(";
      action_term(clause, action);
      clause << ").\n";
      clause.name_variables();
      out_ << clause.render();
    }
  }

  void goals() {
    out_ << "\n% Goals: the atoms each action adds, without its conditional and universal effects.\n";
    for (const htn::Action& action : domain_.actions) {
      ClauseText clause(action.variables);
      clause << "goal(";
      action_term(clause, action);
      clause << ",[";
      if (action.communication) {
        // Informing has no effect on the world: it is done when the hearer's belief of the object agrees with
        // the truth, which wm-run's situation assessment writes as HEARER.diverges(OBJECT).
        clause << "-";
        clause.variable(action.communication->hearer);
        clause << ".diverges(";
        clause.variable(action.communication->about);
        clause << ")]).\n";
        clause.name_variables();
        out_ << clause.render();
        continue;
      }
      bool first = true;
      for (const htn::Effect& effect : action.effects) {
        if (effect.negative) continue;
        if (!effect.bound.empty() || effect.condition.kind != Formula::Kind::True) {
          out_ << "% left out of the goal list of " << action.name << ": " << hddl(effect, action.variables) << '\n';
          continue;
        }
        if (!first) clause << ",";
        first = false;
        compound(clause, domain_.predicates[effect.atom.predicate].name, effect.atom.arguments);
      }
      clause << "]).\n";
      clause.name_variables();
      out_ << clause.render();
    }
  }

 private:
  // What a method's precondition gives its clause's body: the parts that mention a parameter its task leaves
  // free. Positive atoms bind them; equalities, inequalities and negated atoms test them, after the atoms, since
  // Prolog's `\+` and `\==` mean something else on a variable not yet bound; the rest cannot be a body goal.
  struct Body {
    std::vector<const Formula*> binders;
    std::vector<const Formula*> tests;
    std::vector<const Formula*> dropped;
  };

  void schema(const htn::Method& method) {
    const htn::TaskNetwork& network = method.network;
    std::vector<bool> free(network.parameter_count, true);
    for (const Term& t : method.task_arguments) {
      if (t.is_variable() && t.index < free.size()) free[t.index] = false;
    }
    Body body;
    classify(method.precondition, free, body);

    ClauseText clause(network.variables);
    clause << "schema(";
    compound(clause, domain_.tasks[method.task].name, method.task_arguments);
    clause << ",[";
    for (std::size_t i = 0; i < network.order.size(); ++i) {
      const htn::Subtask& subtask = network.subtasks[network.order[i]];
      clause << (i == 0 ? "\n    [" : ",\n    [");
      compound(clause, domain_.tasks[subtask.task].name, subtask.arguments);
      clause << R"(,1,["TRUE"]])";
    }
    clause << "])";
    std::vector<const Formula*> goals = body.binders;
    goals.insert(goals.end(), body.tests.begin(), body.tests.end());
    for (std::size_t i = 0; i < goals.size(); ++i) {
      clause << (i == 0 ? " :-\n    " : ",\n    ");
      goal(clause, *goals[i]);
    }
    clause << ".\n";
    clause.name_variables();

    out_ << "\n% method " << method.name << '\n';
    if (!network.totally_ordered) {
      out_ << "% its subtasks are partially ordered: listed in one order that their orderings allow\n";
    }
    for (const Formula* f : body.dropped) {
      out_ << "% left out of the body: " << hddl(*f, network.variables) << '\n';
    }
    // The free parameters that the body does not bind stay unbound in the schema's instances: say which.
    std::set<VariableIndex> bound;
    for (const Formula* f : body.binders) {
      for (const Term& t : f->atom.arguments) {
        if (t.is_variable()) bound.insert(t.index);
      }
    }
    std::vector<std::string> unbound;
    for (VariableIndex v = 0; v < network.parameter_count; ++v) {
      if (free[v] && clause.mentions(v) && !bound.contains(v)) {
        unbound.push_back(fmt::format("{} ({})", clause.name(v), domain_.types[network.variables[v].type].name));
      }
    }
    if (!unbound.empty())
      out_ << "% bound by no goal of the body: " << fmt::format("{}", fmt::join(unbound, ", ")) << '\n';
    out_ << clause.render();
  }

  static bool mentions_free(const Formula& f, const std::vector<bool>& free) {
    auto is_free = [&](const Term& t) { return t.is_variable() && t.index < free.size() && free[t.index]; };
    switch (f.kind) {
      case Formula::Kind::Atom: return std::any_of(f.atom.arguments.begin(), f.atom.arguments.end(), is_free);
      case Formula::Kind::Equal: return is_free(f.left) || is_free(f.right);
      default:
        return std::any_of(f.children.begin(), f.children.end(),
                           [&](const Formula& child) { return mentions_free(child, free); });
    }
  }

  static void classify(const Formula& f, const std::vector<bool>& free, Body& body) {
    switch (f.kind) {
      case Formula::Kind::True: return;
      case Formula::Kind::And:
        for (const Formula& child : f.children) classify(child, free, body);
        return;
      case Formula::Kind::Atom:
        if (mentions_free(f, free)) body.binders.push_back(&f);
        return;
      case Formula::Kind::Equal:
        if (mentions_free(f, free)) body.tests.push_back(&f);
        return;
      case Formula::Kind::Not: {
        if (!mentions_free(f, free)) return;
        Formula::Kind inner = f.children[0].kind;
        bool literal = inner == Formula::Kind::Atom || inner == Formula::Kind::Equal;
        (literal ? body.tests : body.dropped).push_back(&f);
        return;
      }
      case Formula::Kind::Or:
      case Formula::Kind::Imply:
      case Formula::Kind::Forall:
      case Formula::Kind::Exists:
        if (mentions_free(f, free)) body.dropped.push_back(&f);
        return;
    }
  }

  void goal(ClauseText& clause, const Formula& f) {
    if (f.kind == Formula::Kind::Atom) {
      compound(clause, domain_.predicates[f.atom.predicate].name, f.atom.arguments);
    } else if (f.kind == Formula::Kind::Equal) {
      term(clause, f.left);
      clause << " == ";
      term(clause, f.right);
    } else if (const Formula& inner = f.children[0]; inner.kind == Formula::Kind::Equal) {
      term(clause, inner.left);
      clause << " \\== ";
      term(clause, inner.right);
    } else {
      clause << "\\+ ";
      compound(clause, domain_.predicates[inner.atom.predicate].name, inner.atom.arguments);
    }
  }

  void action_term(ClauseText& clause, const htn::Action& action) {
    std::vector<Term> parameters;
    for (VariableIndex v = 0; v < action.parameter_count; ++v) parameters.push_back(Term::variable(v));
    compound(clause, action.name, parameters);
  }

  void compound(ClauseText& clause, std::string_view name, const std::vector<Term>& arguments) {
    clause << prolog_atom(name);
    if (arguments.empty()) return;  // `name()` is no Prolog term
    for (std::size_t i = 0; i < arguments.size(); ++i) {
      clause << (i == 0 ? "(" : ",");
      term(clause, arguments[i]);
    }
    clause << ")";
  }

  void term(ClauseText& clause, const Term& t) {
    if (t.is_variable()) {
      clause.variable(t.index);
    } else {
      clause << prolog_atom(domain_.constants[t.index].name);
    }
  }

  // What was left out, as the domain writes it (quantified variables with their types).
  std::string hddl(const Term& t, const std::vector<htn::Variable>& variables) const {
    return t.is_variable() ? variables[t.index].name : domain_.constants[t.index].name;
  }

  std::string hddl(std::string_view name, const std::vector<Term>& arguments,
                   const std::vector<htn::Variable>& variables) const {
    std::string text = "(" + std::string(name);
    for (const Term& t : arguments) text += " " + hddl(t, variables);
    return text + ")";
  }

  std::string hddl(const std::vector<VariableIndex>& bound, const std::vector<htn::Variable>& variables) const {
    std::vector<std::string> typed;
    for (VariableIndex v : bound) typed.push_back(variables[v].name + " - " + domain_.types[variables[v].type].name);
    return fmt::format("({})", fmt::join(typed, " "));
  }

  std::string hddl(const Formula& f, const std::vector<htn::Variable>& variables) const {
    auto children = [&](std::string_view head) {
      std::string text = "(" + std::string(head);
      for (const Formula& child : f.children) text += " " + hddl(child, variables);
      return text + ")";
    };
    switch (f.kind) {
      case Formula::Kind::True: return "()";
      case Formula::Kind::Atom: return hddl(domain_.predicates[f.atom.predicate].name, f.atom.arguments, variables);
      case Formula::Kind::Equal: return fmt::format("(= {} {})", hddl(f.left, variables), hddl(f.right, variables));
      case Formula::Kind::Not: return children("not");
      case Formula::Kind::And: return children("and");
      case Formula::Kind::Or: return children("or");
      case Formula::Kind::Imply: return children("imply");
      case Formula::Kind::Forall:
      case Formula::Kind::Exists:
        return fmt::format("({} {} {})", f.kind == Formula::Kind::Forall ? "forall" : "exists",
                           hddl(f.bound, variables), hddl(f.children[0], variables));
    }
    return "()";
  }

  std::string hddl(const htn::Effect& effect, const std::vector<htn::Variable>& variables) const {
    std::string text = hddl(domain_.predicates[effect.atom.predicate].name, effect.atom.arguments, variables);
    if (effect.condition.kind != Formula::Kind::True) {
      text = fmt::format("(when {} {})", hddl(effect.condition, variables), text);
    }
    if (!effect.bound.empty()) text = fmt::format("(forall {} {})", hddl(effect.bound, variables), text);
    return text;
  }

  std::ostream& out_;
  const htn::Domain& domain_;
};

}  // namespace

void write_ltm(std::ostream& out, const htn::Domain& domain, const LtmOptions& options) {
  out << core::header_line({std::string(ltm_format), ltm_format_version, "hatp-plan",
                            std::string(core::saphari_version()), options.seed},
                           "%")
      << '\n';
  std::string file = std::filesystem::path(domain.file).filename().string();
  std::string source = file.empty() || file == "-" ? domain.name : fmt::format("{} ({})", domain.name, file);
  out << "%\n"
         "% The long-term memory (LTM) of the HDDL domain "
      << source
      << ", generated by hatp-plan --emit-ltm\n"
         "% for wm-run, which loads it in SWI-Prolog's traditional mode. It is a draft to refine by hand: every\n"
         "% sub-schema has emphasis 1 and the releaser \"TRUE\"; give each the emphasis and the releasing formula\n"
         "% it needs (e.g. [Obj.present] or [\"Obj.near\"]). A schema's body binds the variables that the method's\n"
         "% task leaves free, by the domain's predicates, which this file does not define.\n"
         "%\n"
         "%   schema(Task, [[SubTask, Emphasis, Releaser], ...]) :- Body.   one per method\n"
         "%   primitive(Action).                                             one per action\n"
         "%   goal(Action, [Atom, ...]).                                     the atoms the action adds\n"
         "%   goal(Inform, [-Hearer.diverges(Object)]).                      a communication action's\n"
         "\n"
         ":- op(500, xfy, '.').\n"
         ":- op(600, fx, '-').\n"
         "\n";
  LtmWriter writer(out, domain);
  writer.schemata();
  writer.primitives();
  writer.goals();
}

}  // namespace saphari::hatp
