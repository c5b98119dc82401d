#pragma once
// Oliver-Pharr analysis of a load-depth (P-h) curve: stiffness, contact depth, contact area,
// reduced and sample modulus, hardness (docs/model.md §10, thesis 5.2, eqs. 5.5-5.11).
#include <stdexcept>
#include <string>
#include <vector>

namespace spall::analysis {

// A curve that cannot be analysed, or a file that cannot be read. The message is one line.
class AnalysisError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// One sample per index, SI units: time t (s), applied load P (N), depth h (m, positive into the
// sample).
struct PhCurve {
  std::vector<double> t, P, h;
  std::vector<double> reaction; // contact force on the indenter, N; empty if not recorded
};

struct OliverPharrOptions {
  // Unloading points with P >= fitFraction * P_max enter the stiffness fit (docs/model.md §10).
  double fitFraction = 0.7;
  double theta = 0.75;            // geometric constant of a spherical indenter (thesis eq. 5.9)
  double indenterRadius = 500e-9; // R_i, m (docs/model.md §9)
  double indenterE = 345e9;       // Pa; +infinity means a rigid indenter
  double indenterNu = 0.29, sampleNu = 0.25;
  enum class Area {
    ExactCap, // thesis eq. 5.7: A = pi (2 R h_c - h_c^2)
    Printed   // thesis eq. 5.11 as printed: A = pi R h_c
  } area = Area::ExactCap;
};

struct OliverPharrResult {
  double Pmax = 0; // N
  double hmax = 0; // m, depth where unloading starts
  double hf = 0;   // m, final depth (see hfSource)
  double S = 0;    // N/m, unloading stiffness dP/dh
  double hc = 0;   // m, contact depth
  double A = 0;    // m^2, projected contact area
  double Er = 0;   // Pa, reduced modulus
  double Es = 0;   // Pa, sample modulus
  double H = 0;    // Pa, hardness
  int nFit = 0;    // points in the stiffness fit
  std::string areaFormula;
  std::string hfSource; // "contact loss" (first zero reaction) or "first zero-load point"
};

// Throws AnalysisError when the options are invalid or the curve cannot be analysed.
OliverPharrResult analyze(const PhCurve& curve, const OliverPharrOptions& options);

// Reads the columns `time`, `load`, `depth` and, if present, `reaction` (found by header name;
// other columns are ignored) from a comma-separated file with one header line. Throws
// AnalysisError on any defect.
PhCurve readPhCsv(const std::string& path);

} // namespace spall::analysis
