#include "saphari/ltm/memory.hpp"

// SWI-Prolog's C interface: only this file sees it.
#include <SWI-Prolog.h>
#include <fmt/format.h>

#include <map>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "prolog_source.hpp"
#include "saphari/core/atomic_file.hpp"
#include "saphari/core/diagnostic.hpp"

#if defined(__has_feature)
#if __has_feature(address_sanitizer)  // clang's spelling of GCC's __SANITIZE_ADDRESS__
#define SAPHARI_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(SAPHARI_ASAN)
// The embedded engine lives until the process ends and SWI-Prolog does not free what it allocated, which
// LeakSanitizer would report at exit in the sanitized build: its allocations are not leaks of ours. Nor are its
// big integers', which GMP allocates (libswipl has no frame pointers, so the stack shows only libgmp; nothing
// else here uses GMP).
extern "C" const char* __lsan_default_suppressions() { return "leak:libswipl.so\nleak:libgmp.so\n"; }
// Nor are the counts of what these suppressed worth a user's stderr: a tool's messages stay the same bytes in the
// sanitized build (the tests compare them whole).
extern "C" const char* __lsan_default_options() { return "print_suppressions=0"; }
#endif

namespace saphari::ltm {
namespace {

constexpr const char* support_source =
#include "support.pl.inc"
    ;

// A foreign frame: every term reference made inside it is released when it closes, and so are the buffers the
// engine converted text into (to UTF-8) meanwhile. Outside a foreign predicate nothing else releases those:
// without the mark every memory and every query grew the process by half a KB.
class Frame {
 public:
  Frame() {
    PL_mark_string_buffers(&strings_);
    frame_ = PL_open_foreign_frame();
  }
  ~Frame() {
    PL_discard_foreign_frame(frame_);
    PL_release_string_buffers_from_mark(strings_);
  }
  Frame(const Frame&) = delete;
  Frame& operator=(const Frame&) = delete;

 private:
  buf_mark_t strings_{};
  fid_t frame_ = 0;
};

// An open query, closed (and its bindings undone) when it goes out of scope.
class Query {
 public:
  Query(const char* module, const char* name, int arity, term_t args)
      : query_(PL_open_query(PL_new_module(PL_new_atom(module)), PL_Q_CATCH_EXCEPTION | PL_Q_NODEBUG,
                             PL_predicate(name, arity, module), args)) {}
  ~Query() { PL_close_query(query_); }
  Query(const Query&) = delete;
  Query& operator=(const Query&) = delete;
  bool next() { return PL_next_solution(query_) != 0; }
  /// The exception of the last next() that returned false, 0 when it simply failed.
  term_t exception() const { return PL_exception(query_); }

 private:
  qid_t query_;
};

std::string text_of(term_t term, unsigned flags) {
  char* chars = nullptr;
  std::size_t length = 0;
  if (!PL_get_nchars(term, &length, &chars, flags | REP_UTF8 | BUF_DISCARDABLE | CVT_EXCEPTION)) {
    PL_clear_exception();
    return "?";
  }
  return std::string(chars, length);
}

std::string atom_name(atom_t atom) {
  char* chars = nullptr;
  std::size_t length = 0;
  if (!PL_atom_mbchars(atom, &length, &chars, REP_UTF8)) return "?";
  return std::string(chars, length);
}

term_t arg_of(term_t compound, std::size_t index) {
  term_t arg = PL_new_term_ref();
  if (!PL_get_arg(index, compound, arg)) throw std::logic_error("ltm: malformed term from the support code");
  return arg;
}

std::uint32_t get_uint(term_t compound, std::size_t index) {
  std::int64_t value = 0;
  if (!PL_get_int64(arg_of(compound, index), &value) || value < 0) return 0;
  return static_cast<std::uint32_t>(value);
}

std::string get_text(term_t compound, std::size_t index) {
  return text_of(arg_of(compound, index), CVT_ATOM | CVT_STRING);
}

// Names the unbound variables of a result: a variable of the query instance keeps its name, any other
// one is _1, _2, ... in the order met.
class Naming {
 public:
  void add(term_t variable, std::string name) { known_.emplace_back(variable, std::move(name)); }
  std::string name_of(term_t variable) {
    for (const auto& [term, name] : known_) {
      if (PL_compare(term, variable) == 0) return name;
    }
    std::string name = "_" + std::to_string(++fresh_);
    term_t copy = PL_copy_term_ref(variable);
    known_.emplace_back(copy, name);
    return name;
  }

