#pragma once
// VtkRecorder: writes the particle and bond series as .vtp frames plus ParaView .pvd collections
// The header has no VTK includes: VTK stays in
// VtkRecorder.cpp and VtkReader.cpp.
//
// Each frame is copied from the scene on the simulation thread and written on a TBB task, so a
// slow disk does not stall the steps; at most one write is in flight, which bounds memory to one
// snapshot. Writing only reads the scene, so output never changes the physics. `groups` selects
// the body groups written (default all); bonds are written between written bodies.
#include "core/Config.hpp"
#include "core/PeriodicRecorder.hpp"
#include <cstdint>
#include <memory>
#include <string>

namespace spall {

class VtkRecorder : public PeriodicRecorder {
public:
  explicit VtkRecorder(Params& p);
  ~VtkRecorder() override; // waits for a write still in flight

  void step(Scene& scene) override; // a frame every `interval` steps
  void reportSummary(const Scene&, std::map<std::string, std::string>& out) const override;
  // Frame count and the .pvd entries: a resumed run continues the series (frame files are named
  // by frame number, so frames written after the checkpoint are overwritten).
  void saveState(StateWriter& w) const override;
  void restoreState(StateReader& r) override;

  enum class BondMode { All, Broken, None };

private:
  void open(Scene& scene) override;         // creates the directory
  void record(const Scene& scene) override; // snapshot now, write asynchronously
  void close(Scene& scene) override;        // waits for the disk

  std::string dir_;
  BondMode bonds_;
  std::string compression_;
  std::size_t frames_ = 0; // frames taken
  struct Impl;             // snapshot, task group, .pvd entries (keeps TBB/VTK out of here)
  std::unique_ptr<Impl> impl_;
};

} // namespace spall
