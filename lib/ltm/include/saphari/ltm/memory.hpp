#pragma once
/// The long-term memory (LTM): schemata and goals in Prolog, as in Figure 12 of the seed.
///
/// A Memory holds the clauses of one or more LTM files, read by an embedded SWI-Prolog engine (one per
/// process, started on first use, in traditional mode with the operators `op(500, xfy, '.')` and
/// `op(600, fx, '-')`, so that `X.present`, `-Color.present` and `gotoxy(X,Y).arrived` read as terms).
/// Its queries are the two predicates of the seed:
///
/// - `schema(Instance, [[Name, Emphasis, Releaser], ...])`: schemata() returns every solution in clause
///   order (the alternatives of a task), each a list of SubSchema with the bindings of the clause's body.
/// - `goal(Instance, GoalList)`: goal() returns the first solution's list.
/// - `method(Name, Instance, [[Name, Emphasis, Releaser], ...])`, the LTM that `hatp-plan --emit-ltm` writes:
///   a schema of Instance named by the domain's method (schemata() gives these first), which
///   method_schemata() finds by name, without running the clause's body, for a plan that chose the method.
///
///     ltm::Memory memory;
///     memory.load_file("domains/pick-carry-place/seed-figure12.pl");
///     for (const auto& alternative : memory.schemata(ltm::Term::compound("searchColor", {ltm::Term::atom("red")})))
///       for (const ltm::SubSchema& sub : alternative) std::cout << sub.schema.to_text() << '\n';
///
/// A string in a schema or goal clause (`"X.near"`) that mentions a variable of its clause by name gets the
/// variable's value: the loader keeps each clause's variable names (read_term's variable_names), and the
/// C++ side replaces every name token in the string by the to_text() of its binding, so `"X.near"` with
/// X = red becomes the string "red.near". `"TRUE"` names no variable and stays as it is.
///
/// Every Memory loads into its own Prolog module, so two memories never see each other's clauses or
/// operators (an ended memory's module, emptied, may serve the next one); the
/// clauses of several files accumulate (a second file adds clauses to a predicate, it does not replace
/// them). Clauses are asserted, not consulted. Neither a clause nor a directive may name another module
/// (`user:foo.`): that would reach past the memory's own.
///
/// An LTM is a program, so a memory is sandboxed unless made Trust::Trusted. Sandboxed, every clause's body is
/// checked as it loads by SWI-Prolog's library(sandbox) (safe_goal/1): a clause that could call shell/1, halt/0,
/// open/3, assert a rule or call a goal unknown until it runs is refused, at the clause, naming the predicate
/// (`ltm.pl:12:1: error: unsafe clause: it calls shell/1, which the LTM sandbox refuses (only a trusted LTM
/// may)`); find_all()'s goal is checked likewise. Calls of the file's own predicates need no check at query time,
/// their clauses having been checked, so queries cost what they did. A sandboxed file's directives may only
/// declare (`:- op/3`, `:- dynamic/1`, `:- discontiguous/1`); any other (`:- halt.`, `:- shell(...)`,
/// `:- initialization(...)`, `:- use_module(...)`) is refused unrun, since loading a file must not stop, hang or
/// change the process. A trusted memory checks no body and runs every directive, its `initialization/1,2` goals
/// once the file's clauses are in, as consult/1 would.
///
/// Errors are core::InputError naming the LTM file: a syntax error at its exact `file:line:col`, a missing
/// file, a directive not allowed, one that throws or fails; when a query runs a clause body that throws (an undefined
/// predicate, a type error), the location is the clause's first line and column. A file that fails to
/// load leaves none of its clauses behind (what its directives did stays). Not thread safe: use a Memory
/// from one thread at a time.
///
/// SWI-Prolog 9.0.4's reader reads freed memory when the quote of a number (`0'a`, `16'FF`) is the byte at
/// which its clause buffer grows (512, 1024, ... bytes into the clause): the loader adds a space at the end of
/// an earlier line of that clause first, which changes no line or column, and refuses, at the quote, a clause
/// with no line break before it.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "saphari/core/diagnostic.hpp"
#include "saphari/ltm/term.hpp"

