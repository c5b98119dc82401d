#include "engines/ElasticPlasticContact.hpp"
#include "core/Json.hpp"
#include "core/Parallel.hpp"
#include "core/Scene.hpp"
#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace spall {

using std::numbers::pi;

double PlasticContactLaw::hertz(double d, double r) const {
  return 4.0 / 3.0 * eStar * std::sqrt(r) * d * std::sqrt(d);
}

double PlasticContactLaw::hertzEnergy(double d, double r) const {
  return 8.0 / 15.0 * eStar * std::sqrt(r) * std::pow(d, 2.5); // docs/model.md §4
}

double PlasticContactLaw::yieldOverlap() const {
  if (pY <= 0) return INFINITY;
  const double k = 3 * pi * pY / (4 * eStar);
  return rStar * k * k;
}

PlasticContactLaw::Unloading PlasticContactLaw::unloading(double dm) const {
  // Contact radius and force at dm: a^2 = R* dm, F_m = pi p_y a^2. Hertz of radius R_p through
  // (dm, F_m) with contact radius a: F_m = 4/3 E* a^3 / R_p and a^2 = R_p (dm - d_p).
  const double a = std::sqrt(rStar * dm);
  return {dm - 3 * pi * pY * a / (4 * eStar), 4 * eStar * a / (3 * pi * pY)};
}

double PlasticContactLaw::force(double d, double dMax) const {
  const double dY = yieldOverlap();
  const double dm = std::max(dMax, dY);
  if (d >= dm) return pi * pY * rStar * d; // loading past yield: mean pressure p_y
  if (dMax <= dY) return hertz(d, rStar);  // never yielded, or below yield
  const auto [dP, rP] = unloading(dm);
  return d > dP ? hertz(d - dP, rP) : 0.0;
}

double PlasticContactLaw::storedEnergy(double d, double dMax) const {
  const double dY = yieldOverlap();
  const double dm = std::max(dMax, d);
  if (dm <= dY) return hertzEnergy(d, rStar);
  const auto [dP, rP] = unloading(dm);
  return d > dP ? hertzEnergy(d - dP, rP) : 0.0;
}

double PlasticContactLaw::dissipated(double dMax) const {
  const double dY = yieldOverlap();
  if (dMax <= dY) return 0;
  // Loading work: Hertz to d_y, then pi p_y R* d from d_y to dMax.
  const double work = hertzEnergy(dY, rStar) + pi * pY * rStar * (dMax * dMax - dY * dY) / 2;
  return work - storedEnergy(dMax, dMax);
}

ElasticPlasticContact::ElasticPlasticContact(Params& p, EStarOfPair eStar)
    : eStar_(std::move(eStar)),
      enabled_(p.choice("contact", "hertz", {"hertz", "elastic_plastic"},
                        "contact law: hertz = eq. 4.6 at any overlap; elastic_plastic = Hertz up "
                        "to the yield pressure, then constant mean pressure, elastic unloading "
                        "to a residual overlap (docs/model.md §4)") == "elastic_plastic"),
      pY_(p.real("yield_pressure", 13.2e9, Range::positive(),
                 "elastic_plastic: the mean contact pressure a contact cannot exceed, the "
                 "Meyer hardness of dense YSZ (HV10 1250 at 6.05 g/cm^3; docs/model.md §4) [Pa]")),
      allPairs_(p.choice("plastic_pairs", "all", {"all", "tool_particle"},
                         "elastic_plastic: the pairs that may yield: all, or only pairs with a "
                         "body of a tool group, groups.tools (the others stay Hertz)") == "all") {}

namespace {
std::uint64_t pairKey(Index i, Index j) {
  return static_cast<std::uint64_t>(static_cast<std::uint32_t>(i)) << 32 |
         static_cast<std::uint32_t>(j);
}
} // namespace

void ElasticPlasticContact::setup(const Scene& s) {
  history_.clear();
  ofRebuild_ = -1;
  refresh(s);
}

