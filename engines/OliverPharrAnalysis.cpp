#include "engines/OliverPharrAnalysis.hpp"
#include "core/Error.hpp"
#include "core/Json.hpp"
#include "core/Registry.hpp"
#include "core/Scene.hpp"
#include "engines/IndenterDrive.hpp"
#include "engines/IndenterStop.hpp"
#include "engines/PhRecorder.hpp"
#include <cstdio>
#include <limits>

namespace spall {

namespace op = analysis;

OliverPharrAnalysis::OliverPharrAnalysis(Params& p)
    : recorderLabel_(p.text("recorder", "",
                            "label of the ph_recorder whose P-h curve is analysed (empty: the "
                            "only one)")) {
  if (p.config().has(p.key("controller")))
    p.fail("controller", "is now recorder: the label of the ph_recorder whose curve is analysed");
  opts_.fitFraction = p.real("fit_fraction", 0.7, Range{0, 1, true, true},
                             "unloading points with P >= fit_fraction P_max enter the stiffness "
                             "fit (docs/model.md §10) [-]");
  opts_.theta = p.real("theta", 0.75, Range::nonNegative(),
                       "geometric constant in h_c = h_max - theta P_max / S (thesis eq. 5.10) [-]");
  opts_.area = p.choice("area", "exact", {"exact", "printed"},
                        "contact area: exact cap pi (2 R h_c - h_c^2) (thesis eq. 5.7) or pi R h_c "
                        "as printed (eq. 5.11)") == "exact"
                   ? op::OliverPharrOptions::Area::ExactCap
                   : op::OliverPharrOptions::Area::Printed;
}

void OliverPharrAnalysis::setup(Scene& s) {
  recorder_ = s.find<PhRecorder>(recorderLabel_);
  if (!recorder_)
    throw ConfigError(label() + " analyses a ph_recorder's P-h curve: add one to engines.list" +
                      (recorderLabel_.empty() ? "" : " labelled " + recorderLabel_));
  stop_ = s.find<IndenterStop>();
  // Indenter radius and moduli; the sample's Poisson ratio from the particle the indenter
  // touches first.
  const Bodies& b = s.bodies;
  const Index ind = indenterDrive(s, label()).indenter();
  opts_.indenterRadius = b.r[ind];
  opts_.indenterE = s.material(b.material[ind]).E;
  opts_.indenterNu = s.material(b.material[ind]).nu;
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (b.isTool(static_cast<Index>(k))) continue;
    const double gap = (b.x0[k] - b.x0[ind]).norm() - b.r[k] - b.r[ind];
    if (gap < nearest) nearest = gap, opts_.sampleNu = s.material(b.material[k]).nu;
  }
}

// Both run at the output stage in list order: the analysis needs the recorder's last row.
bool OliverPharrAnalysis::follows(const Engine& other) const {
  return dynamic_cast<const PhRecorder*>(&other) &&
         (recorderLabel_.empty() || other.label() == recorderLabel_);
}

void OliverPharrAnalysis::finish(Scene&) {
  try {
    result_ = op::analyze(recorder_->curve(), opts_);
    const auto lost = stop_ ? stop_->finalDepth() : std::nullopt;
    hf_ = lost.value_or(result_->hf);
    hfSource_ = lost ? "contact loss" : result_->hfSource;
  } catch (const op::AnalysisError& e) {
    error_ = e.what();
  }
}

void OliverPharrAnalysis::reportSummary(const Scene&,
                                        std::map<std::string, std::string>& out) const {
  if (!result_) {
    out["analysis_error"] = json::quote(error_);
    return;
  }
  const op::OliverPharrResult& r = *result_;
  out["P_max_N"] = json::number(r.Pmax);
  out["h_max_m"] = json::number(r.hmax);
  out["h_f_m"] = json::number(hf_);
  out["h_f_source"] = json::quote(hfSource_);
  out["S_N_per_m"] = json::number(r.S);
  out["h_c_m"] = json::number(r.hc);
  out["A_m2"] = json::number(r.A);
  out["area_formula"] = json::quote(r.areaFormula);
  out["fit_points"] = std::to_string(r.nFit);
  out["E_r_Pa"] = json::number(r.Er);
  out["E_s_Pa"] = json::number(r.Es);
  out["H_Pa"] = json::number(r.H);
}

std::string OliverPharrAnalysis::report(const Scene&) const {
  if (!result_) return "  the P-h curve cannot be analysed: " + error_ + "\n";
  const op::OliverPharrResult& r = *result_;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "  P_max %.4g mN  h_max %.4g nm  h_f %.4g nm  h_c %.4g nm  S %.4g N/m  A %.4g "
                "nm^2 (%s)\n  E_r = %.4g GPa  E_s = %.4g GPa  H = %.4g GPa\n",
                r.Pmax * 1e3, r.hmax * 1e9, hf_ * 1e9, r.hc * 1e9, r.S, r.A * 1e18,
                r.areaFormula.c_str(), r.Er * 1e-9, r.Es * 1e-9, r.H * 1e-9);
  return buf;
}

SPALL_REGISTER_ENGINE(
    OliverPharrAnalysis, "oliver_pharr",
    "Oliver-Pharr analysis of the P-h curve at the end of the run (docs/model.md §10)");

} // namespace spall
