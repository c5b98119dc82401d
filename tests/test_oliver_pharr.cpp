// Oliver-Pharr analysis (docs/model.md §10) against the Hertz elastic solution, plus the
// refusals and the CSV reader.
#include "analysis/OliverPharr.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <string>
#include <unistd.h>

using namespace spall::analysis;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;

namespace {

constexpr double pi = std::numbers::pi;
constexpr double Er = 150e9; // Pa, the reduced modulus the synthetic curves are built with
constexpr double R = 500e-9; // m, indenter radius (docs/model.md §9)

// Hertz sphere on an elastic half-space, P = 4/3 E_r sqrt(R) h^(3/2), solved for h.
double hertzDepth(double P) {
  return std::pow(P / (4.0 / 3.0 * Er * std::sqrt(R)), 2.0 / 3.0);
}

// Force control: the load ramps linearly to Pmax in n steps and back to zero in n steps; the depth
// follows the Hertz curve both ways (purely elastic).
PhCurve hertzCurve(double Pmax, int n) {
  PhCurve c;
  for (int i = 0; i <= 2 * n; ++i) {
    const double P = Pmax * (i <= n ? i : 2 * n - i) / n;
    c.t.push_back(i * 1e-12);
    c.P.push_back(P);
    c.h.push_back(hertzDepth(P));
  }
  return c;
}

// Hertz loading to Pmax, then unloading along a straight line of slope S0 down to the load Pend.
PhCurve linearUnloading(double Pmax, double S0, double Pend, int n = 10) {
  PhCurve c;
  const double hmax = hertzDepth(Pmax);
  for (int i = 0; i <= 2 * n; ++i) {
    const double P = i <= n ? Pmax * i / n : Pmax + (Pend - Pmax) * (i - n) / n;
    c.t.push_back(i * 1e-12);
    c.P.push_back(P);
    c.h.push_back(i <= n ? hertzDepth(P) : hmax - (Pmax - P) / S0);
  }
  return c;
}

OliverPharrOptions withFitFraction(double f) {
  OliverPharrOptions o;
  o.fitFraction = f;
  return o;
}

std::string refusal(const PhCurve& c, const OliverPharrOptions& o = {}) {
  try {
    analyze(c, o);
  } catch (const AnalysisError& e) {
    return e.what();
  }
  return "no error";
}

struct TempFile {
  std::filesystem::path path;
  TempFile(const std::string& name, const std::string& text)
      : path(std::filesystem::temp_directory_path() /
             ("spall_test_op_" + std::to_string(::getpid()) + "_" + name)) {
    std::ofstream(path) << text;
  }
  ~TempFile() { std::filesystem::remove(path); }
};

std::string readRefusal(const std::string& path) {
  try {
    readPhCsv(path);
  } catch (const AnalysisError& e) {
    return e.what();
  }
  return "no error";
}

} // namespace

// Why 1 % holds. For a sphere, Hertz gives S = dP/dh = 2 E_r sqrt(R h_max) and contact area
// pi a^2 = pi R h_max; with theta = 0.75, h_c = h_max - 0.75 (2/3) h_max = h_max / 2. Two small
// systematic biases remain, each bounded here:
// (1) P ~ h^(3/2) is convex, so the fitted line through P in [f P_max, P_max] is less steep than
//     the tangent: S_fit / S = 0.9958 for f = 0.975 (the default 0.7 gives 0.946). E_r varies as
//     sqrt(S_fit / S) to first order (a lower S also lowers h_c and A), so -0.21 %.
// (2) The exact cap of eq. 5.7 at h_c = h_max / 2 is pi R h_max (1 - h_max / (4 R)), smaller than
//     the Hertz (paraboloid) area, so E_r comes out high by 1 / sqrt(1 - h_max / (4 R)) - 1:
//     +0.42 % at P_max = 0.3 mN (h_max = 16.5 nm = 0.033 R), but +2.0 % at 3 mN (h_max = 0.15 R).
// So the test uses h << R and f = 0.975 (26 fit points out of 1000 load steps, none on the window
// edge); expected error +0.20 %, and below 0.7 % even if the two biases did not partly cancel.
constexpr double fitFraction = 0.975;

