#include "saphari/hatp/ltm_export.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "saphari/core/file_header.hpp"
#include "saphari/vocabulary/vocabulary.hpp"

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
  LtmWriter(std::ostream& out, const htn::Domain& domain)
      : out_(out), domain_(domain), fluent_(domain.predicates.size(), false) {
    for (const htn::Action& action : domain.actions) {
      for (const htn::Effect& e : action.effects) fluent_[e.atom.predicate] = true;
    }
  }

  void schemata() {
    out_ << "% Methods: one method/3 clause per method, in the domain's order; the methods of a task are its\n"
            "% alternatives. A primitive subtask is released by its action's precondition (its fluent literals).\n";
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
    out_ << "\n% Goals: what shows each action done, its unconditional additions as working-memory variables (its\n"
            "% deletions, negated, when it only deletes).\n";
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
      std::vector<const htn::Effect*> adds, deletes;
      for (const htn::Effect& effect : action.effects) {
        if (!effect.bound.empty() || effect.condition.kind != Formula::Kind::True) {
          if (!effect.negative) {
            out_ << "% left out of the goal list of " << action.name << ": " << hddl(effect, action.variables) << '\n';
          }
          continue;
        }
        (effect.negative ? deletes : adds).push_back(&effect);
      }
      // What shows the action done: what it adds; for an action that only deletes, what it deletes.
      const std::vector<const htn::Effect*>& shown = adds.empty() ? deletes : adds;
      for (std::size_t i = 0; i < shown.size(); ++i) {
        if (i > 0) clause << ",";
        if (shown[i]->negative) clause << "-";
        variable_of(clause, shown[i]->atom.predicate, shown[i]->atom.arguments);
      }
      clause << "]).\n";
      clause.name_variables();
      out_ << clause.render();
    }
  }

  // holds/1, the state a replan starts from: each of the domain's atoms from its working-memory variable, the
  // names checked against the predicate's parameter types (object/2, which wm-run tells the LTM).
  void holds() {
    out_ << "\n% The state for replanning: wm-run tells the LTM every true working-memory variable (wmv/1) and the\n"
            "% problem's objects with their types (object/2); holds/1 gives the domain's atoms from them.\n";
    for (const htn::Predicate& predicate : domain_.predicates) {
      std::vector<htn::Variable> variables;
      std::vector<Term> arguments;
      for (std::size_t i = 0; i < predicate.parameter_types.size(); ++i) {
        variables.push_back({fmt::format("?x{}", i + 1), predicate.parameter_types[i]});
        arguments.push_back(Term::variable(static_cast<VariableIndex>(i)));
      }
      ClauseText clause(variables);
      clause << "holds(";
      compound(clause, predicate.name, arguments);
      clause << ") :- wmv(";
      variable_of(clause, static_cast<htn::PredicateId>(&predicate - domain_.predicates.data()), arguments);
      clause << ")";
      for (std::size_t i = 0; i < variables.size(); ++i) {
        if (variables[i].type == 0) continue;  // `object`: every name is one
        clause << ", object(";
        clause.variable(static_cast<VariableIndex>(i));
        clause << "," << prolog_atom(domain_.types[variables[i].type].name) << ")";
      }
      clause << ".\n";
      clause.name_variables();
      out_ << clause.render();
    }
  }

  // believes/2, the humans' beliefs for replanning with perspective taking: where each believes an object lies,
  // from the world's H.knows(O.at(L)) and H.diverges(O). Only the beliefs that differ from the truth are said.
  void believes() {
    const bool beliefs =
        !domain_.observations.empty() || std::any_of(domain_.actions.begin(), domain_.actions.end(),
                                                     [](const htn::Action& a) { return a.communication.has_value(); });
    const std::optional<htn::PredicateId> at = domain_.find_predicate("at");
    if (!beliefs || !at || domain_.predicates[*at].parameter_types.size() != 2) return;
    out_
        << "\n% The agents' beliefs for replanning with perspective taking: situation assessment writes\n"
           "% A.knows(O.at(L)) when agent A believes O lies at L and A.diverges(O) when that belief is not the truth.\n"
           "believes(A,at(O,L)) :- wmv(A.diverges(O)), wmv(A.knows(O.at(L))).\n"
           "believes(A,not(at(O,L))) :- wmv(A.diverges(O)), holds(at(O,L)), wmv(A.knows(O.at(_))).\n"
           "believes(A,unknown(at(O,L))) :- wmv(A.diverges(O)), holds(at(O,L)), \\+ wmv(A.knows(O.at(_))).\n";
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
    clause << "method(" << prolog_atom(method.name) << ",";
    compound(clause, domain_.tasks[method.task].name, method.task_arguments);
    clause << ",[";
    std::set<VariableIndex> mentioned;
    for (std::size_t i = 0; i < network.order.size(); ++i) {
      const htn::Subtask& subtask = network.subtasks[network.order[i]];
      clause << (i == 0 ? "\n    [" : ",\n    [");
      compound(clause, domain_.tasks[subtask.task].name, subtask.arguments);
      clause << ",1,";
      releaser(clause, subtask);
      clause << "]";
      for (const Term& t : subtask.arguments) {
        if (t.is_variable()) mentioned.insert(t.index);
      }
    }
    clause << "])";
    // The parameters the body's atoms bind; the other free ones that a subtask names are bound by their type.
    std::set<VariableIndex> bound;
    for (const Formula* f : body.binders) {
      for (const Term& t : f->atom.arguments) {
        if (t.is_variable()) bound.insert(t.index);
      }
    }
    std::vector<VariableIndex> typed;
    for (VariableIndex v = 0; v < network.parameter_count; ++v) {
      if (free[v] && mentioned.contains(v) && !bound.contains(v)) typed.push_back(v);
    }
    std::size_t goals = 0;
    auto next_goal = [&] { clause << (goals++ == 0 ? " :-\n    " : ",\n    "); };
    for (const Formula* f : body.binders) {
      next_goal();
      goal(clause, *f);
    }
    for (VariableIndex v : typed) {
      next_goal();
      clause << "object(";
      clause.variable(v);
      clause << "," << prolog_atom(domain_.types[network.variables[v].type].name) << ")";
    }
    for (const Formula* f : body.tests) {
      next_goal();
      goal(clause, *f);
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
    out_ << clause.render();
  }

  // A primitive subtask's releaser: its action's precondition, the fluent atoms and their negations of its
  // top-level conjunction, with the subtask's arguments; ["TRUE"] for a compound subtask or none.
  void releaser(ClauseText& clause, const htn::Subtask& subtask) {
    const htn::Task& task = domain_.tasks[subtask.task];
    std::vector<std::pair<const htn::Atom*, bool>> literals;  // (atom, negated)
    if (task.primitive && task.action != htn::none) {
      const htn::Action& action = domain_.actions[task.action];
      std::vector<const Formula*> pending{&action.precondition};
      auto parameters_only = [&](const htn::Atom& atom) {
        return std::all_of(atom.arguments.begin(), atom.arguments.end(),
                           [&](const Term& t) { return !t.is_variable() || t.index < action.parameter_count; });
      };
      while (!pending.empty()) {
        const Formula* f = pending.back();
        pending.pop_back();
        if (f->kind == Formula::Kind::And) {
          for (auto it = f->children.rbegin(); it != f->children.rend(); ++it) pending.push_back(&*it);
        } else if (f->kind == Formula::Kind::Atom && fluent_[f->atom.predicate] && parameters_only(f->atom)) {
          literals.emplace_back(&f->atom, false);
        } else if (f->kind == Formula::Kind::Not && f->children[0].kind == Formula::Kind::Atom &&
                   fluent_[f->children[0].atom.predicate] && parameters_only(f->children[0].atom)) {
          literals.emplace_back(&f->children[0].atom, true);
        }
      }
    }
    if (literals.empty()) {
      clause << R"(["TRUE"])";
      return;
    }
    clause << "[";
    for (std::size_t i = 0; i < literals.size(); ++i) {
      if (i > 0) clause << ",";
      if (literals[i].second) clause << "-";
      std::vector<Term> arguments;
      for (const Term& t : literals[i].first->arguments)
        arguments.push_back(t.is_variable() ? subtask.arguments[t.index] : t);
      variable_of(clause, literals[i].first->predicate, arguments);
    }
    clause << "]";
  }

  // An atom as its working-memory variable (saphari/vocabulary): O.A, X.at(L) or p(a,...).
  void variable_of(ClauseText& clause, htn::PredicateId predicate, const std::vector<Term>& arguments) {
    const std::string& name = domain_.predicates[predicate].name;
    switch (vocabulary::rule_of(name, arguments.size())) {
      case vocabulary::Rule::Holding:
        term(clause, arguments[1]);
        clause << ".";
        term(clause, arguments[0]);
        return;
      case vocabulary::Rule::At:
        term(clause, arguments[0]);
        clause << ".at(";
        term(clause, arguments[1]);
        clause << ")";
        return;
      case vocabulary::Rule::Plain: compound(clause, name, arguments); return;
    }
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

  // A body goal: an atom as holds/1 of it, so that the body reads the working memory (holds/1 below).
  void goal(ClauseText& clause, const Formula& f) {
    if (f.kind == Formula::Kind::Atom) {
      clause << "holds(";
      compound(clause, domain_.predicates[f.atom.predicate].name, f.atom.arguments);
      clause << ")";
    } else if (f.kind == Formula::Kind::Equal) {
      term(clause, f.left);
      clause << " == ";
      term(clause, f.right);
    } else if (const Formula& inner = f.children[0]; inner.kind == Formula::Kind::Equal) {
      term(clause, inner.left);
      clause << " \\== ";
      term(clause, inner.right);
    } else {
      clause << "\\+ holds(";
      compound(clause, domain_.predicates[inner.atom.predicate].name, inner.atom.arguments);
      clause << ")";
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
    // Appended piece by piece: GCC 12 at -O3 warns of a false overlap in " " + std::string&& (bug 105329).
    std::string text = "(";
    text += name;
    for (const Term& t : arguments) {
      text += ' ';
      text += hddl(t, variables);
    }
    return text + ")";
  }

  std::string hddl(const std::vector<VariableIndex>& bound, const std::vector<htn::Variable>& variables) const {
    std::vector<std::string> typed;
    for (VariableIndex v : bound) typed.push_back(variables[v].name + " - " + domain_.types[variables[v].type].name);
    return fmt::format("({})", fmt::join(typed, " "));
  }

  std::string hddl(const Formula& f, const std::vector<htn::Variable>& variables) const {
    auto children = [&](std::string_view head) {
      std::string text = "(";
      text += head;
      for (const Formula& child : f.children) {
        text += ' ';
        text += hddl(child, variables);
      }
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
  std::vector<bool> fluent_;  // per predicate: some action changes it (a static one is no releaser's business)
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
      << ", generated by hatp-plan --emit-ltm.\n"
         "% wm-run runs it unchanged with the domain and a problem of it:\n"
         "%   wm-run --ltm THIS.pl --domain DOMAIN --problem PROBLEM --plan P.plan --world W.toml\n"
         "% Edit it freely (man saphari-formats, section LTM, says what each predicate means): tune an emphasis,\n"
         "% tighten a releaser, add schema/2 clauses as further alternatives of a task (attention may choose\n"
         "% them when the plan's way stalls), or give an action's goal by hand. Releasers and goals name\n"
         "% working-memory variables: (holding A O) is O.A, (at X L) is X.at(L), any other atom (p a b) is p(a,b).\n"
         "%\n"
         "%   method(Name, Task, [[SubTask, Emphasis, Releaser], ...]) :- Body.  one per method; the plan's\n"
         "%                                                   method names the one wm-run follows\n"
         "%   primitive(Action).                              one per action\n"
         "%   goal(Action, [Variable, ...]).                  what shows the action done: its effects\n"
         "%   holds(Atom) :- wmv(Variable), object(X, Type).  the domain's state, for replanning\n"
         "%   believes(Agent, Literal)                        its beliefs, with perspective taking\n"
         "\n"
         ":- op(500, xfy, '.').\n"
         ":- op(600, fx, '-').\n"
         "\n";
  LtmWriter writer(out, domain);
  writer.schemata();
  writer.primitives();
  writer.goals();
  writer.holds();
  writer.believes();
}

}  // namespace saphari::hatp
