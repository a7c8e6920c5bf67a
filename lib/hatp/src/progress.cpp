#include "saphari/hatp/progress.hpp"

#include <fmt/format.h>

#include "saphari/plan/writer.hpp"

namespace saphari::hatp {

std::string progress_text(const SearchProgress& p) {
  std::string text =
      fmt::format("hatp-plan: {:.0f} s, {} nodes expanded, {} generated", p.seconds, p.expanded, p.generated);
  if (p.best_cost) text += ", best cost " + plan::format_number(*p.best_cost);
  return text;
}

void ProgressLine::update(const std::string& text) {
  std::string line(1, '\r');
  line += text;
  if (text.size() < width_) line.append(width_ - text.size(), ' ');
  width_ = text.size();
  out_ << line << std::flush;
}

void ProgressLine::clear() {
  if (width_ == 0) return;
  out_ << '\r' << std::string(width_, ' ') << '\r' << std::flush;
  width_ = 0;
}

}  // namespace saphari::hatp
