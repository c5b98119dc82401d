#include "engines/IndenterStop.hpp"
#include "core/Json.hpp"
#include "core/Registry.hpp"
#include "core/Scene.hpp"
#include "engines/IndenterDrive.hpp"
#include <cstdio>

namespace spall {

IndenterStop::IndenterStop(Params& p)
    : holdAfterLoss_(p.choice("after_contact_loss", "stop", {"stop", "hold"},
                              "when the indenter loses contact during unloading: stop the run, "
                              "or hold the indenter in place until the end of the schedule") ==
                     "hold") {}

void IndenterStop::setup(Scene& s) {
  drive_ = &indenterDrive(s, label());
}

bool IndenterStop::follows(const Engine& other) const {
  return dynamic_cast<const IndenterDrive*>(&other) != nullptr;
}

void IndenterStop::step(Scene& s) {
  const Index ind = drive_->indenter();
  // The contact is looked at (the pair forces computed, Scene::pairForces) only while it can
  // change the outcome: until the first touch, and during unloading until it is lost.
  const bool unloading = drive_->unloading(s.time);
  const bool look = !hf_ && (!touched_ || unloading);
  const bool inContact = look && s.contactsOf(ind) > 0;
  touched_ |= inContact;
  if (look && touched_ && !inContact && unloading) {
    const double h = drive_->depth(s);
    hf_ = h, lostTime_ = s.time, lostLoad_ = drive_->load(s);
    s.markEvent(); // a row of ph.csv at this moment
    if (holdAfterLoss_) {
      drive_->hold(s);
    } else {
      char why[160];
      std::snprintf(why, sizeof why,
                    "indenter lost contact during unloading at t = %.6g s, h_f = %.6g m", s.time,
                    h);
      s.requestStop(why);
    }
  }
  if (s.time + 0.5 * s.dt >= drive_->endTime() && !s.stopRequested())
    s.requestStop("end of the indentation schedule");
}

void IndenterStop::reportSummary(const Scene&, std::map<std::string, std::string>& out) const {
  out["indenter_contact_lost"] = hf_ ? "true" : "false";
  out["indenter_h_f_m"] = hf_ ? json::number(*hf_) : "null";
  if (hf_) {
    out["indenter_contact_lost_time_s"] = json::number(lostTime_);
    out["indenter_contact_lost_load_N"] = json::number(lostLoad_);
  }
}

SPALL_RETIRED_ENGINE(IndenterController, "indenter_controller",
                     "was split by job: list indenter_load (mode = force) or indenter_depth "
                     "(mode = depth; its hold_time is now max_hold_time), then ph_recorder "
                     "(interval, ph.csv) and indenter_stop (after_contact_loss)");

SPALL_REGISTER_ENGINE(IndenterStop, "indenter_stop",
                      "ends nanoindentation at contact loss or the end of the schedule "
                      "(docs/model.md §9)");

} // namespace spall
