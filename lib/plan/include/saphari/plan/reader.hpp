#pragma once
/// The plan reader: native, JSON and IPC plans into the plan model, the format detected from the text.
///
/// A text whose first line is a `saphari-plan` header is native, or IPC when the first line after the header
/// (blank lines and `;;` comments aside) is `==>`; a text that starts with `{` (or `[`) is JSON; anything else is
/// searched for an IPC block, a line `==>` up to a line `<==`, and the lines outside it are ignored (planners
/// print logs around it). Header versions above plan_format_version are refused, as are `key=value`
/// attributes on version 1 action lines and unknown keys in JSON.
///
/// The reader checks the form, not the content: ids are numbers, unique across actions and decompositions,
/// and every id in `root` or in a subtask list names an action or a decomposition. Whether the plan solves
/// a problem is for validator.hpp. Every error throws core::InputError with file, line and column, e.g.
/// `p01.plan:12:27: error: unknown subtask id 17`, whatever the bytes; bytes that are not UTF-8 text are one
/// (core::check_text).
///
///     plan::Plan plan = plan::read_plan_file("p01.plan");

#include <optional>
#include <string>
#include <string_view>

#include "saphari/plan/plan.hpp"
#include "saphari/plan/writer.hpp"

namespace saphari::plan {

/// The format read_plan would read `text` as; nullopt when it holds no plan at all.
std::optional<PlanFormat> detect_plan_format(std::string_view text);

/// Reads a plan in any of the three formats. `file` names it in diagnostics and in the plan's locations.
/// Throws core::InputError.
Plan read_plan(std::string_view text, const std::string& file);

/// Reads a plan file ("-" is standard input; see core::read_text_file). Throws core::InputError.
Plan read_plan_file(const std::string& path);

}  // namespace saphari::plan
