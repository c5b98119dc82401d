// The energy guard (core/Stability.hpp, EnergyCreation): energy created from nothing stops a run,
// energy given by a load or lost outside the ledger does not.
#include "core/Stability.hpp"
#include <catch2/catch.hpp>

using namespace spall;

namespace {
EnergyLedger ledger(double kinetic, double external) {
  EnergyLedger l;
  l.potential["kinetic"] = kinetic;
  l.externalWork["external"] = external;
  return l;
}
} // namespace

TEST_CASE("energy created beyond what the run was given is caught, within it is not") {
  EnergyCreation e;
  e.start(ledger(1.0, 0.0), 0.0);
  CHECK_FALSE(e.check(ledger(1.9, 0.0))); // balance +0.9 J of the 1 J given
  CHECK(e.check(ledger(2.1, 0.0)));       // +1.1 J: more than was given
  CHECK(e.created() == 2.1 - 1.0);
  CHECK(e.given() == 1.0);
}

TEST_CASE("work done by a load raises the allowance; its largest value counts") {
  EnergyCreation e;
  e.start(ledger(0.0, 0.0), 0.0);
  // A load did 5 J, all of it now kinetic: balance 0, nothing created.
  CHECK_FALSE(e.check(ledger(5.0, 5.0)));
  // The load gave 2 J back (unloading): its largest |work| so far, 5 J, is what the run was given.
  CHECK_FALSE(e.check(ledger(7.0, 3.0))); // balance +4 J < 5 J
  CHECK(e.given() == 5.0);
  CHECK(e.check(ledger(9.0, 3.0))); // +6 J > 5 J
}

TEST_CASE("a block at rest: its rounding noise stays below the elastic energy floor") {
  EnergyCreation e;
  e.start(ledger(1e-37, 0.0), 1e-9); // a floor of 1e-18 J
  CHECK_FALSE(e.check(ledger(2e-35, 0.0)));
  CHECK(e.check(ledger(1e-17, 0.0)));
}

TEST_CASE("energy lost outside the ledger (a fall of the balance) never stops a run") {
  EnergyCreation e;
  e.start(ledger(1.0, 0.0), 0.0);
  CHECK_FALSE(e.check(ledger(1e-30, 0.0)));
  CHECK(e.created() < 0);
}