 private:
  std::vector<std::pair<term_t, std::string>> known_;
  int fresh_ = 0;
};

Term to_term_node(term_t term, Naming& naming);

// A list's cells are nested in their tails: they are collected in a loop and linked from the end, so that a list of
// 10^5 sub-schemata needs no deep recursion (the loader bounds the nesting of the elements, not the length).
Term to_term(term_t term, Naming& naming) {
  std::vector<Term> heads;
  term_t cell = PL_copy_term_ref(term);
  term_t head = PL_new_term_ref();
  while (PL_get_list(cell, head, cell)) heads.push_back(to_term_node(head, naming));
  Term result = to_term_node(cell, naming);
  if (result.is_atom("[]")) return Term::list(std::move(heads));
  for (auto it = heads.rbegin(); it != heads.rend(); ++it) {
    // Not compound(".", {head, result}): an initializer list is copied, and with it the rest of the chain.
    std::vector<Term> args;
    args.reserve(2);
    args.push_back(std::move(*it));
    args.push_back(std::move(result));
    result = Term::compound(".", std::move(args));
  }
  return result;
}

Term to_term_node(term_t term, Naming& naming) {
  switch (PL_term_type(term)) {
    case PL_VARIABLE: return Term::variable(naming.name_of(term));
    case PL_NIL: return Term::atom("[]");
    case PL_ATOM: {
      atom_t atom = 0;
      if (!PL_get_atom(term, &atom)) break;
      return Term::atom(atom_name(atom));
    }
    case PL_INTEGER: {
      std::int64_t value = 0;
      if (PL_get_int64(term, &value)) return Term::integer_term(value);
      return Term::atom(text_of(term, CVT_INTEGER));  // beyond 64 bits: kept as its digits
    }
    case PL_FLOAT: {
      double value = 0.0;
      if (PL_get_float(term, &value)) return Term::float_term(value);
      break;
    }
    case PL_STRING: return Term::string(text_of(term, CVT_STRING));
    case PL_TERM:
    case PL_LIST_PAIR: {
      atom_t name = 0;
      std::size_t arity = 0;
      if (!PL_get_name_arity(term, &name, &arity)) break;
      std::string functor = atom_name(name);
      if (functor == "[|]") functor = ".";
      std::vector<Term> args;
      term_t arg = PL_new_term_ref();
      for (std::size_t i = 1; i <= arity; ++i) {
        if (!PL_get_arg(i, term, arg)) break;
        args.push_back(to_term(arg, naming));
      }
      return Term::compound(std::move(functor), std::move(args));
    }
    default: break;
  }
  return Term::atom(text_of(term, CVT_WRITEQ));
}

term_t to_prolog_node(const Term& term, std::map<std::string, term_t>& variables);

bool is_cell(const Term& term) {
  return term.kind == Term::Kind::Compound && term.name == "." && term.args.size() == 2;
}

// As to_term(): a list's cells in a loop, linked from the end (the facts of set_facts() are one list).
term_t to_prolog(const Term& term, std::map<std::string, term_t>& variables) {
  std::vector<const Term*> cells;
  const Term* rest = &term;
  for (; is_cell(*rest); rest = &rest->args[1]) cells.push_back(rest);
  if (cells.empty()) return to_prolog_node(term, variables);
  // The heads first, left to right, so that a variable is first met where a recursive walk would meet it.
  std::vector<term_t> heads;
  heads.reserve(cells.size());
  for (const Term* cell : cells) heads.push_back(to_prolog(cell->args[0], variables));
  term_t result = to_prolog_node(*rest, variables);
  atom_t dot_name = PL_new_atom(".");
  functor_t dot = PL_new_functor(dot_name, 2);
  PL_unregister_atom(dot_name);
  for (auto it = heads.rbegin(); it != heads.rend(); ++it) {
    term_t cell = PL_new_term_ref();
    if (!PL_cons_functor(cell, dot, *it, result)) throw std::runtime_error("ltm: SWI-Prolog could not build a list");
    result = cell;
  }
  return result;
}

term_t to_prolog_node(const Term& term, std::map<std::string, term_t>& variables) {
  term_t result = PL_new_term_ref();
  bool ok = true;
  switch (term.kind) {
    case Term::Kind::Atom: ok = PL_put_chars(result, PL_ATOM | REP_UTF8, term.name.size(), term.name.data()); break;
    case Term::Kind::Integer: ok = PL_put_int64(result, term.integer); break;
    case Term::Kind::Float: ok = PL_put_float(result, term.real); break;
    case Term::Kind::String: ok = PL_put_chars(result, PL_STRING | REP_UTF8, term.name.size(), term.name.data()); break;
    case Term::Kind::Variable: {
      auto [it, inserted] = variables.try_emplace(term.name, result);
      if (inserted || term.name == "_") {
        ok = PL_put_variable(result);
      } else {
        ok = PL_put_term(result, it->second);
      }
      break;
    }
    case Term::Kind::Compound: {
      term_t args = PL_new_term_refs(static_cast<int>(term.args.size()));
      for (std::size_t i = 0; i < term.args.size() && ok; ++i) {
        ok = PL_put_term(args + i, to_prolog(term.args[i], variables));
      }
      atom_t name = PL_new_atom_mbchars(REP_UTF8, term.name.size(), term.name.data());
      ok = ok && PL_cons_functor_v(result, PL_new_functor(name, term.args.size()), args);
      PL_unregister_atom(name);
      break;
    }
  }
  if (!ok) throw std::runtime_error("ltm: SWI-Prolog could not build the term " + term.to_text());
  return result;
}

// Runs a goal once, from its text (read with the engine's operators). With `text`, the goal text is
// `l(T, Goal)`: T is bound to `text` as a string and Goal runs. Throws std::runtime_error when the goal
// fails or throws: the support code is ours, so this is an internal error.
void call_once(const char* goal_text, const std::string* text) {
  Frame frame;
  term_t read = PL_new_term_ref();
  if (!PL_chars_to_term(goal_text, read)) throw std::runtime_error(std::string("ltm: cannot read ") + goal_text);
  term_t goal = read;
  if (text != nullptr) {
    term_t arg = PL_new_term_ref();
    goal = PL_new_term_ref();
    if (!PL_get_arg(1, read, arg) || !PL_unify_chars(arg, PL_STRING | REP_UTF8, text->size(), text->data()) ||
        !PL_get_arg(2, read, goal)) {
      throw std::runtime_error("ltm: cannot pass text to Prolog");
    }
  }
  Query query("user", "call", 1, goal);
  if (!query.next()) {
    term_t error = query.exception();
    throw std::runtime_error(std::string("ltm: SWI-Prolog failed to run ") + goal_text +
                             (error ? ": " + text_of(error, CVT_WRITEQ) : std::string()));
  }
}

// The embedded engine, started once per process. Traditional mode makes '.' the list functor and
// lets the LTM's operators read `X.present` as a term; no signal handlers, no init files, no packs.
void ensure_engine() {
  static const bool started = [] {
    if (!PL_is_initialised(nullptr, nullptr)) {
      static char arg0[] = SAPHARI_SWIPL_EXECUTABLE;
      static char traditional[] = "--traditional";
      static char quiet[] = "-q";
      static char no_signals[] = "--signals=false";
      static char no_packs[] = "--packs=false";
      static char no_tty[] = "--tty=false";
      static char stack[] = "--stack-limit=64m";
      static char user_init[] = "-f";
      static char none1[] = "none";
      static char site_init[] = "-F";
      static char none2[] = "none";
      static char* argv[] = {arg0,  traditional, quiet, no_signals, no_packs, no_tty,
                             stack, user_init,   none1, site_init,  none2,    nullptr};
      if (!PL_initialise(11, argv)) throw std::runtime_error("ltm: SWI-Prolog could not start");
    }
    call_once("(op(500, xfy, '.'), op(600, fx, '-'))", nullptr);
    const std::string source = support_source;
    call_once(
        "l(T, setup_call_cleanup(open_string(T, S), load_files(saphari_ltm_support, [stream(S), silent(true)]), "
        "close(S)))",
        &source);
    return true;
  }();
  (void)started;
  if (PL_thread_self() == -1 && PL_thread_attach_engine(nullptr) < 0) {
    throw std::runtime_error("ltm: cannot attach a Prolog engine to this thread");
  }
}

// SWI-Prolog's reader, compiler and writer recurse on the C stack, one frame per level of a term. Its own guard
// against a C-stack overflow is a SIGSEGV handler, which the embedded engine leaves to the host
// (--signals=false): a deeply nested LTM file would be a segfault. So the text is checked here, before Prolog
// sees it, for brackets nested deeper than the limit (what read_term recurses on), and every term read is
// checked by the loader (ltm_deep/2 in support.pl) for its depth before it is compiled.
constexpr std::size_t max_nesting = 1000;
// A string this long does not fit the engine's 64 MB stacks with the terms read from it; LTM files are KBs.
constexpr std::size_t max_text_bytes = 16u << 20;

// Replaces every name token of `text` that is a variable of `names` by the text of its value.
std::string substitute(const std::string& text, const std::map<std::string, Term>& names) {
  auto is_name_char = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
  };
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    if (!is_name_char(text[i])) {
      out += text[i++];
      continue;
    }
    std::size_t end = i;
    while (end < text.size() && is_name_char(text[end])) ++end;
    std::string token = text.substr(i, end - i);
    auto it = names.find(token);
    out += it != names.end() ? it->second.to_text() : token;
    i = end;
  }
  return out;
}

