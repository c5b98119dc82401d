#pragma once
// The end of a nanoindentation run, docs/model.md §9. Once unloading has begun, the indenter can
// lose contact and fly off: the depth at that moment is h_f, and the run stops there
// (after_contact_loss = stop) or the indenter is held in place, all its axes blocked, until the
// end of the schedule (hold). The run also stops at the end of the indenter drive's schedule.
#include "core/Config.hpp"
#include "core/Engine.hpp"
#include "core/StateIO.hpp"
#include <optional>

namespace spall {

class IndenterDrive;

class IndenterStop : public Engine {
public:
  explicit IndenterStop(Params& p);
  Stage stage() const override { return Stage::AfterStep; }
  void setup(Scene& s) override;
  void step(Scene& s) override;
  void reportSummary(const Scene& s, std::map<std::string, std::string>& out) const override;
  bool readsContactForces() const override { return true; }
  bool endsRun() const override { return true; } // at the end of the schedule, or contact loss
  // The drive's step (indenter_depth's work term) must see the step before a hold.
  bool follows(const Engine& other) const override;
  SPALL_ENGINE_STATE(touched_, hf_, lostTime_, lostLoad_)

  std::optional<double> finalDepth() const { return hf_; } // h_f, once contact was lost
  double contactLostTime() const { return lostTime_; }     // [s], with finalDepth

private:
  bool holdAfterLoss_;
  IndenterDrive* drive_ = nullptr;
  bool touched_ = false;     // contact established at least once
  std::optional<double> hf_; // depth at contact loss
  double lostTime_ = 0, lostLoad_ = 0;
};

} // namespace spall
