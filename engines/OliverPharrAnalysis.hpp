#pragma once
// The oliver_pharr engine: at the end of the run, the Oliver-Pharr analysis (docs/model.md §10,
// analysis/OliverPharr.hpp) of ph_recorder's P-h curve, read from memory (the same
// numbers as ph.csv). Its results go to summary.json (E_r, E_s, H, S, h_max, h_f, h_c, A) and to
// the run's report lines. h_f is the depth where the indenter lost contact (indenter_stop,
// docs/model.md §9), else the analysis's own (first zero reaction or zero load after the peak).
// Indenter radius and moduli come from the scene; the sample's Poisson ratio from the particle
// nearest to the indenter at the start (the surface layer, if the sample has several materials).
#include "analysis/OliverPharr.hpp"
#include "core/Config.hpp"
#include "core/Engine.hpp"
#include <optional>

namespace spall {

class IndenterStop;
class PhRecorder;

class OliverPharrAnalysis : public Engine {
public:
  explicit OliverPharrAnalysis(Params& p);
  Stage stage() const override { return Stage::Output; }
  void setup(Scene& s) override;
  void finish(Scene& s) override; // after the recorder's last row
  bool follows(const Engine& other) const override;
  void reportSummary(const Scene& s, std::map<std::string, std::string>& out) const override;
  std::string report(const Scene& s) const override;
  const std::optional<analysis::OliverPharrResult>& result() const { return result_; }

private:
  analysis::OliverPharrOptions opts_;
  std::string recorderLabel_;
  const PhRecorder* recorder_ = nullptr;
  const IndenterStop* stop_ = nullptr; // h_f at contact loss, if listed
  std::optional<analysis::OliverPharrResult> result_;
  double hf_ = 0;
  std::string hfSource_, error_;
};

} // namespace spall
