#include "engines/BondForce.hpp"
#include "core/CentralForces.hpp"
#include "core/Error.hpp"
#include "core/Json.hpp"
#include "core/Parallel.hpp"
#include "core/Registry.hpp"
#include "core/Scene.hpp"
#include "core/VectorClones.hpp"
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <tbb/parallel_invoke.h>
#include <tuple>

namespace spall {

namespace {
const char* readingName(BondReading r) {
  switch (r) {
  case BondReading::PairDistance:
    return "pair_distance";
  case BondReading::Atomic:
    return "atomic";
  case BondReading::DeltaLiteral:
    return "delta_literal";
  }
  return "";
}

// Lattice class of a bond from b0 / (r_i + r_j): 1 face, sqrt 2 edge, sqrt 3 corner.
const char* bondClass(double b0, double diameter) {
  const double q = b0 * b0 / (diameter * diameter);
  const long n = std::lround(q);
  if (n >= 1 && n <= 3 && std::abs(q - n) < 1e-6)
    return n == 1 ? "face" : n == 2 ? "edge" : "corner";
  return "other";
}

// Refuses a law the doubles cannot carry (at setup, instead of a run that stops unstable or breaks
// every bond at once): a constant past their range, or a rupture stretch below 1e-8 of the bond's
// length. u = |d| - b0 is a difference of positions that carry 16 digits, so such a delta keeps
// fewer than 8 digits of the sine law, and none far below. For pair_distance (eq. 4.12) that
// is E above pi^2 gamma / (2 b0 1e-16), 6e23 Pa for YSZ at b0 = 116 nm (no solid is stiffer
// than 1.2e12 Pa); a very stiff tool has no bonds and is not concerned.
void refuseUnresolvable(const BondLaw& l, double b0, std::int32_t id, const Material& m) {
  const bool finite = std::isfinite(l.aSigma) && std::isfinite(l.delta) && std::isfinite(l.k0);
  if (finite && l.delta >= 1e-8 * b0) return;
  std::ostringstream o;
  o << "bond_force: the bonds of material " << id << " (" << m.name << ") of length " << b0
    << " m have ";
  if (!finite)
    o << "constants beyond the range of doubles (A_B sigma* = " << l.aSigma
      << " N, delta = " << l.delta << " m, k0 = " << l.k0 << " N/m)";
  else
    o << "a rupture stretch delta = " << l.delta
      << " m, below 1e-8 of their length (the positions cannot resolve it)";
  o << ": check material." << id << ".E, gamma and lambda (docs/model.md §3)";
  throw ConfigError(o.str());
}
} // namespace

BondForce::BondForce(Params& p) {
  const auto l = p.choice(
      "lambda", "pair_distance", {"pair_distance", "atomic", "delta_literal"},
      "reading of the bond constants (docs/model.md §3): pair_distance = eqs. 4.11-4.12 with each "
      "bond's "
      "own b0 (k0 = A_B E / b0); atomic = with the material's lambda (0.52 nm); delta_literal = "
      "delta = lambda, sigma* = pi gamma / (2 delta) (eq. 4.10; eq. 4.9 does not hold then)");
  reading_ = l == "atomic"          ? BondReading::Atomic
             : l == "delta_literal" ? BondReading::DeltaLiteral
                                    : BondReading::PairDistance;
}

void BondForce::addLatticeRun(const Bonds& b, std::size_t first, std::size_t end,
                              const std::vector<std::uint32_t>& lawOf) {
  if (first == end) return;
  const std::size_t offset = lawTable_.size();
  if (b.b0.indexed()) {
    constexpr std::uint32_t kNone = ~0u;
    lawTable_.resize(offset + b.b0.entries(), kNone);
    bool oneLaw = true;
    for (std::size_t k = first; k < end && oneLaw; ++k) {
      std::uint32_t& l = lawTable_[offset + b.b0.entry(k)];
      oneLaw = l == kNone || l == lawOf[k];
      l = lawOf[k];
    }
    if (oneLaw) return runs_.push_back({first, false, true, offset});
    lawTable_.resize(offset);
  }
  runs_.push_back({first, false, false, offset});
  lawTable_.insert(lawTable_.end(), lawOf.begin() + static_cast<std::ptrdiff_t>(first),
                   lawOf.begin() + static_cast<std::ptrdiff_t>(end));
}

const BondForce::LawRun& BondForce::runOf(std::size_t bond) const {
  return *(std::upper_bound(runs_.begin(), runs_.end(), bond,
                            [](std::size_t k, const LawRun& r) { return k < r.first; }) -
           1);
}

template <class F> void BondForce::forEachLaw(F f) const {
  for (std::size_t r = 0; r < runs_.size(); ++r) {
    const std::size_t end = r + 1 < runs_.size() ? runs_[r + 1].first : bonds_->size();
    for (std::size_t k = runs_[r].first; k < end; ++k) f(k, lawIn(runs_[r], k));
  }
}

void BondForce::setup(Scene& s) {
  const Bonds& b = s.bonds;
  const Bodies& bd = s.bodies;
  std::map<std::tuple<double, double, double, double>, std::uint32_t> index;
  laws_.clear();
  std::vector<std::uint32_t> lawOf(b.size()); // while the paths are set up; then runs_
  for (std::size_t k = 0; k < b.size(); ++k) {
    const double diameter = bd.r[b.i[k]] + bd.r[b.j[k]]; // A_B = (2R)^2 for equal spheres
    const double area = diameter * diameter;
    // A bond between two materials takes the weaker one (lower sigma*): the interface fails first.
    const Material& mi = s.material(bd.material[b.i[k]]);
    const Material& mj = s.material(bd.material[b.j[k]]);
    const BondLaw li = bondLawFor(reading_, area, mi, b.b0[k]);
    const BondLaw lj = bondLawFor(reading_, area, mj, b.b0[k]);
    const bool iWeaker = li.aSigma <= lj.aSigma;
    const BondLaw& weaker = iWeaker ? li : lj;
    const std::int32_t id = bd.material[iWeaker ? b.i[k] : b.j[k]];
    refuseUnresolvable(weaker, b.b0[k], id, s.material(id));
    const auto key = std::make_tuple(area, weaker.aSigma, weaker.delta, weaker.k0);
    auto [it, fresh] = index.emplace(key, static_cast<std::uint32_t>(laws_.size()));
    if (fresh) laws_.push_back(weaker);
    lawOf[k] = it->second;
  }
  bonds_ = &b;
  // Lattice blocks go per site where their bonds are still as built; the rest stays general.
  blocks_.clear();
  std::vector<std::uint8_t> onLattice(b.size(), 0);
  for (const BondLattice& block : b.lattices) {
    LatticeBonds lb;
    if (!lb.setup(s, block, lawOf, laws_)) continue;
    std::fill(onLattice.begin() + static_cast<std::ptrdiff_t>(lb.firstBond()),
              onLattice.begin() + static_cast<std::ptrdiff_t>(lb.endBond()), 1);
    blocks_.push_back(std::move(lb));
  }
  general_.clear(), gi_.clear(), gj_.clear(), gb0_.clear(), gLaw_.clear();
  runs_.clear(), lawTable_.clear();
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (onLattice[k]) continue;
    if (k == 0 || onLattice[k - 1]) runs_.push_back({k, true, false, general_.size()});
    general_.push_back(static_cast<std::uint32_t>(k));
    gi_.push_back(b.i[k]), gj_.push_back(b.j[k]), gb0_.push_back(b.b0[k]);
    gLaw_.push_back(lawOf[k]);
  }
  general_.shrink_to_fit(), gi_.shrink_to_fit(), gj_.shrink_to_fit(), gb0_.shrink_to_fit();
  gLaw_.shrink_to_fit();
  for (const auto& lb : blocks_) addLatticeRun(b, lb.firstBond(), lb.endBond(), lawOf);
  std::sort(runs_.begin(), runs_.end(),
            [](const LawRun& a, const LawRun& c) { return a.first < c.first; });
  runs_.shrink_to_fit(), lawTable_.shrink_to_fit();
  coef_.assign(general_.size(), 0.0);
  byBody_ = Csr{};
  if (!general_.empty()) byBody_.build(bd.size(), gi_, gj_);
  broken_ = b.countBroken();
  fractureEnergy_ = 0;
  forEachLaw([&](std::size_t k, const BondLaw& l) {
    if (!b.intact[k]) fractureEnergy_ += l.ruptureEnergy();
  });
  passFaceContacts(s);
}

