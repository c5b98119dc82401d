// BondLengths: every bond length comes back exactly as stored, through the table of distinct
// values (a lattice's three: 2 B per bond) and past it (more distinct lengths than the 16-bit index
// holds: plain doubles), also after a checkpoint round trip. StateIO reads back an empty vector.
#include "core/BondLengths.hpp"
#include "core/StateIO.hpp"
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

using namespace spall;

namespace {
bool sameAs(const BondLengths& l, const std::vector<double>& expected) {
  if (l.size() != expected.size()) return false;
  for (std::size_t k = 0; k < expected.size(); ++k)
    if (l[k] != expected[k]) return false;
  return true;
}
} // namespace

TEST_CASE("BondLengths: a lattice's three lengths, then more distinct ones than the index holds") {
  const double a = 116e-9, classes[3] = {a, a * std::sqrt(2.0), a * std::sqrt(3.0)};
  BondLengths l;
  std::vector<double> expected;
  for (int k = 0; k < 3000; ++k) expected.push_back(classes[k % 3]), l.push_back(expected.back());
  CHECK(sameAs(l, expected));
  CHECK(l.memoryBytes() < 3000 * sizeof(double));

  for (int k = 0; k < 70000; ++k)
    expected.push_back(a * (1 + 1e-7 * k)), l.push_back(expected.back());
  CHECK(sameAs(l, expected));

  StateWriter w;
  w.put(l);
  StateReader r(w.bytes().data(), w.bytes().size(), "test");
  BondLengths back;
  r.get(back);
  CHECK(r.atEnd());
  CHECK(sameAs(back, expected));
}

TEST_CASE("BondLengths: a restored table takes further lengths") {
  BondLengths l;
  l.push_back(1.0), l.push_back(2.0);
  StateWriter w;
  w.put(l);
  StateReader r(w.bytes().data(), w.bytes().size(), "test");
  BondLengths back;
  r.get(back);
  back.push_back(2.0), back.push_back(3.0);
  CHECK(sameAs(back, {1.0, 2.0, 2.0, 3.0}));
}

TEST_CASE("StateIO: empty vectors round-trip") {
  // An empty vector's data() is null: the reader must not hand it to memcpy (UBSan, .ci/run).
  StateWriter w;
  std::vector<double> empty, back{1.0};
  w.put(empty);
  StateReader r(w.bytes().data(), w.bytes().size(), "test");
  r.get(back);
  CHECK(r.atEnd());
  CHECK(back.empty());
}
