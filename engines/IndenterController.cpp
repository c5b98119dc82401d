#include "engines/IndenterController.hpp"
#include "core/Error.hpp"
#include "core/Json.hpp"
#include "core/Registry.hpp"
#include "core/Scene.hpp"
#include "engines/HertzLaw.hpp"
#include "engines/IndenterLoad.hpp"
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace spall {

IndenterController::IndenterController(Params& p)
    : mode_(p.choice("mode", "force", {"force", "depth"},
                     "force: follow indenter_load's P(t); depth: prescribe h(t)") == "force"
                ? Mode::Force
                : Mode::Depth),
      interval_(p.integer("interval", 50, Range::closed(1, 1e12), "steps between rows of ph.csv")),
      depthMax_(p.real("depth_max", 20e-9, Range::positive(), "depth mode: maximum depth [m]")),
      rate_(p.real("rate", 1.0, Range::positive(),
                   "depth mode: indentation and retraction rate [m/s]")),
      hold_(p.real("hold_time", 4e-9, Range::nonNegative(), "depth mode: hold at depth_max [s]")),
      depthDir_(p.vec3("direction", Vec3(0, 0, -1),
                       "depth mode: indentation direction, along an axis (force mode uses "
                       "indenter_load.direction)")),
      holdAfterLoss_(p.choice("after_contact_loss", "stop", {"stop", "hold"},
                              "when the indenter loses contact during unloading: stop the run, "
                              "or hold the indenter in place until the end of the schedule") ==
                     "hold") {
  if (mode_ == Mode::Depth) {
    const Vec3 a = depthDir_.cwiseAbs();
    if (a.maxCoeff(&axis_) <= 0 || a.sum() != a[axis_])
      p.fail("direction", "depth control blocks one axis: give +-x, +-y or +-z");
  }
}

void IndenterController::setup(Scene& s) {
  // The contact force comes from the scene; the Hertz validity columns from the Hertz law.
  hertz_ = s.find<HertzLaw>();
  if (!hertz_)
    throw ConfigError(label() +
                      " records the Hertz validity monitor: add hertz_law to engines.list");
  ind_ = s.bodies.unique(BodyGroup::Indenter, label());
  load_ = s.find<IndenterLoad>();
  Bodies& b = s.bodies;
  x0_ = b.x0[ind_];
  if (mode_ == Mode::Force) {
    if (!load_)
      throw ConfigError(label() + ": mode = force needs indenter_load in engines.list (or use "
                                  "mode = depth)");
    dir_ = load_->direction();
  } else {
    if (load_)
      throw ConfigError(label() + ": mode = depth prescribes the motion; remove indenter_load "
                                  "from engines.list");
    dir_ = depthDir_.normalized();
    b.blocked[ind_] |= static_cast<std::uint8_t>(1u << axis_);
    prescribeVelocity(s);
  }
  for (int k = 0; k < 3; ++k)
    lateral_ |= !(b.blocked[ind_] & (1u << k)) && std::abs(dir_[k]) < 1 - 1e-12;
  std::vector<std::string> cols{"time",
                                "load",
                                "reaction",
                                "depth",
                                "broken_bonds",
                                "kinetic_energy",
                                "overlap_over_r_star_tool",
                                "overlap_over_r_star_particle"};
  if (lateral_) cols.push_back("lateral_drift");
  csv_.open(s.outputDir + "/ph.csv", cols);
  record(s);
}

double IndenterController::depthSchedule(double t) const {
  const double tIn = depthMax_ / rate_;
  if (t <= 0) return 0;
  if (t < tIn) return rate_ * t;
  if (t < tIn + hold_) return depthMax_;
  return std::max(0.0, depthMax_ - rate_ * (t - tIn - hold_));
}

double IndenterController::depth(const Scene& s) const {
  return (s.bodies.x[ind_] - x0_).dot(dir_);
}

double IndenterController::reaction(const Scene& s) const {
  return -s.contactForceOn(ind_).dot(dir_);
}

double IndenterController::load(const Scene& s) const {
  return mode_ == Mode::Force ? load_->load(s.time) : reaction(s);
}

bool IndenterController::unloading(const Scene& s) const {
  return mode_ == Mode::Force ? load_->unloading(s.time) : s.time > depthMax_ / rate_ + hold_;
}

double IndenterController::endTime() const {
  return mode_ == Mode::Force ? load_->endTime() : depthScheduleEnd();
}

void IndenterController::prescribeVelocity(Scene& s) {
  // The blocked component keeps its velocity through the RK4 step, so this velocity lands the
  // indenter on h(t + dt) exactly, without drift.
  Bodies& b = s.bodies;
  const double vOld = b.v[ind_][axis_];
  const double target = depthSchedule(s.time + s.dt);
  const double vNew = dir_[axis_] * (target - depth(s)) / s.dt;
  work_ += 0.5 * b.m[ind_] * (vNew * vNew - vOld * vOld);
  b.v[ind_][axis_] = vNew;
}

void IndenterController::record(const Scene& s) {
  const Vec3 u = s.bodies.x[ind_] - x0_;
  std::vector<double> row{s.time,
                          load(s),
                          reaction(s),
                          u.dot(dir_),
                          static_cast<double>(s.ruptures.size()),
                          s.kineticEnergy(),
                          hertz_->validity().current(ContactClass::ToolParticle),
                          hertz_->validity().current(ContactClass::ParticleParticle)};
  if (lateral_) row.push_back((u - u.dot(dir_) * dir_).norm());
  csv_.row(row);
  curve_.t.push_back(row[0]), curve_.P.push_back(row[1]), curve_.reaction.push_back(row[2]);
  curve_.h.push_back(row[3]);
  lastRow_ = s.stepIndex;
}

void IndenterController::step(Scene& s) {
  Bodies& b = s.bodies;
  if (mode_ == Mode::Depth && !held_) // the prescribed motion's work over the step just taken
    work_ -= b.f[ind_][axis_] * b.v[ind_][axis_] * s.dt;
  const double h = depth(s);
  hMax_ = std::max(hMax_, h);
  if (lateral_) {
    const Vec3 u = b.x[ind_] - x0_;
    driftMax_ = std::max(driftMax_, (u - u.dot(dir_) * dir_).norm());
  }
  const bool inContact = s.contactsOf(ind_) > 0;
  touched_ |= inContact;
  if (!hf_ && touched_ && !inContact && unloading(s)) {
    hf_ = h, lostTime_ = s.time, lostLoad_ = load(s);
    record(s);
    char why[160];
    std::snprintf(why, sizeof why,
                  "indenter lost contact during unloading at t = %.6g s, h_f = %.6g m", s.time, h);
    if (!holdAfterLoss_) s.requestStop(why);
    held_ = holdAfterLoss_;
    if (held_) b.blocked[ind_] = kBlockAll, b.v[ind_].setZero();
  }
  if (mode_ == Mode::Depth && !held_) prescribeVelocity(s);
  if (s.time + 0.5 * s.dt >= endTime()) {
    if (!s.stopRequested()) s.requestStop("end of the indentation schedule");
    if (lastRow_ != s.stepIndex) record(s);
  }
  if (s.stepIndex % interval_ == 0 && lastRow_ != s.stepIndex) record(s);
}

std::string IndenterController::progress(const Scene& s) const {
  char buf[96];
  std::snprintf(buf, sizeof buf, "P %.4g mN  h %.4g nm  schedule %.0f %% ", load(s) * 1e3,
                depth(s) * 1e9, 100 * s.time / endTime());
  return buf;
}

void IndenterController::finish(Scene& s) {
  if (lastRow_ != s.stepIndex) record(s);
  csv_.close();
}

void IndenterController::reportEnergy(const Scene&, EnergyLedger& l) const {
  if (mode_ == Mode::Depth) l.externalWork["external"] += work_;
}

void IndenterController::reportSummary(const Scene&,
                                       std::map<std::string, std::string>& out) const {
  out["indenter_mode"] = json::quote(mode_ == Mode::Force ? "force" : "depth");
  out["indenter_h_max_m"] = json::number(hMax_);
  out["indenter_contact_lost"] = hf_ ? "true" : "false";
  out["indenter_h_f_m"] = hf_ ? json::number(*hf_) : "null";
  if (hf_) {
    out["indenter_contact_lost_time_s"] = json::number(lostTime_);
    out["indenter_contact_lost_load_N"] = json::number(lostLoad_);
  }
  if (lateral_) out["indenter_lateral_drift_max_m"] = json::number(driftMax_);
}

SPALL_REGISTER_ENGINE(
    IndenterController, "indenter_controller",
    "nanoindentation control (force or depth), ph.csv, contact loss (docs/model.md §9)");

} // namespace spall
