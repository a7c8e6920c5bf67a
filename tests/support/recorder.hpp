#pragma once
// The events of a trial as the executive gives them, for the tests that assert on them (tests/unit/wm).

#include <string>
#include <variant>
#include <vector>

#include "saphari/trace/writer.hpp"
#include "saphari/wm/executive.hpp"

namespace saphari::test {

class Recorder : public wm::Observer {
 public:
  void event(const trace::Event& e) override {
    events.push_back(e);
    lines.push_back(trace::to_line(e));
  }
  /// Every event of type E, in order.
  template <typename E>
  std::vector<E> all() const {
    std::vector<E> out;
    for (const trace::Event& e : events) {
      if (const E* x = std::get_if<E>(&e)) out.push_back(*x);
    }
    return out;
  }
  std::vector<trace::Event> events;
  std::vector<std::string> lines;  ///< each event as the trace writes it
};

}  // namespace saphari::test