TEST_CASE("Hertz curve with h_max << R: E_r recovered within 1 %", "[oliver-pharr]") {
  const double Pmax = 0.3e-3;
  const auto r = analyze(hertzCurve(Pmax, 1000), withFitFraction(fitFraction));
  const double hmax = hertzDepth(Pmax);
  CHECK(r.nFit == 26);
  CHECK(r.Pmax == Pmax);
  CHECK_THAT(r.hmax, WithinRel(hmax, 1e-12));
  CHECK_THAT(r.S, WithinRel(2 * Er * std::sqrt(R * hmax), 0.005));
  CHECK_THAT(r.hc, WithinRel(hmax / 2, 0.005));
  CHECK_THAT(r.Er, WithinRel(Er, 0.01));
}

TEST_CASE("Hertz curve at 3 mN: the exact cap is the only deviation beyond the fit",
          "[oliver-pharr]") {
  // At h_max = 0.15 R bias (2) above is +2 %; taking it out leaves the -0.21 % of bias (1).
  const double Pmax = 3e-3;
  const auto r = analyze(hertzCurve(Pmax, 1000), withFitFraction(fitFraction));
  const double capBias = 1 / std::sqrt(1 - hertzDepth(Pmax) / (4 * R));
  CHECK_THAT(r.Er, WithinRel(Er * capBias, 0.005));
  CHECK(r.Er > 1.01 * Er);
}

TEST_CASE("a straight unloading line gives its own slope exactly", "[oliver-pharr]") {
  const double Pmax = 1e-3, S0 = 5e4;
  const auto r = analyze(linearUnloading(Pmax, S0, 0.2 * Pmax), OliverPharrOptions{});
  const double hmax = hertzDepth(Pmax);
  CHECK(r.nFit == 4); // P = 1.0, 0.92, 0.84, 0.76 P_max
  CHECK_THAT(r.S, WithinRel(S0, 1e-9));
  CHECK_THAT(r.hc, WithinRel(hmax - 0.75 * Pmax / S0, 1e-9));
  CHECK_THAT(r.A, WithinRel(pi * (2 * R * r.hc - r.hc * r.hc), 1e-12));
  CHECK_THAT(r.Er, WithinRel(std::sqrt(pi) / 2 * S0 / std::sqrt(r.A), 1e-9));
}

TEST_CASE("hardness is P_max / A", "[oliver-pharr]") {
  const double Pmax = 0.3e-3;
  const auto r = analyze(hertzCurve(Pmax, 1000), withFitFraction(fitFraction));
  CHECK_THAT(r.H, WithinRel(Pmax / r.A, 1e-12));
  // For Hertz, the mean contact pressure P_max / (pi R h_max). The biases above enter 1/A at full
  // strength, not square-rooted as in E_r: +0.83 % (cap) + 0.42 % (h_c) = +1.25 %.
  CHECK_THAT(r.H, WithinRel(Pmax / (pi * R * hertzDepth(Pmax)), 0.02));
}

TEST_CASE("sample modulus from the reduced modulus", "[oliver-pharr]") {
  const auto curve = hertzCurve(0.3e-3, 1000);
  auto o = withFitFraction(fitFraction);

  SECTION("rigid indenter: E_s = (1 - nu_s^2) E_r") {
    o.indenterE = std::numeric_limits<double>::infinity();
    const auto r = analyze(curve, o);
    CHECK_THAT(r.Es, WithinRel((1 - 0.25 * 0.25) * r.Er, 1e-12));
    o.indenterE = 1e30; // merely very stiff: the same to round-off
    CHECK_THAT(analyze(curve, o).Es, WithinRel(r.Es, 1e-12));
  }
  SECTION("sapphire indenter: 1/E_r = (1 - nu_s^2)/E_s + (1 - nu_i^2)/E_i") {
    const auto r = analyze(curve, o);
    CHECK_THAT(1 / r.Er, WithinRel((1 - 0.25 * 0.25) / r.Es + (1 - 0.29 * 0.29) / 345e9, 1e-12));
    CHECK(r.Es > (1 - 0.25 * 0.25) * r.Er); // the indenter's compliance is taken out
  }
}