// Along last arguments (a list's tail) in a loop, as Term's own walks.
void substitute_strings(Term& term, const std::map<std::string, Term>& names) {
  for (Term* t = &term;; t = &t->args.back()) {
    if (t->kind == Term::Kind::String) t->name = substitute(t->name, names);
    if (t->args.empty()) return;
    for (std::size_t i = 0; i + 1 < t->args.size(); ++i) substitute_strings(t->args[i], names);
  }
}

// The position pos(File, Line, Col) of a clause.
core::SourceLocation location_of(term_t pos) {
  return core::SourceLocation{get_text(pos, 1), get_uint(pos, 2), get_uint(pos, 3)};
}

}  // namespace

// The memory's Prolog module, emptied when the state goes (a Memory destroyed or assigned over).
struct Memory::State {
  std::string module;

  State() = default;
  State(const State&) = delete;
  State& operator=(const State&) = delete;
  ~State() {
    if (module.empty()) return;
    // Best effort: a module that cannot be emptied only costs memory.
    Frame frame;
    term_t args = PL_new_term_refs(1);
    if (!PL_put_chars(args, PL_ATOM | REP_UTF8, module.size(), module.data())) return;
    Query query("saphari_ltm", "ltm_drop_module", 1, args);
    (void)query.next();
  }
};

