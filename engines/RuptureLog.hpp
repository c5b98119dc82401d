#pragma once
// Writes every committed bond rupture to ruptures.csv (step, time, bond, the two body ids,
// midpoint, cause) as the run goes on.
#include "core/AtomicFile.hpp"
#include "core/Config.hpp"
#include "core/Engine.hpp"
#include <memory>
#include <string>
#include <vector>

namespace spall {

class RuptureLog : public Engine {
public:
  explicit RuptureLog(Params&) {}
  Stage stage() const override { return Stage::Output; }
  void setup(Scene& s) override;
  void step(Scene& s) override;
  void finish(Scene& s) override;
  void saveState(StateWriter& w) const override;
  void restoreState(StateReader& r) override;

private:
  std::unique_ptr<AtomicFile> file_;
  std::size_t written_ = 0;
  std::vector<std::string> blocks_; // rows being formatted (step)
};

} // namespace spall