bool BondForce::takeFaceContacts(const Scene& s, ContactLawOf lawOf) {
  if (contactLawOf_) return false;
  contactLawOf_ = std::move(lawOf);
  passFaceContacts(s);
  return true;
}

// Only blocks of one radius and material: one law for the block, the pair law HertzLaw computes.
void BondForce::passFaceContacts(const Scene& s) {
  if (!contactLawOf_) return;
  const Bodies& bd = s.bodies;
  for (auto& lb : blocks_) {
    const Index first = lb.firstBody(), end = first + static_cast<Index>(lb.bodies());
    bool uniform = true;
    for (Index n = first; n < end && uniform; ++n)
      uniform = bd.r[n] == bd.r[first] && bd.material[n] == bd.material[first];
    if (uniform && first < end) lb.takeFaceContacts(contactLawOf_(first, first));
  }
}

bool BondForce::takesContact(Index i, Index j) const {
  return std::any_of(blocks_.begin(), blocks_.end(),
                     [&](const LatticeBonds& lb) { return lb.takesContact(i, j); });
}

std::size_t BondForce::latticeBonds() const {
  std::size_t n = 0;
  for (const auto& lb : blocks_) n += lb.endBond() - lb.firstBond();
  return n;
}

std::size_t BondForce::memoryBytes() const {
  std::size_t n =
      sizeof(BondLaw) * laws_.capacity() + sizeof(LawRun) * runs_.capacity() +
      4 * (lawTable_.capacity() + general_.capacity() + gi_.capacity() + gj_.capacity() +
           gLaw_.capacity() + byBody_.start.capacity() + byBody_.entry.capacity()) +
      8 * (coef_.capacity() + gb0_.capacity());
  for (const auto& lb : blocks_) n += lb.memoryBytes();
  return n;
}