Memory::Memory() : Memory(Trust::Sandboxed) {}

Memory::Memory(Trust trust) : state_(std::make_unique<State>()) {
  ensure_engine();
  Frame frame;
  term_t args = PL_new_term_refs(2);
  const char* trust_name = trust == Trust::Trusted ? "trusted" : "sandboxed";
  if (!PL_put_atom_chars(args + 1, trust_name)) throw std::runtime_error("ltm: cannot create a Prolog module");
  Query query("saphari_ltm", "ltm_new_module", 2, args);
  if (!query.next()) throw std::runtime_error("ltm: cannot create a Prolog module");
  state_->module = text_of(args, CVT_ATOM);
}

Memory::~Memory() = default;
Memory::Memory(Memory&&) noexcept = default;
Memory& Memory::operator=(Memory&&) noexcept = default;

void Memory::load_file(const std::string& path) { load_text(core::read_text_file(path), path); }

void Memory::load_text(const std::string& text, const std::string& file) {
  if (text.size() > max_text_bytes) {
    throw core::InputError({file, 0, 0}, fmt::format("LTM file of {} bytes: larger than the {} MiB this reader accepts",
                                                     text.size(), max_text_bytes >> 20));
  }
  core::check_text(text, file);  // REP_UTF8 below: other bytes would become other characters
  if (std::optional<core::SourceLocation> where = detail::first_bracket_deeper_than(text, file, max_nesting)) {
    throw core::InputError(*where, fmt::format("nesting deeper than {} levels", max_nesting));
  }
  const std::string readable = detail::step_around_reader_buffer_growth(text, file);
  ensure_engine();
  Frame frame;
  term_t args = PL_new_term_refs(3);
  if (!PL_put_chars(args, PL_ATOM | REP_UTF8, state_->module.size(), state_->module.data()) ||
      !PL_put_chars(args + 1, PL_STRING | REP_UTF8, readable.size(), readable.data()) ||
      !PL_put_chars(args + 2, PL_ATOM | REP_UTF8, file.size(), file.data())) {
    // Left pending, the engine's exception would break the next query (this memory's destructor's).
    PL_clear_exception();
    throw std::runtime_error("ltm: cannot pass the LTM text to Prolog");
  }
  Query query("saphari_ltm", "ltm_load_text", 3, args);
  if (query.next()) return;
  term_t error = query.exception();
  if (error == 0) throw std::logic_error("ltm: the LTM loader failed");
  atom_t name = 0;
  std::size_t arity = 0;
  if (PL_get_name_arity(error, &name, &arity) && atom_name(name) == "ltm_error" && arity == 3) {
    throw core::InputError({file, get_uint(error, 1), get_uint(error, 2)}, get_text(error, 3));
  }
  throw core::InputError({file, 0, 0}, text_of(error, CVT_WRITEQ));
}