TEST_CASE("printed area (eq. 5.11) is about half the exact cap (eq. 5.7)", "[oliver-pharr]") {
  const auto curve = hertzCurve(0.3e-3, 1000);
  auto o = withFitFraction(fitFraction);
  const auto exact = analyze(curve, o);
  o.area = OliverPharrOptions::Area::Printed;
  const auto printed = analyze(curve, o);
  CHECK(printed.S == exact.S);
  CHECK(printed.hc == exact.hc);
  // pi R h_c / (pi (2 R h_c - h_c^2)) = R / (2 R - h_c): 1/2 up to h_c / (2 R), 0.8 % here.
  CHECK_THAT(printed.A / exact.A, WithinRel(R / (2 * R - exact.hc), 1e-12));
  CHECK_THAT(printed.A / exact.A, WithinRel(0.5, 0.01));
  CHECK_THAT(printed.Er, WithinRel(exact.Er * std::sqrt(exact.A / printed.A), 1e-12));
  CHECK_THAT(printed.H, WithinRel(exact.H * exact.A / printed.A, 1e-12));
  CHECK_THAT(exact.areaFormula, Contains("5.7"));
  CHECK_THAT(printed.areaFormula, Contains("5.11"));
}

TEST_CASE("a creeping hold at P_max is not part of the unloading fit", "[oliver-pharr]") {
  const double Pmax = 1e-3, creep = 2e-9;
  const int n = 100;
  const auto plain = analyze(hertzCurve(Pmax, n), OliverPharrOptions{});

  auto held = hertzCurve(Pmax, n);
  for (std::size_t i = n + 1; i < held.h.size(); ++i) held.h[i] += creep;
  for (int k = 1; k <= 5; ++k) { // hold points after the peak sample, depth creeping to h + creep
    held.t.insert(held.t.begin() + n + k, held.t[n] + k * 1e-15);
    held.P.insert(held.P.begin() + n + k, Pmax);
    held.h.insert(held.h.begin() + n + k, held.h[n] + creep * k / 5);
  }
  const auto r = analyze(held, OliverPharrOptions{});
  CHECK(r.nFit == plain.nFit);
  CHECK_THAT(r.S, WithinRel(plain.S, 1e-9));
  CHECK_THAT(r.hmax, WithinRel(plain.hmax + creep, 1e-12));
}

TEST_CASE("final depth h_f", "[oliver-pharr]") {
  const double Pmax = 1e-3, S0 = 1e5;
  SECTION("without a reaction column: where the load first returns to zero, not further on") {
    auto c = linearUnloading(Pmax, S0, 0);
    const double h0 = c.h.back();
    c.t.push_back(c.t.back() + 1e-12);
    c.P.push_back(0);
    c.h.push_back(h0 - 5e-9);
    CHECK(analyze(c, OliverPharrOptions{}).hf == h0);
  }
  SECTION("the last depth when the load stays positive") {
    const auto c = linearUnloading(Pmax, S0, 0.1 * Pmax);
    CHECK(analyze(c, OliverPharrOptions{}).hf == c.h.back());
  }
  SECTION("with a reaction column: where contact is lost, after the load reached zero") {
    // The indenter still presses at zero applied load and rises until the reaction vanishes.
    auto c = linearUnloading(Pmax, S0, 0);
    c.reaction = c.P;
    const double h0 = c.h.back();
    c.reaction.back() = 0.2 * Pmax;
    for (int k = 1; k <= 2; ++k) {
      c.t.push_back(c.t.back() + 1e-12);
      c.P.push_back(0);
      c.h.push_back(h0 - k * 1e-9);
      c.reaction.push_back(k == 1 ? 0.1 * Pmax : 0);
    }
    const auto r = analyze(c, OliverPharrOptions{});
    CHECK(r.hf == h0 - 2e-9);
    CHECK(r.hfSource == "contact loss");
    c.reaction.clear();
    CHECK(analyze(c, OliverPharrOptions{}).hf == h0);
  }
}

