#include "engines/HertzLaw.hpp"
#include "core/Error.hpp"
#include "core/Parallel.hpp"
#include "core/Registry.hpp"
#include "core/Scene.hpp"
#include "engines/Collider.hpp"
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace spall {

HertzLaw::HertzLaw(Params& p)
    : stiffnessOverlap_(p.real("dt_overlap", 0.05, Range::positive(),
                               "overlap / R* assumed when bounding contact stiffness for the "
                               "critical time step [-]")) {}

void HertzLaw::setup(Scene& s) {
  if (!s.find<Collider>()) throw ConfigError("hertz_law needs a collider in engines.list");
  nMat_ = s.materials.size();
  eStarTable_.resize(nMat_ * nMat_);
  for (std::size_t a = 0; a < nMat_; ++a)
    for (std::size_t b = 0; b < nMat_; ++b) {
      const Material &ma = s.materials[a], &mb = s.materials[b];
      eStarTable_[a * nMat_ + b] = 1 / ((1 - ma.nu * ma.nu) / ma.E + (1 - mb.nu * mb.nu) / mb.E);
    }
  validity_ = HertzValidity();
  validity_.observe(s); // the initial state (the collider is set up before force engines)
  fillCommitted(s);
}

void HertzLaw::finish(Scene&) {
  if (const auto w = validity_.warning()) std::fprintf(stderr, "%s\n", w->c_str());
}

void HertzLaw::reportSummary(const Scene&, std::map<std::string, std::string>& out) const {
  out["hertz_validity"] = validity_.summary();
}

double HertzLaw::eStar(const Scene& s, std::size_t p) const {
  const auto& mat = s.bodies.material;
  return eStarTable_[mat[s.contacts.i[p]] * nMat_ + mat[s.contacts.j[p]]];
}

HertzLaw::PairLaw HertzLaw::pairLaw(const Scene& s, std::size_t p) const {
  const double ri = s.bodies.r[s.contacts.i[p]], rj = s.bodies.r[s.contacts.j[p]];
  const double rStar = ri * rj / (ri + rj);
  return {ri + rj, 4.0 / 3.0 * eStar(s, p) * std::sqrt(rStar)}; // eq. 4.6
}

namespace {
// Force on i of a pair with centre offset d = x_j - x_i. The overlap is clamped, not branched:
// in a lattice about half the candidate pairs overlap, at random.
inline Vec3 hertzForce(const Vec3& d, double reach, double coef) {
  const double dist = d.norm(), overlap = std::max(reach - dist, 0.0);
  return (-coef * overlap * std::sqrt(overlap) / dist) * d;
}
} // namespace

Vec3 HertzLaw::pairForce(const Scene& s, const Vec3* x, std::size_t p) const {
  const auto [reach, coef] = pairLaw(s, p);
  return hertzForce(x[s.contacts.j[p]] - x[s.contacts.i[p]], reach, coef);
}

void HertzLaw::addForces(const Scene& s, const State& st, Vec3* f) {
  const auto& c = s.contacts;
  if (lawsOfRebuild_ != c.rebuilds || pairLaws_.size() != c.size()) {
    pairLaws_.resize(c.size());
    parallelFor(
        c.size(), [&](std::size_t p) { pairLaws_[p] = pairLaw(s, p); }, 4096);
    lawsOfRebuild_ = c.rebuilds;
  }
  pairForce_.resize(c.size());
  parallelFor(
      c.size(),
      [&](std::size_t p) {
        const PairLaw& l = pairLaws_[p];
        pairForce_[p] = hertzForce(st.x[c.j[p]] - st.x[c.i[p]], l.reach, l.coef);
      },
      4096);
  parallelFor(
      s.bodies.size(),
      [&](std::size_t n) {
        Vec3 sum = Vec3::Zero();
        for (auto e = c.byBody.start[n]; e < c.byBody.start[n + 1]; ++e)
          sum += Csr::sign(c.byBody.entry[e]) * pairForce_[Csr::interaction(c.byBody.entry[e])];
        f[n] += sum;
      },
      1024);
}

// Once per step, and only when an engine reads them: the pair forces at the committed state.
void HertzLaw::fillCommitted(Scene& s) const {
  if (!s.contactForcesWanted()) return;
  const auto& c = s.contacts;
  const Vec3* x = s.bodies.x.data();
  const bool cached = lawsOfRebuild_ == c.rebuilds && pairLaws_.size() == c.size();
  auto& out = s.committedPairForces();
  parallelFor(
      c.size(),
      [&](std::size_t p) {
        out[p] += cached ? hertzForce(x[c.j[p]] - x[c.i[p]], pairLaws_[p].reach, pairLaws_[p].coef)
                         : pairForce(s, x, p);
      },
      4096);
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
  const auto& c = s.contacts;
  const auto& b = s.bodies;
  double u = 0;
  for (std::size_t p = 0; p < c.size(); ++p) {
    const Index i = c.i[p], j = c.j[p];
    const double overlap = b.r[i] + b.r[j] - (b.x[j] - b.x[i]).norm();
    if (overlap <= 0) continue;
    const double rStar = b.r[i] * b.r[j] / (b.r[i] + b.r[j]);
    u += 8.0 / 15.0 * eStar(s, p) * std::sqrt(rStar) * std::pow(overlap, 2.5); // MODEL §4
  }
  l.potential["contact"] += u;
}

SPALL_REGISTER_ENGINE(HertzLaw, "hertz_law", "frictionless Hertz contact (MODEL §4)");

} // namespace spall