void ElasticPlasticContact::refresh(const Scene& s) const {
  const auto& c = s.contacts;
  if (ofRebuild_ == c.rebuilds && reach_.size() == c.size()) return;
  const auto& b = s.bodies;
  reach_.resize(c.size()), laws_.resize(c.size()), dMax_.resize(c.size());
  parallelFor(
      c.size(),
      [&](std::size_t p) {
        const Index i = c.i[p], j = c.j[p];
        const bool tool = b.isTool(i) || b.isTool(j);
        reach_[p] = b.r[i] + b.r[j];
        laws_[p] = {eStar_(s, p), b.r[i] * b.r[j] / (b.r[i] + b.r[j]),
                    allPairs_ || tool ? pY_ : 0.0};
        const auto h = history_.find(pairKey(i, j));
        dMax_[p] = h == history_.end() ? 0.0 : h->second.dMax;
      },
      4096);
  ofRebuild_ = c.rebuilds;
}

double ElasticPlasticContact::overlapOf(const Scene& s, const double* x, std::size_t p) const {
  const std::size_t i = 3 * static_cast<std::size_t>(s.contacts.i[p]),
                    j = 3 * static_cast<std::size_t>(s.contacts.j[p]);
  const double dx = x[j] - x[i], dy = x[j + 1] - x[i + 1], dz = x[j + 2] - x[i + 2];
  return reach_[p] - std::sqrt(dx * dx + dy * dy + dz * dz);
}

double ElasticPlasticContact::coefficient(const Scene& s, const double* x, std::size_t p) const {
  const double d = overlapOf(s, x, p);
  return d > 0 ? -laws_[p].force(d, dMax_[p]) / (reach_[p] - d) : 0.0;
}

void ElasticPlasticContact::coefficients(const Scene& s, const double* x, double* coef) const {
  refresh(s);
  parallelFor(
      s.contacts.size(), [&](std::size_t p) { coef[p] = coefficient(s, x, p); }, 4096);
}

void ElasticPlasticContact::addPairForces(const Scene& s, std::vector<Vec3>& out) const {
  refresh(s);
  const auto& c = s.contacts;
  const Vec3* x = s.bodies.x.data();
  parallelFor(
      c.size(),
      [&](std::size_t p) { out[p] += coefficient(s, x->data(), p) * (x[c.j[p]] - x[c.i[p]]); },
      4096);
}

void ElasticPlasticContact::commit(const Scene& s) {
  refresh(s);
  const auto& c = s.contacts;
  const double* x = s.bodies.x.data()->data();
  // Serial, in pair order: the history map is shared.
  for (std::size_t p = 0; p < c.size(); ++p) {
    const PlasticContactLaw& law = laws_[p];
    if (law.pY == 0) continue;
    const double d = overlapOf(s, x, p);
    if (d <= dMax_[p] || d <= law.yieldOverlap()) continue;
    dMax_[p] = d;
    history_[pairKey(c.i[p], c.j[p])] = {d, law.dissipated(d)};
  }
}

double ElasticPlasticContact::storedEnergy(const Scene& s) const {
  refresh(s);
  const double* x = s.bodies.x.data()->data();
  double u = 0;
  for (std::size_t p = 0; p < s.contacts.size(); ++p)
    if (const double d = overlapOf(s, x, p); d > 0) u += laws_[p].storedEnergy(d, dMax_[p]);
  return u;
}

double ElasticPlasticContact::dissipated() const {
  double sum = 0;
  for (const auto& [key, h] : history_) sum += h.lost;
  return sum;
}

void ElasticPlasticContact::reportSummary(std::map<std::string, std::string>& out) const {
  if (!enabled_) return; // the default Hertz law adds nothing
  double dMax = 0;
  for (const auto& [key, h] : history_) dMax = std::max(dMax, h.dMax);
  out["contact_law"] =
      json::object({{"law", json::quote("elastic_plastic")},
                    {"yield_pressure_Pa", json::number(pY_)},
                    {"plastic_pairs", json::quote(allPairs_ ? "all" : "tool_particle")},
                    {"yielded_pairs", std::to_string(history_.size())},
                    {"largest_plastic_overlap_m", json::number(dMax)},
                    {"plastic_dissipation_J", json::number(dissipated())}});
}

} // namespace spall
