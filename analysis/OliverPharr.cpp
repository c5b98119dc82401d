#include "analysis/OliverPharr.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <string_view>

namespace spall::analysis {
namespace {

[[noreturn]] void fail(const std::string& reason) {
  throw AnalysisError(reason);
}

std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

void checkOptions(const OliverPharrOptions& o) {
  // fitFraction = 1 would leave only the peak point in the fit window.
  if (!(o.fitFraction > 0 && o.fitFraction < 1))
    fail("fit fraction must be in (0, 1), got " + num(o.fitFraction));
  if (!(o.theta >= 0 && std::isfinite(o.theta)))
    fail("theta must be finite and >= 0, got " + num(o.theta));
  if (!(o.indenterRadius > 0 && std::isfinite(o.indenterRadius)))
    fail("indenter radius must be positive and finite, got " + num(o.indenterRadius) + " m");
  if (!(o.indenterE > 0))
    fail("indenter modulus must be positive, got " + num(o.indenterE) + " Pa");
  if (!(o.indenterNu > -1 && o.indenterNu <= 0.5))
    fail("indenter Poisson ratio must be in (-1, 0.5], got " + num(o.indenterNu));
  if (!(o.sampleNu > -1 && o.sampleNu <= 0.5))
    fail("sample Poisson ratio must be in (-1, 0.5], got " + num(o.sampleNu));
}

void checkCurve(const PhCurve& c) {
  const std::size_t n = c.t.size();
  if (c.P.size() != n || c.h.size() != n)
    fail("columns differ in length: time " + std::to_string(n) + ", load " +
         std::to_string(c.P.size()) + ", depth " + std::to_string(c.h.size()));
  if (!c.reaction.empty() && c.reaction.size() != n)
    fail("columns differ in length: time " + std::to_string(n) + ", reaction " +
         std::to_string(c.reaction.size()));
  if (n < 3) fail("too few points: " + std::to_string(n) + " (need at least 3)");
  for (std::size_t i = 0; i < n; ++i) {
    const auto where = " at point " + std::to_string(i + 1) + " of " + std::to_string(n);
    if (!std::isfinite(c.t[i])) fail("non-finite time" + where);
    if (!std::isfinite(c.P[i])) fail("non-finite load" + where);
    if (!std::isfinite(c.h[i])) fail("non-finite depth" + where);
    if (!c.reaction.empty() && !std::isfinite(c.reaction[i])) fail("non-finite reaction" + where);
    if (i > 0 && c.t[i] < c.t[i - 1])
      fail("time is not monotone: it decreases" + where + " (" + num(c.t[i - 1]) + " s -> " +
           num(c.t[i]) + " s)");
  }
}

} // namespace

OliverPharrResult analyze(const PhCurve& curve, const OliverPharrOptions& o) {
  checkOptions(o);
  checkCurve(curve);
  const auto& P = curve.P;
  const auto& h = curve.h;
  const std::size_t n = P.size();

  OliverPharrResult r;
  std::size_t peak = 0;
  for (std::size_t i = 1; i < n; ++i)
    if (P[i] > P[peak]) peak = i;
  r.Pmax = P[peak];
  if (!(r.Pmax > 0)) fail("maximum load is not positive (P_max = " + num(r.Pmax) + " N)");
  // Unloading starts at the end of the hold at P_max: a force-controlled hold records P = P_max
  // exactly while the depth creeps, and those points are not elastic unloading.
  while (peak + 1 < n && P[peak + 1] == r.Pmax) ++peak;
  if (peak + 1 == n)
    fail("no unloading branch: the load never decreases after its maximum of " + num(r.Pmax) +
         " N");
  r.hmax = h[peak];
  if (!(r.hmax > 0))
    fail("depth at the start of unloading h_max = " + num(r.hmax) + " m is not positive");

  // Fit window: the first stretch of unloading with P >= fitFraction * P_max (docs/model.md §10).
  std::size_t end = peak;
  while (end < n && P[end] >= o.fitFraction * r.Pmax) ++end;
  r.nFit = static_cast<int>(end - peak);
  if (r.nFit < 2)
    fail("too few points in the unloading fit window: " + std::to_string(r.nFit) +
         " with P >= " + num(o.fitFraction) +
         " P_max, need 2 (record unloading more densely or lower the fit fraction)");

  // S = dP/dh (thesis eq. 5.2): slope of the least-squares line P(h) through the window.
  double hMean = 0, PMean = 0;
  for (std::size_t i = peak; i < end; ++i) {
    hMean += h[i];
    PMean += P[i];
  }
  hMean /= r.nFit;
  PMean /= r.nFit;
  double shh = 0, shp = 0;
  for (std::size_t i = peak; i < end; ++i) {
    shh += (h[i] - hMean) * (h[i] - hMean);
    shp += (h[i] - hMean) * (P[i] - PMean);
  }
  if (shh == 0)
    fail("unloading slope is undefined: all " + std::to_string(r.nFit) +
         " depths in the fit window are equal");
  r.S = shp / shh;
  if (!(r.S > 0))
    fail("unloading slope S = " + num(r.S) +
         " N/m is not positive (the depth does not recover on unloading)");

  // h_f: depth where contact is lost (docs/model.md §9): the first zero reaction after the
  // peak. The indenter still moves when the applied load reaches zero, so a curve without a
  // reaction column falls back to the first zero-load point, else the last recorded depth.
  const bool byReaction = curve.reaction.size() == n;
  const auto& force = byReaction ? curve.reaction : P;
  std::size_t last = peak + 1;
  while (last + 1 < n && force[last] > 0) ++last;
  r.hf = h[last];
  r.hfSource = byReaction ? "contact loss" : "first zero-load point";

  // Contact depth, thesis eqs. 5.8-5.10: h_c = h_max - theta P_max / S.
  r.hc = r.hmax - o.theta * r.Pmax / r.S;
  if (!(r.hc > 0 && r.hc <= r.hmax))
    fail("contact depth h_c = " + num(r.hc) + " m is not in (0, h_max = " + num(r.hmax) +
         " m]: the unloading slope S = " + num(r.S) + " N/m is too shallow");

  const double R = o.indenterRadius;
  const double pi = std::numbers::pi;
  if (o.area == OliverPharrOptions::Area::ExactCap) {
    // Thesis eq. 5.7; beyond h_c = R the cap formula no longer gives the projected area.
    if (r.hc > R)
      fail("contact depth h_c = " + num(r.hc) + " m exceeds the indenter radius " + num(R) + " m");
    r.A = pi * (2 * R * r.hc - r.hc * r.hc);
    r.areaFormula = "A = pi (2 R h_c - h_c^2) (thesis eq. 5.7, exact cap)";
  } else {
    r.A = pi * R * r.hc; // thesis eq. 5.11 as printed, half of eq. 5.7's 2 pi R h_c
    r.areaFormula = "A = pi R h_c (thesis eq. 5.11, as printed)";
  }

  // Reduced modulus, thesis eq. 5.5: E_r = sqrt(pi)/2 * S / sqrt(A).
  r.Er = std::sqrt(pi) / 2 * r.S / std::sqrt(r.A);
  // Sample modulus from 1/E_r = (1 - nu_s^2)/E_s + (1 - nu_i^2)/E_i (docs/model.md §10).
  const double indenterCompliance = (1 - o.indenterNu * o.indenterNu) / o.indenterE;
  const double sampleCompliance = 1 / r.Er - indenterCompliance;
  if (!(sampleCompliance > 0))
    fail("E_s would not be positive: E_r = " + num(r.Er / 1e9) +
         " GPa is at or above the indenter's own reduced modulus " +
         num(1 / indenterCompliance / 1e9) + " GPa");
  r.Es = (1 - o.sampleNu * o.sampleNu) / sampleCompliance;
  r.H = r.Pmax / r.A; // thesis eq. 5.6
  return r;
}

namespace {

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

// A line for an error message: at most 80 bytes, control bytes and non-ASCII as '?' (the file
// may be binary: no terminal control sequences, no line of megabytes).
std::string printable(std::string_view s) {
  std::string out(s.substr(0, 80));
  for (char& ch : out)
    if (ch < ' ' || ch > '~') ch = '?';
  return s.size() > 80 ? out + "..." : out;
}

std::vector<std::string_view> splitCells(std::string_view line) {
  std::vector<std::string_view> cells;
  for (std::size_t start = 0;;) {
    const auto comma = line.find(',', start);
    cells.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string_view::npos) return cells;
    start = comma + 1;
  }
}

} // namespace