namespace {

struct Solution {
  Term list;
  core::SourceLocation location;
  Term instance;  // the query's instance as the solution bound it
};

// Every solution of Module:Name(Instance, List, Names, Pos), the strings of List with their names substituted.
// `clause_names`: the clause's own variables get their names as written (for messages about a clause as written;
// a query's answers keep fresh names, which cannot clash with the instance's).
std::vector<Solution> solve(const std::string& module, const char* name, const Term& instance,
                            const std::string& query_text, bool first_only, bool clause_names = false) {
  ensure_engine();
  Frame frame;
  term_t args = PL_new_term_refs(4);
  std::map<std::string, term_t> variables;
  if (!PL_put_term(args, to_prolog(instance, variables))) throw std::runtime_error("ltm: cannot build the query");
  std::vector<Solution> solutions;
  Query query(module.c_str(), name, 4, args);
  while (query.next()) {
    Naming naming;
    for (const auto& [variable_name, term] : variables) naming.add(term, variable_name);
    if (clause_names) {
      term_t list = PL_copy_term_ref(args + 2);
      term_t head = PL_new_term_ref();
      term_t value = PL_new_term_ref();
      while (PL_get_list(list, head, list)) {
        if (PL_get_arg(2, head, value) && PL_is_variable(value)) naming.add(PL_copy_term_ref(value), get_text(head, 1));
      }
    }
    Solution solution{to_term(args + 1, naming), location_of(args + 3), to_term(args, naming)};
    std::map<std::string, Term> names;
    term_t list = PL_copy_term_ref(args + 2);
    term_t head = PL_new_term_ref();
    term_t value = PL_new_term_ref();
    while (PL_get_list(list, head, list)) {
      if (PL_get_arg(2, head, value)) names.emplace(get_text(head, 1), to_term(value, naming));
    }
    substitute_strings(solution.list, names);
    solutions.push_back(std::move(solution));
    if (first_only) return solutions;
  }
  term_t error = query.exception();
  if (error == 0) return solutions;
  atom_t functor = 0;
  std::size_t arity = 0;
  if (PL_get_name_arity(error, &functor, &arity) && atom_name(functor) == "ltm_clause_error" && arity == 2) {
    throw core::InputError(location_of(arg_of(error, 1)), query_text + ": " + get_text(error, 2));
  }
  throw core::InputError({}, query_text + ": " + text_of(error, CVT_WRITEQ));
}

[[noreturn]] void malformed(const Solution& solution, const std::string& query_text, const std::string& what) {
  throw core::InputError(solution.location, fmt::format("{}: {}, in {}", query_text, what, solution.list.to_text()));
}

}  // namespace