namespace saphari::ltm {

/// One element `[Name, Emphasis, Releaser]` of a schema's list.
struct SubSchema {
  Term schema;                    ///< The sub-schema instance, e.g. explorexy(1,2).
  double emphasis = 1.0;          ///< Its default emphasis.
  std::vector<Term> releaser;     ///< An AND of literals, e.g. [-red.present]; ["TRUE"] always holds.
  core::SourceLocation location;  ///< where its schema/2 clause begins, for diagnostics about it
};

/// Whether a memory runs its files' code unchecked.
enum class Trust {
  Sandboxed,  ///< bodies checked by library(sandbox), directives only declare (the default)
  Trusted,    ///< an LTM of one's own: any body, any directive
};

/// A schema/2, method/3 or goal/2 clause as written, its body not run: what `wm-run --check` reads.
struct ClauseHead {
  enum class Kind { Schema, Method, Goal };
  Kind kind = Kind::Schema;
  Term instance;                             ///< the schema's (method's) task, or the goal's instance
  std::vector<Term> subschemata;             ///< Schema, Method: each sub-schema's instance
  std::vector<std::vector<Term>> releasers;  ///< Schema, Method: each sub-schema's releaser list
  std::vector<Term> goal;                    ///< Goal: its list
  core::SourceLocation location;             ///< the clause
};

class Memory {
 public:
  /// An empty sandboxed memory in a fresh Prolog module. Starts the engine on first use; throws
  /// std::runtime_error when SWI-Prolog cannot start.
  Memory();
  /// An empty memory that trusts its files as `trust` says.
  explicit Memory(Trust trust);
  ~Memory();
  Memory(const Memory&) = delete;
  Memory& operator=(const Memory&) = delete;
  Memory(Memory&&) noexcept;
  Memory& operator=(Memory&&) noexcept;

  /// Reads an LTM file ("-" is standard input). Throws core::InputError, also for an unsafe clause or a directive
  /// not allowed (sandboxed).
  void load_file(const std::string& path);
  /// Reads LTM text; `file` names it in diagnostics. Throws core::InputError.
  void load_text(const std::string& text, const std::string& file);

  /// Every solution of schema(instance, List), in clause order; variables of `instance` are shared by name.
  /// Throws core::InputError when a body throws or a list is not [[Name, Emphasis, Releaser], ...].
  std::vector<std::vector<SubSchema>> schemata(const Term& instance) const;
  /// The lists of the clauses method(method, instance, List) in clause order, their bodies not run: the
  /// alternatives a plan that chose this method names (the plan's bindings stand in for the body's). Empty
  /// when there is none. Throws core::InputError when a list is not [[Name, Emphasis, Releaser], ...].
  std::vector<std::vector<SubSchema>> method_schemata(const std::string& method, const Term& instance) const;
  /// Whether a schema/2 or method/3 clause's head matches `instance`, its body not run (what a task needs to be
  /// allocated at all; which alternative applies is for its expansion, when the working memory is told).
  bool has_schema(const Term& instance) const;
  /// Every schema/2, method/3 and goal/2 clause, in that order, each in clause order, without running a body.
  std::vector<ClauseHead> clause_heads() const;
  /// The list of the first solution of goal(instance, List), nullopt when there is none. Throws
  /// core::InputError like schemata().
  std::optional<std::vector<Term>> goal(const Term& instance) const;
  /// As goal(), and sets `where` to the position of the goal/2 clause that gave the list.
  std::optional<std::vector<Term>> goal(const Term& instance, core::SourceLocation& where) const;
  /// Whether primitive(instance) holds: the LTM that `hatp-plan --emit-ltm` writes has one such fact per
  /// action. False when no file defines primitive/1. Throws core::InputError when a primitive/1 clause throws.
  bool primitive(const Term& instance) const;

  /// Replaces the facts of name/arity in this memory by `facts` (each a compound name(...) of that arity, or
  /// the atom when arity is 0): what the executive tells the LTM, e.g. wmv(hand.b1) for each true
  /// working-memory variable, which rules such as holds/1 then read. Throws std::invalid_argument for a fact
  /// of another name or arity.
  void set_facts(const std::string& name, std::size_t arity, const std::vector<Term>& facts);
  /// Every solution of `goal` (its variables shared by name), as instances of it, in the order Prolog finds
  /// them. Throws core::InputError when a clause throws (an undefined predicate, a type error) or, sandboxed, when
  /// the goal is unsafe.
  std::vector<Term> find_all(const Term& goal) const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace saphari::ltm
