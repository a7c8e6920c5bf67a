#pragma once
/// The HDDL reader: domain and problem files of the IPC hierarchical tracks into the lifted model.
///
/// Reads what the total-order competition domains use: `:typing` (hierarchies, `either`), constants,
/// negative preconditions, equality, `forall`/`exists`/`or`/`imply` in preconditions, conditional and universal
/// effects, method preconditions and `:constraints` (`=`, `not =`, `sortof`), `:ordered-subtasks`,
/// `:subtasks`/`:tasks` with `:ordering`, the `:htn` section and an optional `:goal`. Keywords are matched
/// without regard to case; names are kept exactly as written.
///
/// It also reads the HATP extensions (man/saphari-formats.5): `:action-costs`, static `:functions` and their
/// values `(= (f a b) 3.5)` in `:init`, the type `agent` and an action's `:actors`, `(increase (total-cost) EXPR)`
/// as an action's cost, `:duration EXPR`, and `(:social-rule ...)` sections.
///
/// Every error throws core::InputError with the file, line and column of the offending token, e.g.
/// `p01.hddl:12:5: error: unknown object 'truck9'`. The text must be UTF-8 without NUL bytes (core::check_text); a
/// byte-order mark at its start is skipped, taking no column. A missing ')' is reported at the '(' of the list
/// that the indentation of the following lines shows unclosed, with a note at the first such line, when the
/// indentation tells; otherwise at the outermost list left open, as matching alone gives.

#include <string>
#include <string_view>

#include "saphari/htn/model.hpp"

namespace saphari::htn {

/// Reads a domain. `file` names it in diagnostics. Throws core::InputError.
Domain read_domain(std::string_view text, const std::string& file);

/// Reads a problem for `domain`. Throws core::InputError, also when the problem names another domain.
Problem read_problem(std::string_view text, const std::string& file, const Domain& domain);

/// Reads both files from disk (see core::read_text_file).
Domain read_domain_file(const std::string& path);
Problem read_problem_file(const std::string& path, const Domain& domain);

}  // namespace saphari::htn