TEST_CASE("curves that cannot be analysed are refused with a reason", "[oliver-pharr]") {
  const double Pmax = 1e-3;
  auto c = hertzCurve(Pmax, 10);
  OliverPharrOptions o;
  std::string why;

  SECTION("too few points") {
    c = PhCurve{{0, 1}, {0, Pmax}, {0, 1e-8}, {}};
    why = refusal(c);
    CHECK_THAT(why, Contains("too few points"));
  }
  SECTION("too few points in the fit window") {
    c = hertzCurve(Pmax, 2); // unloading steps straight from P_max to P_max / 2
    why = refusal(c);
    CHECK_THAT(why, Contains("too few points in the unloading fit window"));
  }
  SECTION("loading only") {
    c = hertzCurve(Pmax, 10);
    for (auto* v : {&c.t, &c.P, &c.h}) v->resize(11);
    why = refusal(c);
    CHECK_THAT(why, Contains("no unloading"));
  }
  SECTION("held at P_max to the end") {
    for (std::size_t i = 11; i < c.P.size(); ++i) c.P[i] = Pmax;
    why = refusal(c);
    CHECK_THAT(why, Contains("no unloading"));
  }
  SECTION("depth grows while unloading") {
    c = linearUnloading(Pmax, -1e4, 0.5 * Pmax);
    why = refusal(c);
    CHECK_THAT(why, Contains("slope") && Contains("not positive"));
  }
  SECTION("depth constant in the fit window") {
    for (std::size_t i = 11; i < c.h.size(); ++i) c.h[i] = c.h[10];
    why = refusal(c);
    CHECK_THAT(why, Contains("slope is undefined"));
  }
  SECTION("h_c not positive") {
    // theta P_max / S > h_max when S < 0.75 P_max / h_max.
    c = linearUnloading(Pmax, 0.5 * Pmax / hertzDepth(Pmax), 0.5 * Pmax);
    why = refusal(c);
    CHECK_THAT(why, Contains("contact depth") && Contains("not in (0, h_max"));
  }
  SECTION("h_c beyond the indenter radius") {
    o.indenterRadius = 5e-9;
    why = refusal(c, o);
    CHECK_THAT(why, Contains("exceeds the indenter radius"));
  }
  SECTION("NaN depth") {
    c.h[3] = std::numeric_limits<double>::quiet_NaN();
    why = refusal(c);
    CHECK_THAT(why, Contains("non-finite depth at point 4"));
  }
  SECTION("infinite load") {
    c.P[5] = std::numeric_limits<double>::infinity();
    why = refusal(c);
    CHECK_THAT(why, Contains("non-finite load"));
  }
  SECTION("columns of different length") {
    c.h.pop_back();
    why = refusal(c);
    CHECK_THAT(why, Contains("differ in length"));
  }
  SECTION("time going backwards") {
    c.t[7] = c.t[5];
    why = refusal(c);
    CHECK_THAT(why, Contains("time is not monotone"));
  }
  SECTION("no positive load") {
    for (auto& P : c.P) P = -P;
    why = refusal(c);
    CHECK_THAT(why, Contains("maximum load is not positive"));
  }
  SECTION("E_r above what the indenter allows") {
    o.indenterE = 100e9; // 1/E_r < (1 - nu_i^2)/E_i for E_r near 150 GPa
    why = refusal(c, o);
    CHECK_THAT(why, Contains("E_s would not be positive"));
  }
  SECTION("invalid options") {
    o.fitFraction = 1;
    CHECK_THAT(refusal(c, o), Contains("fit fraction"));
    o = {};
    o.indenterRadius = 0;
    why = refusal(c, o);
    CHECK_THAT(why, Contains("indenter radius"));
  }
  CHECK(why.find('\n') == std::string::npos);
}