namespace {

// The sub-schemata lists of schema/2 or method/3 solutions.
std::vector<std::vector<SubSchema>> sub_schemata(const std::vector<Solution>& solutions,
                                                 const std::string& query_text) {
  std::vector<std::vector<SubSchema>> result;
  for (const Solution& solution : solutions) {
    auto elements = solution.list.list_elements();
    if (!elements) malformed(solution, query_text, "the sub-schemata are not a list");
    std::vector<SubSchema> subs;
    for (std::size_t i = 0; i < elements->size(); ++i) {
      auto parts = (*elements)[i].list_elements();
      std::string which = fmt::format("sub-schema {}", i + 1);
      if (!parts || parts->size() != 3) malformed(solution, query_text, which + " is not [Name,Emphasis,Releaser]");
      SubSchema sub;
      sub.schema = (*parts)[0];
      sub.location = solution.location;
      const Term& emphasis = (*parts)[1];
      if (emphasis.kind == Term::Kind::Integer) {
        sub.emphasis = static_cast<double>(emphasis.integer);
      } else if (emphasis.kind == Term::Kind::Float) {
        sub.emphasis = emphasis.real;
      } else {
        malformed(solution, query_text, "the emphasis of " + which + " is not a number");
      }
      auto releaser = (*parts)[2].list_elements();
      if (!releaser) malformed(solution, query_text, "the releaser of " + which + " is not a list");
      sub.releaser = std::move(*releaser);
      subs.push_back(std::move(sub));
    }
    result.push_back(std::move(subs));
  }
  return result;
}

}  // namespace

std::vector<std::vector<SubSchema>> Memory::schemata(const Term& instance) const {
  const std::string query_text = "schema(" + instance.to_text() + ",_)";
  return sub_schemata(solve(state_->module, "$ltm_schema", instance, query_text, false), query_text);
}

std::vector<std::vector<SubSchema>> Memory::method_schemata(const std::string& method, const Term& instance) const {
  const Term name = Term::atom(method);
  const std::string query_text = "method(" + name.to_text() + "," + instance.to_text() + ",_)";
  return sub_schemata(
      solve(state_->module, "$ltm_method_head", Term::compound("-", {name, instance}), query_text, false), query_text);
}

bool Memory::has_schema(const Term& instance) const {
  for (const char* kind : {"schema", "method"}) {
    const Term pattern = Term::compound("-", {Term::atom(kind), instance});
    if (!solve(state_->module, "$ltm_head", pattern, "schema(" + instance.to_text() + ",_)", true).empty()) return true;
  }
  return false;
}

std::vector<ClauseHead> Memory::clause_heads() const {
  const Term pattern = Term::compound("-", {Term::variable("Kind"), Term::variable("Instance")});
  std::vector<ClauseHead> heads;
  for (const Solution& solution : solve(state_->module, "$ltm_head", pattern, "the LTM's clauses", false, true)) {
    const std::string& kind = solution.instance.args[0].name;
    ClauseHead head;
    head.kind = kind == "goal"     ? ClauseHead::Kind::Goal
                : kind == "method" ? ClauseHead::Kind::Method
                                   : ClauseHead::Kind::Schema;
    head.instance = solution.instance.args[1];
    head.location = solution.location;
    auto elements = solution.list.list_elements();
    if (!elements) continue;  // not a list: the query that reads it says so
    if (head.kind == ClauseHead::Kind::Goal) {
      head.goal = std::move(*elements);
    } else {
      for (const Term& element : *elements) {
        auto parts = element.list_elements();
        head.releasers.push_back(parts && parts->size() == 3 ? (*parts)[2].list_elements().value_or(std::vector<Term>{})
                                                             : std::vector<Term>{});
        head.subschemata.push_back(parts && !parts->empty() ? (*parts)[0] : element);
      }
    }
    heads.push_back(std::move(head));
  }
  return heads;
}

std::optional<std::vector<Term>> Memory::goal(const Term& instance) const {
  core::SourceLocation where;
  return goal(instance, where);
}

