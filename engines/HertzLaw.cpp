#include "engines/HertzLaw.hpp"
#include "core/CentralForces.hpp"
#include "core/Error.hpp"
#include "core/Parallel.hpp"
#include "core/Registry.hpp"
#include "core/Scene.hpp"
#include "core/VectorClones.hpp"
#include "engines/BondForce.hpp"
#include "engines/BondLaw.hpp"
#include "engines/Collider.hpp"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

namespace spall {

HertzLaw::HertzLaw(Params& p)
    : stiffnessOverlap_(p.real("dt_overlap", 0.05, Range::positive(),
                               "overlap / R* assumed when bounding contact stiffness for the "
                               "critical time step [-]")),
      plastic_(p, [this](const Scene& s, std::size_t q) { return eStar(s, q); }) {}

void HertzLaw::setup(Scene& s) {
  if (!s.find<Collider>()) throw ConfigError("hertz_law needs a collider in engines.list");
  nMat_ = s.materials.size();
  eStarTable_.resize(nMat_ * nMat_);
  for (std::size_t a = 0; a < nMat_; ++a)
    for (std::size_t b = 0; b < nMat_; ++b) {
      const Material &ma = s.materials[a], &mb = s.materials[b];
      eStarTable_[a * nMat_ + b] = 1 / ((1 - ma.nu * ma.nu) / ma.E + (1 - mb.nu * mb.nu) / mb.E);
    }
  if (plastic_.enabled()) plastic_.setup(s);
  validity_ = HertzValidity();
  validity_.observe(s); // the initial state (the collider is set up before force engines)
  // The elastic law is the same in the lattice pass: the face contacts go there (any engine
  // order: the bond force passes them to the blocks it sets up later). The lattice pass evaluates
  // every face pair, listed or not, which is equivalent: a pair the collider leaves out was
  // farther than r_i + r_j + skin at the rebuild and the collider rebuilds once a body moved skin
  // / 2 (Collider.hpp), so it has no overlap and gets coefficient -0, as a listed pair without
  // overlap does (except within the one step after a body passed skin / 2: there the list would
  // miss a real contact, the lattice pass has it).
  // A second setup keeps what the first took (the bond force would refuse a second request but
  // keep giving its blocks the contacts).
  indexed_ = {-1, 0};
  auto* bf = s.find<BondForce>();
  if (faceTaker_ == bf) return;
  faceTaker_ = nullptr;
  if (!plastic_.enabled() && bf &&
      bf->takeFaceContacts(s, [this, &s](Index i, Index j) { return lawOf(s, i, j); }))
    faceTaker_ = bf;
}

void HertzLaw::finish(Scene&) {
  if (const auto w = validity_.warning()) std::fprintf(stderr, "%s\n", w->c_str());
}

void HertzLaw::reportSummary(const Scene&, std::map<std::string, std::string>& out) const {
  out["hertz_validity"] = validity_.summary();
  plastic_.reportSummary(out);
}

double HertzLaw::eStar(const Scene& s, Index i, Index j) const {
  const auto& mat = s.bodies.material;
  return eStarTable_[mat[i] * nMat_ + mat[j]];
}

double HertzLaw::eStar(const Scene& s, std::size_t p) const {
  return eStar(s, s.contacts.i[p], s.contacts.j[p]);
}

ContactLaw HertzLaw::lawOf(const Scene& s, Index i, Index j) const {
  const auto& b = s.bodies;
  const double ri = b.r[i], rj = b.r[j], rStar = ri * rj / (ri + rj);
  return {ri + rj, 4.0 / 3.0 * eStar(s, i, j) * std::sqrt(rStar)}; // eq. 4.6
}

namespace {
// coef[p] = -4/3 E* sqrt(R*) d^(3/2) / |x_j - x_i| for the pairs [begin, end), lawOf(p) the law of
// pair p: the force on i is coef[p] (x_j - x_i), on j its opposite.
template <class LawOf>
[[gnu::always_inline]] inline void hertzLoop(std::size_t begin, std::size_t end,
                                             const double* __restrict x, const Index* __restrict ci,
                                             const Index* __restrict cj, LawOf lawOf,
                                             double* __restrict coef) {
  for (std::size_t p = begin; p < end; ++p) {
    const Index i = 3 * ci[p], j = 3 * cj[p];
    const double dx = x[j] - x[i], dy = x[j + 1] - x[i + 1], dz = x[j + 2] - x[i + 2];
    const double dist = bondLength(dx, dy, dz); // the lattice pass's |d| (HertzContact.hpp)
    const ContactLaw l = lawOf(p);
    coef[p] = hertzCoefficient(dist, l.reach, l.coef);
  }
}

// hertzLoop over the laws by pair, or (lawOf null) the one law laws[0]. A free function over
// restrict pointers, like the bond pass, so that g++ vectorises it (out of line: inlined, the
// restricts are lost), at the CPU's width (core/VectorClones.hpp).
[[gnu::noinline, SPALL_VECTOR_CLONES]] void
hertzCoefficients(std::size_t begin, std::size_t end, const double* __restrict x,
                  const Index* __restrict ci, const Index* __restrict cj,
                  const std::uint32_t* __restrict lawOf, const ContactLaw* __restrict laws,
                  double* __restrict coef) {
  if (lawOf)
    hertzLoop(
        begin, end, x, ci, cj, [&](std::size_t p) { return laws[lawOf[p]]; }, coef);
  else
    hertzLoop(
        begin, end, x, ci, cj, [l = laws[0]](std::size_t) { return l; }, coef);
}
} // namespace

void HertzLaw::addForces(const Scene& s, const State& st, Vec3* f) {
  const auto& c = s.contacts;
  indexContacts(s);
  if (rest_.active) {
    fillHertzCoefficients(st, rest_.i, rest_.j, rest_.lawOf, rest_.coef);
    return rest_.gather.add(rest_.i.data(), rest_.j.data(), rest_.coef.data(), st.x, f);
  }
  coef_.resize(c.size());
  if (plastic_.enabled())
    plastic_.coefficients(s, st.x->data(), coef_.data());
  else
    fillHertzCoefficients(st, c.i, c.j, lawOf_, coef_);
  gather_.add(c.byBody, c.i.data(), c.j.data(), coef_.data(), st.x, f, s.bodies.size());
}

void HertzLaw::fillHertzCoefficients(const State& st, const std::vector<Index>& i,
                                     const std::vector<Index>& j,
                                     const std::vector<std::uint32_t>& lawOf,
                                     std::vector<double>& coef) const {
  coef.resize(i.size());
  const double* x = st.x->data();
  parallelRanges(
      i.size(),
      [&](std::size_t begin, std::size_t end) {
        hertzCoefficients(begin, end, x, i.data(), j.data(), lawOf.empty() ? nullptr : lawOf.data(),
                          laws_.data(), coef.data());
      },
      4096);
}

void HertzLaw::indexContacts(const Scene& s) {
  const auto& c = s.contacts;
  if (indexed_ == std::pair{c.rebuilds, c.size()}) return;
  indexed_ = {c.rebuilds, c.size()};
  indexLaws(s);
  indexRest(s);
  if (rest_.active)
    gather_ = CentralGather(); // not read by addForces: its per-body slots freed
  else
    gather_.build(c.byBody, c.i.data(), c.j.data());
}

void HertzLaw::indexLaws(const Scene& s) {
  const auto& c = s.contacts;
  const Bodies& b = s.bodies;
  laws_.clear();
  lawOf_.clear(), lawOf_.shrink_to_fit(); // allocated once a second law shows up
  // A pair's law is set by its radii and materials: most pairs share the previous pair's.
  using Key = std::tuple<double, double, std::int32_t, std::int32_t>;
  std::map<Key, std::uint32_t> index;
  Key last{-1.0, -1.0, -1, -1};
  std::uint32_t lastLaw = 0;
  const std::size_t most = std::max<std::size_t>(64, c.size() / 16);
  for (std::size_t p = 0; p < c.size() && laws_.size() <= most; ++p) {
    const Index i = c.i[p], j = c.j[p];
    const Key key{b.r[i], b.r[j], b.material[i], b.material[j]};
    if (key != last) {
      auto [it, fresh] = index.emplace(key, static_cast<std::uint32_t>(laws_.size()));
      if (fresh) laws_.push_back(lawOf(s, i, j));
      last = key, lastLaw = it->second;
      if (lastLaw > 0 && lawOf_.empty()) lawOf_.assign(c.size(), 0); // the pairs so far: law 0
    }
    if (!lawOf_.empty()) lawOf_[p] = lastLaw;
  }
  if (laws_.size() <= most) return;
  // Polydisperse packings: one law per pair, found in parallel, instead of a long serial search.
  laws_.resize(c.size());
  parallelFor(
      c.size(),
      [&](std::size_t p) {
        laws_[p] = lawOf(s, c.i[p], c.j[p]);
        lawOf_[p] = static_cast<std::uint32_t>(p);
      },
      4096);
}

void HertzLaw::indexRest(const Scene& s) {
  const auto& c = s.contacts;
  Rest& r = rest_;
  r = Rest();
  if (!faceTaker_) return;
  std::vector<std::uint8_t> taken(c.size());
  parallelFor(
      c.size(), [&](std::size_t p) { taken[p] = faceTaker_->takesContact(c.i[p], c.j[p]); }, 4096);
  if (std::find(taken.begin(), taken.end(), 1) == taken.end()) return; // none: the full pass
  r.active = true;
  for (std::size_t p = 0; p < c.size(); ++p) {
    if (taken[p]) continue;
    r.i.push_back(c.i[p]), r.j.push_back(c.j[p]);
    if (!lawOf_.empty()) r.lawOf.push_back(lawOf_[p]);
  }
  r.gather.build(s.bodies.size(), r.i, r.j);
}

std::size_t HertzLaw::memoryBytes() const {
  return sizeof(ContactLaw) * laws_.capacity() + 4 * lawOf_.capacity() + 8 * coef_.capacity() +
         gather_.memoryBytes() +
         4 * (rest_.i.capacity() + rest_.j.capacity() + rest_.lawOf.capacity()) +
         8 * rest_.coef.capacity() + rest_.gather.memoryBytes();
}

// coef_ of the step's last evaluation is not read any more: overwritten here.
void HertzLaw::addCommittedPairForces(const Scene& s, std::vector<Vec3>& out) {
  if (plastic_.enabled()) return plastic_.addPairForces(s, out);
  const auto& c = s.contacts;
  const Vec3* x = s.bodies.x.data();
  indexContacts(s);
  fillHertzCoefficients(State{x, s.bodies.v.data(), s.time}, c.i, c.j, lawOf_, coef_);
  parallelFor(
      c.size(), [&](std::size_t p) { out[p] += coef_[p] * (x[c.j[p]] - x[c.i[p]]); }, 4096);
}

void HertzLaw::addStiffness(const Scene& s, std::vector<double>& rowSum) const {
  // dF/dd = 2 E* sqrt(R* d), bounded at the assumed overlap d = dt_overlap R*.
  const auto& c = s.contacts;
  const auto& b = s.bodies;
  for (std::size_t p = 0; p < c.size(); ++p) {
    const Index i = c.i[p], j = c.j[p];
    const double rStar = b.r[i] * b.r[j] / (b.r[i] + b.r[j]);
    const double k = 2 * eStar(s, p) * rStar * std::sqrt(stiffnessOverlap_);
    const double cross = k / std::sqrt(b.m[i] * b.m[j]);
    rowSum[i] += k / b.m[i] + cross;
    rowSum[j] += k / b.m[j] + cross;
  }
}

void HertzLaw::reportEnergy(const Scene& s, EnergyLedger& l) const {
  if (plastic_.enabled()) {
    l.potential["contact"] += plastic_.storedEnergy(s);
    l.dissipated["plastic"] += plastic_.dissipated();
    return;
  }
  const auto& c = s.contacts;
  const auto& b = s.bodies;
  double u = 0;
  for (std::size_t p = 0; p < c.size(); ++p) {
    const Index i = c.i[p], j = c.j[p];
    const double overlap = b.r[i] + b.r[j] - (b.x[j] - b.x[i]).norm();
    if (overlap <= 0) continue;
    const double rStar = b.r[i] * b.r[j] / (b.r[i] + b.r[j]);
    u += 8.0 / 15.0 * eStar(s, p) * std::sqrt(rStar) * std::pow(overlap, 2.5); // docs/model.md §4
  }
  l.potential["contact"] += u;
}

SPALL_REGISTER_ENGINE(HertzLaw, "hertz_law", "frictionless Hertz contact (docs/model.md §4)");

} // namespace spall