TEST_CASE("readPhCsv finds its columns by name", "[oliver-pharr][csv]") {
  const TempFile f("good.csv", "step, time ,load,contact_force,depth,broken_bonds\n"
                               "0,0,0,0,0,0\n"
                               "1,1e-12,1.5e-4,1.4e-4,2.5e-9,3\r\n"
                               "\n"
                               "2,2e-12,3e-4,2.9e-4,4.0e-9,7\n");
  const auto c = readPhCsv(f.path.string());
  CHECK(c.t == std::vector<double>{0, 1e-12, 2e-12});
  CHECK(c.P == std::vector<double>{0, 1.5e-4, 3e-4});
  CHECK(c.h == std::vector<double>{0, 2.5e-9, 4.0e-9});
  CHECK(c.reaction.empty()); // no column named `reaction`
  const TempFile g("reaction.csv", "time,load,reaction,depth\n0,0,0,0\n1e-12,1e-4,9e-5,1e-9\n");
  CHECK(readPhCsv(g.path.string()).reaction == std::vector<double>{0, 9e-5});
}

TEST_CASE("readPhCsv refuses defective files with a reason", "[oliver-pharr][csv]") {
  SECTION("missing file") {
    CHECK_THAT(readRefusal("/nonexistent/ph.csv"), Contains("cannot read '/nonexistent/ph.csv'"));
  }
  SECTION("empty file") {
    const TempFile f("empty.csv", "");
    CHECK_THAT(readRefusal(f.path.string()), Contains("cannot read"));
  }
  SECTION("missing column") {
    const TempFile f("nodepth.csv", "time,load,contact\n0,0,0\n");
    CHECK_THAT(readRefusal(f.path.string()), Contains(":1: no column 'depth'"));
  }
  SECTION("repeated column") {
    const TempFile f("twice.csv", "time,load,depth,load\n0,0,0,0\n");
    CHECK_THAT(readRefusal(f.path.string()), Contains("'load' appears more than once"));
  }
  SECTION("bad number, with its line") {
    const TempFile f("bad.csv", "time,load,depth\n0,0,0\n1e-12,1.5e-4x,2e-9\n");
    CHECK_THAT(readRefusal(f.path.string()),
               Contains(":3: column 'load': '1.5e-4x' is not a valid number"));
  }
  SECTION("empty cell") {
    const TempFile f("blank.csv", "time,load,depth\n0,,0\n");
    CHECK_THAT(readRefusal(f.path.string()), Contains(":2: column 'load'"));
  }
  SECTION("truncated row") {
    const TempFile f("short.csv", "time,load,depth\n0,0,0\n1e-12,1e-4\n");
    CHECK_THAT(readRefusal(f.path.string()), Contains(":3: row has 2 cells, the header has 3"));
  }
}

TEST_CASE("a curve read from CSV analyses like the original", "[oliver-pharr][csv]") {
  const auto curve = hertzCurve(1e-3, 50);
  std::string text = "time,load,depth\n";
  char line[96];
  for (std::size_t i = 0; i < curve.t.size(); ++i) {
    std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g\n", curve.t[i], curve.P[i], curve.h[i]);
    text += line;
  }
  const TempFile f("hertz.csv", text);
  const auto fromFile = analyze(readPhCsv(f.path.string()), OliverPharrOptions{});
  const auto direct = analyze(curve, OliverPharrOptions{});
  CHECK(fromFile.Er == direct.Er);
  CHECK(fromFile.H == direct.H);
}