void BondForce::readIntact(const Scene& s) {
  for (auto& lb : blocks_) lb.readIntact(s.bonds);
}

void BondForce::restoreState(StateReader& r) {
  r.get(broken_, fractureEnergy_);
  for (auto& lb : blocks_) lb.readIntact(*bonds_); // the checkpoint's bond flags
}

namespace {
// coef[c] = intact F(u) / |d| for the general bonds k = general[c] of length b0[c] and law
// laws[law[c]] between bi[c] and bj[c], c in [begin, end): the force on bi[c] is coef[c] (x_j -
// x_i), on bj[c] its opposite. A free function over restrict pointers with int offsets into the
// flat positions, kept out of line and cloned per vector width (core/VectorClones.hpp). g++ 12 does
// not vectorise it
// (-fopt-info-vec-missed: "no vectype" for the per-bond law and intact loads): the lattice path
// is the fast one.
[[gnu::noinline, SPALL_VECTOR_CLONES]] void
bondCoefficients(std::size_t begin, std::size_t end, const std::uint32_t* __restrict general,
                 const double* __restrict x, const Index* __restrict bi, const Index* __restrict bj,
                 const double* __restrict b0, const std::uint8_t* __restrict intact,
                 const std::uint32_t* __restrict law, const BondLaw* __restrict laws,
                 double* __restrict coef) {
  for (std::size_t c = begin; c < end; ++c) {
    const std::uint32_t k = general[c];
    const Index i = 3 * bi[c], j = 3 * bj[c];
    const double len = bondLength(x[j] - x[i], x[j + 1] - x[i + 1], x[j + 2] - x[i + 2]);
    // eq. 4.7: u = |xj - xi| - b0; a broken bond: 0 (a bit select, branch-free)
    coef[c] = blend(intact[k] != 0, laws[law[c]].force(len - b0[c]), 0.0) / len;
  }
}
} // namespace