std::optional<std::vector<Term>> Memory::goal(const Term& instance, core::SourceLocation& where) const {
  const std::string query_text = "goal(" + instance.to_text() + ",_)";
  std::vector<Solution> solutions = solve(state_->module, "$ltm_goal", instance, query_text, true);
  if (solutions.empty()) return std::nullopt;
  where = solutions.front().location;
  auto elements = solutions.front().list.list_elements();
  if (!elements) malformed(solutions.front(), query_text, "the goal is not a list");
  return elements;
}

}  // namespace saphari::ltm

namespace saphari::ltm {

bool Memory::primitive(const Term& instance) const {
  ensure_engine();
  Frame frame;
  term_t args = PL_new_term_refs(2);
  std::map<std::string, term_t> variables;
  if (!PL_put_chars(args, PL_ATOM | REP_UTF8, state_->module.size(), state_->module.data()) ||
      !PL_put_term(args + 1, to_prolog(instance, variables))) {
    throw std::runtime_error("ltm: cannot build the query");
  }
  Query query("saphari_ltm", "ltm_primitive", 2, args);
  if (query.next()) return true;
  term_t error = query.exception();
  if (error == 0) return false;
  const std::string query_text = "primitive(" + instance.to_text() + ")";
  if (PL_is_functor(error, PL_new_functor(PL_new_atom("ltm_clause_error"), 2))) {
    throw core::InputError({}, query_text + ": " + get_text(error, 2));
  }
  throw core::InputError({}, query_text + ": " + text_of(error, CVT_WRITEQ));
}

void Memory::set_facts(const std::string& name, std::size_t arity, const std::vector<Term>& facts) {
  for (const Term& fact : facts) {
    std::size_t fact_arity = fact.kind == Term::Kind::Compound ? fact.args.size() : 0;
    bool named = fact.kind == Term::Kind::Compound || fact.kind == Term::Kind::Atom;
    if (!named || fact.name != name || fact_arity != arity) {
      throw std::invalid_argument("ltm: " + fact.to_text() + " is no " + name + "/" + std::to_string(arity) + " fact");
    }
  }
  ensure_engine();
  Frame frame;
  term_t args = PL_new_term_refs(4);
  std::map<std::string, term_t> variables;
  if (!PL_put_chars(args, PL_ATOM | REP_UTF8, state_->module.size(), state_->module.data()) ||
      !PL_put_chars(args + 1, PL_ATOM | REP_UTF8, name.size(), name.data()) ||
      !PL_put_int64(args + 2, static_cast<std::int64_t>(arity)) ||
      !PL_put_term(args + 3, to_prolog(Term::list(facts), variables))) {
    throw std::runtime_error("ltm: cannot build the facts");
  }
  Query query("saphari_ltm", "ltm_set_facts", 4, args);
  if (!query.next()) throw std::runtime_error("ltm: cannot assert the " + name + " facts");
}

std::vector<Term> Memory::find_all(const Term& goal) const {
  ensure_engine();
  Frame frame;
  term_t args = PL_new_term_refs(3);
  std::map<std::string, term_t> variables;
  if (!PL_put_chars(args, PL_ATOM | REP_UTF8, state_->module.size(), state_->module.data()) ||
      !PL_put_term(args + 1, to_prolog(goal, variables))) {
    throw std::runtime_error("ltm: cannot build the query");
  }
  Query query("saphari_ltm", "ltm_find_all", 3, args);
  if (!query.next()) {
    term_t error = query.exception();
    const std::string query_text = goal.to_text();
    if (error != 0 && PL_is_functor(error, PL_new_functor(PL_new_atom("ltm_clause_error"), 2))) {
      throw core::InputError(location_of(arg_of(error, 1)), query_text + ": " + get_text(error, 2));
    }
    throw core::InputError({}, query_text + ": " + (error != 0 ? text_of(error, CVT_WRITEQ) : "failed"));
  }
  Naming naming;
  for (const auto& [variable_name, term] : variables) naming.add(term, variable_name);
  Term list = to_term(args + 2, naming);
  std::optional<std::vector<Term>> elements = list.list_elements();
  return elements ? *elements : std::vector<Term>{};
}

}  // namespace saphari::ltm
