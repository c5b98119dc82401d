#pragma once
// Cohesive bond law, MODEL.md §3 (thesis 4.1.4, 4.2.2, eqs. 4.7-4.14):
//   tension 0 <= u <= delta:  F = A_B sigma* sin(pi u / delta)   (attractive)
//   u > delta:                F = 0 within a step; the bond breaks for good at the step's end
//   compression u < 0:        F = k0 u, k0 = A_B sigma* pi / delta = A_B E / lambda  (repulsive)
// with sigma* = sqrt(gamma E / (2 lambda)) (eq. 4.11), delta = sqrt(pi^2 gamma lambda / (2 E))
// (eq. 4.12), A_B = (2R)^2. lambda is the atomic bond length of the material (default) or, as an
// option, each bond's own equilibrium length ("pair_distance").
#include "core/Config.hpp"
#include "core/Csr.hpp"
#include "core/Engine.hpp"
#include <vector>

namespace spall {

struct BondLaw {
  double aSigma;                 // A_B sigma* [N]
  double delta;                  // rupture stretch [m]
  double k0;                     // initial / compression stiffness [N/m]
  double force(double u) const;  // signed magnitude along i->j: > 0 attracts
  double energy(double u) const; // stored energy
  double ruptureEnergy() const { return 2 * aSigma * delta / 3.141592653589793; } // eq. 4.10
};

// The law for area A_B, material (E, gamma) and length lambda.
BondLaw makeBondLaw(double area, double E, double gamma, double lambda);

class BondForce : public ForceEngine {
public:
  enum class Lambda { Atomic, PairDistance };
  explicit BondForce(Params& p);
  void setup(Scene& s) override;
  void addForces(const Scene& s, const State& st, Vec3* f) override;
  void step(Scene& s) override; // rupture commit
  void addStiffness(const Scene& s, std::vector<double>& rowSum) const override;
  void reportEnergy(const Scene& s, EnergyLedger& l) const override;
  void reportSummary(const Scene& s, std::map<std::string, std::string>& out) const override;
  const BondLaw& law(std::size_t bond) const { return laws_[lawOf_[bond]]; }
  std::size_t broken() const { return broken_; }

private:
  Lambda lambda_;
  std::vector<BondLaw> laws_;        // distinct laws
  std::vector<std::uint32_t> lawOf_; // per bond
  std::vector<Vec3> bondForce_;      // force on i of each bond at the last evaluation
  Csr byBody_;
  std::size_t broken_ = 0;
  double fractureEnergy_ = 0;
};

} // namespace spall