void BondForce::addForces(const Scene& s, const State& st, Vec3* f) {
  for (auto& lb : blocks_) lb.addForces(st.x, f);
  if (general_.empty()) return;
  const double* x = st.x->data();
  parallelRanges(
      general_.size(),
      [&](std::size_t begin, std::size_t end) {
        bondCoefficients(begin, end, general_.data(), x, gi_.data(), gj_.data(), gb0_.data(),
                         s.bonds.intact.data(), gLaw_.data(), laws_.data(), coef_.data());
      },
      4096);
  gatherCentralForces(byBody_, gi_.data(), gj_.data(), coef_.data(), st.x, f, s.bodies.size());
}

namespace {
// Commits the ruptures of the bonds k = bonds[e], e in [begin, end) (between bi[k] and bj[k]): the
// bond's flag cleared, event[e] logged with the midpoint at positions x. Over restrict pointers:
// as a lambda over the scene's vectors it reloaded them after every store.
void commitRuptures(std::size_t begin, std::size_t end, const std::uint32_t* __restrict bonds,
                    const Index* __restrict bi, const Index* __restrict bj,
                    const Vec3* __restrict x, std::uint8_t* __restrict intact,
                    RuptureEvent* __restrict event) {
  for (std::size_t e = begin; e < end; ++e) {
    const std::uint32_t k = bonds[e];
    intact[k] = 0;
    event[e] = RuptureEvent(k, 0.5 * (x[bi[k]] + x[bj[k]]), RuptureCause::Tension);
  }
}
} // namespace

void BondForce::step(Scene& s) {
  Bonds& b = s.bonds;
  const auto& x = s.bodies.x;
  // Ruptures in ascending bond order, one list per range: a lattice block finds its own on the
  // site grid if its pre-check finds one (clearing its bits), the other bonds are scanned in
  // parallel per chunk. Then they are committed in that order.
  std::vector<std::pair<std::size_t, LatticeBonds*>> blocks;
  for (auto& lb : blocks_) blocks.emplace_back(lb.firstBond(), &lb);
  std::sort(blocks.begin(), blocks.end());
  blocks.emplace_back(b.size(), nullptr);
  constexpr std::size_t chunk = 16384;
  std::vector<std::pair<std::size_t, std::size_t>> ranges;
  std::vector<LatticeBonds*> blockOf; // per range: its lattice block, or null (general bonds)
  std::size_t from = 0;
  for (const auto& [first, lb] : blocks) {
    for (; from < first; from += chunk) {
      ranges.emplace_back(from, std::min(first, from + chunk));
      blockOf.push_back(nullptr);
    }
    if (!lb) break;
    ranges.emplace_back(first, lb->endBond());
    blockOf.push_back(lb);
    from = lb->endBond();
  }
  std::vector<std::vector<std::uint32_t>> found(ranges.size());
  for (std::size_t c = 0; c < ranges.size(); ++c)
    if (blockOf[c] && blockOf[c]->anyPastDelta(x.data())) blockOf[c]->breakPastDelta(found[c]);
  parallelFor(
      ranges.size(),
      [&](std::size_t c) {
        if (blockOf[c]) return;
        const LawRun& run = runOf(ranges[c].first);
        for (std::size_t k = ranges[c].first; k < ranges[c].second; ++k) {
          const Vec3 d = x[b.j[k]] - x[b.i[k]];
          if (b.intact[k] && bondLength(d.x(), d.y(), d.z()) - b.b0[k] > lawIn(run, k).delta)
            found[c].push_back(static_cast<std::uint32_t>(k));
        }
      },
      1);
  // Committed in range order: the fracture energy summed serially (its rounding), the events
  // written in parallel, each at its place in the log (RuptureEvent() leaves them uninitialised).
  std::vector<std::uint32_t> all;
  for (auto& list : found)
    if (all.empty())
      all.swap(list); // usually the only list with ruptures: no copy
    else
      all.insert(all.end(), list.begin(), list.end());
  broken_ += all.size();
  RuptureEvent* events = s.ruptures.append(all.size(), s.stepIndex, s.time);
  // The serial sum (a chain of dependent additions, 15 % of a mass rupture's commit) beside the
  // events: it reads only the bond list and the laws.
  tbb::parallel_invoke([&] { fractureEnergy_ = addRuptureEnergies(fractureEnergy_, all, ranges); },
                       [&] {
                         parallelRanges(
                             all.size(),
                             [&](std::size_t begin, std::size_t end) {
                               commitRuptures(begin, end, all.data(), b.i.data(), b.j.data(),
                                              x.data(), b.intact.data(), events);
                             },
                             4096);
                       });
}