PhCurve readPhCsv(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  if (!in || !std::getline(in, line))
    fail("cannot read '" + path + "' (missing, empty or unreadable)");

  const auto header = splitCells(line);
  const char* names[4] = {"time", "load", "depth", "reaction"};
  constexpr int required = 3; // reaction is optional
  std::size_t column[4];
  for (int k = 0; k < 4; ++k) {
    column[k] = header.size();
    for (std::size_t j = 0; j < header.size(); ++j) {
      if (header[j] != names[k]) continue;
      if (column[k] != header.size())
        fail(path + ":1: column '" + names[k] + "' appears more than once in the header");
      column[k] = j;
    }
    if (column[k] == header.size() && k < required)
      fail(path + ":1: no column '" + names[k] + "' in the header '" + printable(trim(line)) + "'");
  }

  PhCurve c;
  std::vector<double>* out[4] = {&c.t, &c.P, &c.h, &c.reaction};
  const int columns = column[required] == header.size() ? required : 4;
  for (std::size_t lineNo = 2; std::getline(in, line); ++lineNo) {
    if (trim(line).empty()) continue;
    const auto cells = splitCells(line);
    const auto where = path + ":" + std::to_string(lineNo) + ": ";
    if (cells.size() != header.size())
      fail(where + "row has " + std::to_string(cells.size()) + " cells, the header has " +
           std::to_string(header.size()));
    for (int k = 0; k < columns; ++k) {
      const auto cell = cells[column[k]];
      double x = 0;
      const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), x);
      if (cell.empty() || ec != std::errc{} || end != cell.data() + cell.size() ||
          !std::isfinite(x)) // from_chars reads nan and inf
        fail(where + "column '" + names[k] + "': '" + std::string(cell) +
             "' is not a valid number");
      out[k]->push_back(x);
    }
  }
  if (in.bad()) fail("error while reading '" + path + "'");
  return c;
}

} // namespace spall::analysis
