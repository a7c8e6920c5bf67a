// pomdp::read_cassandra on arbitrary bytes, as dialogue-solve reads a .pomdp model (with and without a finite
// horizon, which decides whether `discount: 1` is allowed). A model read is written by write_cassandra, which
// the header promises reads back to the same model: the second writing must equal the first.
#include <sstream>

#include "fuzz_input.hpp"
#include "saphari/pomdp/cassandra.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace saphari;
  // The last byte chooses the option, so that both ways of reading see every kind of input.
  bool finite_horizon = size > 0 && (data[size - 1] & 1) != 0;
  std::istringstream in{std::string(fuzz::text_of(data, size))};
  pomdp::CassandraResult result;
  try {
    result = pomdp::read_cassandra(in, "fuzz.pomdp", {.finite_horizon = finite_horizon});
  } catch (const core::InputError& error) {
    fuzz::check_located(error, "fuzz.pomdp");
    return 0;
  }
  std::ostringstream first;
  pomdp::write_cassandra(first, result.model);
  std::istringstream again{first.str()};
  std::ostringstream second;
  try {
    pomdp::write_cassandra(second, pomdp::read_cassandra(again, "written.pomdp", {.finite_horizon = true}).model);
  } catch (const core::InputError& error) {
    fuzz::disagree("write_cassandra's output does not read back: " + core::format(error.diagnostic()));
  }
  if (first.str() != second.str()) fuzz::disagree("write_cassandra's output reads back as another model");
  return 0;
}