double BondForce::addRuptureEnergies(
    double sum, const std::vector<std::uint32_t>& bonds,
    const std::vector<std::pair<std::size_t, std::size_t>>& ranges) const {
  std::vector<double> energy; // per law
  for (const BondLaw& l : laws_) energy.push_back(l.ruptureEnergy());
  std::size_t e = 0;
  for (const auto& [first, end] : ranges) { // a range lies in one law run
    if (e == bonds.size()) break;           // (no bonds at all: no runs)
    const LawRun& run = runOf(first);
    for (; e < bonds.size() && bonds[e] < end; ++e) sum += energy[lawIndexIn(run, bonds[e])];
  }
  return sum;
}

void BondForce::addStiffness(const Scene& s, std::vector<double>& rowSum) const {
  const Bonds& b = s.bonds;
  const auto& m = s.bodies.m;
  forEachLaw([&](std::size_t k, const BondLaw& l) {
    if (!b.intact[k]) return;
    const double kk = l.k0, mi = m[b.i[k]], mj = m[b.j[k]], cross = kk / std::sqrt(mi * mj);
    rowSum[b.i[k]] += kk / mi + cross;
    rowSum[b.j[k]] += kk / mj + cross;
  });
}

void BondForce::reportEnergy(const Scene& s, EnergyLedger& l) const {
  const Bonds& b = s.bonds;
  const auto& x = s.bodies.x;
  double u = 0;
  forEachLaw([&](std::size_t k, const BondLaw& l) {
    if (b.intact[k]) u += l.energy((x[b.j[k]] - x[b.i[k]]).norm() - b.b0[k]);
  });
  l.potential["bond"] += u;
  l.dissipated["fracture"] += fractureEnergy_;
}

void BondForce::reportSummary(const Scene& s, std::map<std::string, std::string>& out) const {
  const Bonds& b = s.bonds;
  const Bodies& bd = s.bodies;
  out["bonds_total"] = std::to_string(b.size());
  out["bonds_broken"] = std::to_string(broken_);
  out["bond_lambda"] = json::quote(readingName(reading_));
  // One entry per bond class, bond area and material pair (face, edge, corner on a lattice), with
  // the law of its first bond: within a class b0 differs only by rounding.
  struct Group {
    std::size_t first, count;
  };
  std::map<std::tuple<std::string, double, std::int32_t, std::int32_t>, Group> groups;
  for (std::size_t k = 0; k < b.size(); ++k) {
    const double diameter = bd.r[b.i[k]] + bd.r[b.j[k]];
    const auto mi = bd.material[b.i[k]], mj = bd.material[b.j[k]];
    auto [it, fresh] = groups.emplace(std::make_tuple(std::string(bondClass(b.b0[k], diameter)),
                                                      diameter, std::min(mi, mj), std::max(mi, mj)),
                                      Group{k, 0});
    ++it->second.count;
  }
  std::vector<std::string> classes;
  for (const auto& [key, g] : groups) {
    const BondLaw& l = law(g.first);
    const double area = std::pow(std::get<1>(key), 2);
    classes.push_back(json::object({{"class", json::quote(std::get<0>(key))},
                                    {"bonds", std::to_string(g.count)},
                                    {"b0_m", json::number(b.b0[g.first])},
                                    {"area_m2", json::number(area)},
                                    {"sigma_star_Pa", json::number(l.aSigma / area)},
                                    {"delta_m", json::number(l.delta)},
                                    {"k0_N_per_m", json::number(l.k0)}}));
  }
  out["bond_classes"] = json::array(classes);
}

SPALL_REGISTER_ENGINE(BondForce, "bond_force",
                      "sine-law cohesive bonds with rupture (docs/model.md §3)");

} // namespace spall
