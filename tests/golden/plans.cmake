# The golden plans: hatp-plan's output for the project's own problems, byte for byte. Each entry is
# NAME|DOMAIN|PROBLEM|FLAGS (flags separated by ';' in CMake, by spaces here). scripts/regenerate-golden.sh reads
# this list and rewrites tests/golden/plans/NAME.plan; review its diff before committing it.
set(SAPHARI_GOLDEN_PLANS
  "airbus-p1-optimal|domains/airbus/domain.hddl|problems/airbus/p1.hddl|--mode optimal"
  "airbus-p2-optimal|domains/airbus/domain.hddl|problems/airbus/p2.hddl|--mode optimal"
  "airbus-p3-optimal|domains/airbus/domain.hddl|problems/airbus/p3.hddl|--mode optimal"
  "airbus-p4-optimal|domains/airbus/domain.hddl|problems/airbus/p4.hddl|--mode optimal"
  "airbus-p1-beliefs-optimal|domains/airbus/domain.hddl|problems/airbus/p1-beliefs.hddl|--mode optimal"
  "airbus-p1-beliefs-no-beliefs|domains/airbus/domain.hddl|problems/airbus/p1-beliefs.hddl|--mode optimal --no-beliefs"
  "airbus-p3-first|domains/airbus/domain.hddl|problems/airbus/p3.hddl|--mode first"
  "airbus-p3-optimal-json|domains/airbus/domain.hddl|problems/airbus/p3.hddl|--mode optimal --format json"
  "pick-carry-place-red|domains/pick-carry-place/domain.hddl|problems/pick-carry-place/red.hddl|--mode optimal"
  "pick-carry-place-blue|domains/pick-carry-place/domain.hddl|problems/pick-carry-place/blue.hddl|--mode optimal"
  "pick-carry-place-both|domains/pick-carry-place/domain.hddl|problems/pick-carry-place/both.hddl|--mode optimal"
  "transport-mini-p03|domains/transport-mini/domain.hddl|problems/transport-mini/p03.hddl|--mode first")
