#include "saphari/trace/events.hpp"

#include <cmath>

#include "fields.hpp"

namespace saphari::trace {

double round6(double x) {
  // From 1e15 on every double is a whole number, and x * 1e6 could overflow; NaN and infinities pass through.
  if (!(std::fabs(x) < 1e15)) return x;
  // + 0.0 turns -0 into 0, so that no trace ever shows "-0".
  return std::round(x * 1e6) / 1e6 + 0.0;
}

const char* event_name(const Event& event) {
  return std::visit([](const auto& e) { return detail::event_name_of<std::decay_t<decltype(e)>>(); }, event);
}

}  // namespace saphari::trace
