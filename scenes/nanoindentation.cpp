// spall-nanoindent: the nanoindentation scene (docs/model.md §9-10, thesis chapter 5). Runs the
// scene of scenes/nanoindentation.ini with a preset (scenes/presets/nanoindentation_*.ini), then
// analyses the P-h curve (ph.csv) with Oliver-Pharr and writes every result to summary.json.
#include "NanoindentationBase.hpp"
#include "NanoindentationDefault.hpp"
#include "NanoindentationSmoke.hpp"
#include "NanoindentationThesis.hpp"
#include "NanoindentationThesisFullProcedure.hpp"
#include "NanoindentationThesisProcedure.hpp"
#include "OliverPharr.hpp"
#include "core/Json.hpp"
#include "core/Scene.hpp"
#include "core/SceneFile.hpp"
#include "engines/IndenterController.hpp"
#include "engines/IndenterLoad.hpp"
#include "scenes/CommandLine.hpp"
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <utility>

using namespace spall;
namespace op = spall::analysis;

namespace {

const char* kUsage =
    "spall-nanoindent [scene.ini] [--preset default|thesis|thesis_procedure|thesis_full_procedure|"
    "smoke]\n  [--set section.key=value]...\n"
    "Force-controlled (or depth-controlled) nanoindentation of a porous bonded YSZ block by a\n"
    "sapphire sphere; writes ph.csv, ruptures.csv, energy.csv, vtk/ and summary.json with the\n"
    "Oliver-Pharr results (E_r, E_s, H, S, h_max, h_f, h_c, A) into run.output.";

// Length of the indentation schedule, from the engines' own parameter reading on a copy of the
// configuration (one source of truth for the defaults): run.duration [s], or run.steps when the
// load schedule is given in time steps. nullopt without a controller.
std::optional<std::pair<std::string, std::string>> scheduleLength(Config cfg) {
  std::string controller, load;
  for (const auto& e : engineList(cfg)) {
    if (e.type == "indenter_controller") controller = e.label;
    if (e.type == "indenter_load") load = e.label;
  }
  if (controller.empty()) return std::nullopt;
  Params pc(cfg, controller);
  const IndenterController c(pc);
  if (c.mode() == IndenterController::Mode::Depth)
    return std::pair{"run.duration", json::number(c.depthScheduleEnd())};
  if (load.empty()) return std::nullopt; // the controller's setup reports the missing engine
  Params pl(cfg, load);
  const IndenterLoad l(pl);
  if (const auto steps = l.scheduleSteps()) return std::pair{"run.steps", std::to_string(*steps)};
  return std::pair{"run.duration", json::number(l.endTime())};
}

op::OliverPharrOptions readAnalysisOptions(Config& cfg) {
  Params a(cfg, "analysis");
  op::OliverPharrOptions o;
  o.fitFraction = a.real("fit_fraction", 0.7, Range{0, 1, true, true},
                         "unloading points with P >= fit_fraction P_max enter the stiffness "
                         "fit (docs/model.md §10) [-]");
  o.theta = a.real("theta", 0.75, Range::nonNegative(),
                   "geometric constant in h_c = h_max - theta P_max / S (thesis eq. 5.10) [-]");
  o.area = a.choice("area", "exact", {"exact", "printed"},
                    "contact area: exact cap pi (2 R h_c - h_c^2) (thesis eq. 5.7) or pi R h_c "
                    "as printed (eq. 5.11)") == "exact"
               ? op::OliverPharrOptions::Area::ExactCap
               : op::OliverPharrOptions::Area::Printed;
  return o;
}

// Indenter radius and moduli from the scene; the sample's Poisson ratio from the particle the
// indenter touched first (the surface layer, if the sample has several materials).
void takeMaterials(const Scene& s, Index ind, op::OliverPharrOptions& o) {
  const Bodies& b = s.bodies;
  o.indenterRadius = b.r[ind];
  o.indenterE = s.material(b.material[ind]).E;
  o.indenterNu = s.material(b.material[ind]).nu;
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (b.group[k] != BodyGroup::Particle) continue;
    const double gap = (b.x0[k] - b.x0[ind]).norm() - b.r[k] - b.r[ind];
    if (gap < nearest) nearest = gap, o.sampleNu = s.material(b.material[k]).nu;
  }
}

