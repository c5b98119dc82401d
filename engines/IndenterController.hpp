#pragma once
// Nanoindentation controller and P-h recorder, docs/model.md §9 (thesis 5.1, 5.3).
//
// mode = force (default): the indenter moves under indenter_load's P(t), the contacts and the
//   damping; this engine only measures.
// mode = depth: the depth follows h(t): in at `rate` to depth_max, hold, out at `rate` to zero.
//   The controller blocks the indenter's axis and sets its velocity every step so that the depth
//   at the end of the next step is h(t + dt) exactly; the contact reaction is the measured force.
//
// Every `interval` steps ph.csv gets a row: time [s], load [N] (force mode: the applied P(t);
// depth mode: the reaction), reaction [N] (contact force on the indenter, component
// opposing the load direction, so it equals the load at equilibrium), depth [m] (displacement
// along the load direction from the initial contact position, positive into the sample),
// broken_bonds, kinetic_energy [J], overlap_over_r_star_tool and overlap_over_r_star_particle
// (the Hertz validity monitor's current largest overlap / R* of tool-particle and of
// particle-particle contacts, docs/model.md §4), and lateral_drift [m] when the indenter is free
// sideways.
//
// Once unloading has begun, the indenter can lose contact and fly off (docs/model.md §9): the depth
// at that moment is h_f, and the run stops there (after_contact_loss = stop) or the indenter is
// held in place until the end of the schedule (hold). The run also stops at the end of the
// schedule.
#include "analysis/OliverPharr.hpp"
#include "core/Config.hpp"
#include "core/CsvSeries.hpp"
#include "core/Engine.hpp"
#include <optional>

namespace spall {

class HertzLaw;

class IndenterLoad;

class IndenterController : public Engine {
public:
  enum class Mode { Force, Depth };
  explicit IndenterController(Params& p);
  Stage stage() const override { return Stage::AfterStep; }
  void setup(Scene& s) override;
  void step(Scene& s) override;
  void finish(Scene& s) override;
  void reportEnergy(const Scene&, EnergyLedger& l) const override;
  void reportSummary(const Scene& s, std::map<std::string, std::string>& out) const override;
  bool readsContactForces() const override { return true; }
  bool endsRun() const override { return true; } // at the end of the schedule, or contact loss
  std::string progress(const Scene& s) const override;
  SPALL_ENGINE_STATE(touched_, held_, hMax_, driftMax_, hf_, lostTime_, lostLoad_, work_, csv_,
                     lastRow_, curve_.t, curve_.P, curve_.h, curve_.reaction)

  Mode mode() const { return mode_; }
  // End of the depth schedule h(t) [s] (depth mode).
  double depthScheduleEnd() const { return 2 * depthMax_ / rate_ + hold_; }
  double depthSchedule(double t) const;  // h(t) [m]
  double depth(const Scene& s) const;    // current depth [m]
  double reaction(const Scene& s) const; // current contact reaction [N]
  double load(const Scene& s) const;     // the load column: applied P(t) or the reaction [N]
  // Deepest point reached at any time, dynamic overshoot included [m] (Oliver-Pharr's h_max is
  // the depth at the end of the hold at P_max).
  double maxDepth() const { return hMax_; }
  std::optional<double> finalDepth() const { return hf_; } // h_f, once contact was lost
  // The rows of ph.csv so far (time, load, depth, reaction), for the analysis at the end of a run.
  const analysis::PhCurve& curve() const { return curve_; }

private:
  const HertzLaw* hertz_ = nullptr; // validity monitor columns
  void record(const Scene& s);
  bool unloading(const Scene& s) const;
  double endTime() const;
  void prescribeVelocity(Scene& s); // depth mode

  Mode mode_;
  std::int64_t interval_;
  double depthMax_, rate_, hold_;
  Vec3 depthDir_;
  bool holdAfterLoss_;

  const IndenterLoad* load_ = nullptr;
  Index ind_ = -1;
  Vec3 dir_ = Vec3::Zero(), x0_ = Vec3::Zero();
  int axis_ = 2;         // blocked axis in depth mode
  bool lateral_ = false; // indenter free perpendicular to the load: record lateral_drift
  bool touched_ = false; // contact established at least once
  bool held_ = false;    // held in place after contact loss
  double hMax_ = 0, driftMax_ = 0;
  std::optional<double> hf_; // depth at contact loss
  double lostTime_ = 0, lostLoad_ = 0;
  double work_ = 0; // depth mode: work of the prescribed motion [J]
  CsvSeries csv_;
  analysis::PhCurve curve_;
  std::int64_t lastRow_ = -1;
};

} // namespace spall
