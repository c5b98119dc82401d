#pragma once
// Material constants, docs/model.md §1 (thesis Table 4.2).
#include <string>
#include <vector>

namespace spall {

struct Material {
  std::string name = "ysz";
  double E = 200e9;        // Young's modulus [Pa]
  double nu = 0.25;        // Poisson ratio [-]
  double rho = 6060;       // density [kg/m^3]
  double gamma = 1.4;      // surface energy [J/m^2]
  double lambda = 0.52e-9; // atomic bond length [m]
};

// Materials indexed by material id (the id stored in Bodies::material).
using MaterialTable = std::vector<Material>;

} // namespace spall