int run(int argc, char** argv) {
  const std::map<std::string, std::string> presets{
      {"default", kNanoindentationDefault},
      {"thesis", kNanoindentationThesis},
      {"thesis_procedure", kNanoindentationThesisProcedure},
      {"thesis_full_procedure", kNanoindentationThesisFullProcedure},
      {"smoke", kNanoindentationSmoke}};
  auto cl = parseCommandLine(argc, argv, kUsage, kNanoindentationBase, presets);
  if (cl.stop) return 0;
  Config& cfg = cl.config;
  // Analysis keys are read before the runner checks that every key was used.
  op::OliverPharrOptions opts = readAnalysisOptions(cfg);
  if (!cfg.has("run.duration") && !cfg.has("run.steps"))
    if (const auto length = scheduleLength(cfg))
      cfg.setValue(length->first, length->second, "end of the indentation schedule");

  Runner runner(cfg, cl.options);
  Scene& scene = runner.scene();
  runner.progressExtra = [](const Scene& s) {
    const auto* c = s.find<IndenterController>();
    if (!c) return std::string();
    char buf[96];
    std::snprintf(buf, sizeof buf, "P %.4g mN  h %.4g nm ", c->load(s) * 1e3, c->depth(s) * 1e9);
    return std::string(buf);
  };
  runner.execute();

  const auto* ctrl = scene.find<IndenterController>();
  std::map<std::string, std::string> extra;
  extra["broken_bonds"] = std::to_string(scene.ruptures.size());
  std::printf("spall-nanoindent: %lld steps (%.4g ns), %zu bodies, %zu bonds broken, wall %.1f s "
              "(%s)\n",
              static_cast<long long>(scene.stepIndex), scene.time * 1e9, scene.bodies.size(),
              scene.ruptures.size(), runner.wallSeconds(),
              scene.stopRequested() ? scene.stopReason().c_str() : "completed");
  try {
    if (!ctrl) throw op::AnalysisError("no indenter_controller in engines.list, so no ph.csv");
    takeMaterials(scene, scene.bodies.unique(BodyGroup::Indenter, "analysis"), opts);
    const op::OliverPharrResult r =
        op::analyze(op::readPhCsv(runner.outputDir() + "/ph.csv"), opts);
    // docs/model.md §9: h_f is the depth where contact is lost; without a loss, the analysis's h_f
    // (the first zero reaction, or zero load, after the peak).
    const double hf = ctrl->finalDepth().value_or(r.hf);
    extra["P_max_N"] = json::number(r.Pmax);
    extra["h_max_m"] = json::number(r.hmax);
    extra["h_f_m"] = json::number(hf);
    extra["h_f_source"] = json::quote(ctrl->finalDepth() ? "contact loss" : r.hfSource);
    extra["S_N_per_m"] = json::number(r.S);
    extra["h_c_m"] = json::number(r.hc);
    extra["A_m2"] = json::number(r.A);
    extra["area_formula"] = json::quote(r.areaFormula);
    extra["fit_points"] = std::to_string(r.nFit);
    extra["E_r_Pa"] = json::number(r.Er);
    extra["E_s_Pa"] = json::number(r.Es);
    extra["H_Pa"] = json::number(r.H);
    std::printf("  P_max %.4g mN  h_max %.4g nm  h_f %.4g nm  h_c %.4g nm  S %.4g N/m  A %.4g "
                "nm^2 (%s)\n",
                r.Pmax * 1e3, r.hmax * 1e9, hf * 1e9, r.hc * 1e9, r.S, r.A * 1e18,
                r.areaFormula.c_str());
    std::printf("  E_r = %.4g GPa  E_s = %.4g GPa  H = %.4g GPa\n", r.Er * 1e-9, r.Es * 1e-9,
                r.H * 1e-9);
  } catch (const op::AnalysisError& e) {
    extra["analysis_error"] = json::quote(e.what());
    std::printf("  the P-h curve cannot be analysed: %s\n", e.what());
  }
  runner.writeSummary(extra);
  std::printf("  results in %s\n", runner.outputDir().c_str());
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  return guardedMain("spall-nanoindent", [&] { return run(argc, argv); });
}
