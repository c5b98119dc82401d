#pragma once
// What the P-h recorder and the indentation stop read from the engine that drives the indenter,
// docs/model.md §9: indenter_load (force schedule P(t)) or indenter_depth (depth schedule h(t)).
// A scene has exactly one.
#include "core/Config.hpp"
#include "core/Types.hpp"
#include <string>

namespace spall {

class Scene;

class IndenterDrive {
public:
  virtual Index indenter() const = 0;        // the one body of the group `indenter` names
  virtual const Vec3& direction() const = 0; // unit, into the sample
  virtual double
  load(const Scene&) const = 0;               // ph.csv's load: the applied P(t) or the reaction [N]
  virtual bool unloading(double t) const = 0; // past the hold at the maximum
  virtual double endTime() const = 0;         // end of the schedule [s]
  // Displacement along the direction from the initial position, positive into the sample [m].
  double depth(const Scene& s) const;
  // Contact force on the indenter opposing the direction: the load at equilibrium [N].
  double reaction(const Scene& s) const;
  // Holds the indenter in place from now on, all axes blocked and at rest (indenter_stop after
  // contact loss); a drive that moves the indenter itself stops doing so.
  virtual void hold(Scene& s);

protected:
  explicit IndenterDrive(Params& p); // reads `indenter`, the indenter's body group
  ~IndenterDrive() = default;
  // The one body of that group (at setup); ConfigError naming `user` otherwise.
  Index findIndenter(const Scene& s, const std::string& user) const;

private:
  GroupId group_;
};

// The scene's one indenter drive; ConfigError naming `user` if there is none or more than one.
IndenterDrive& indenterDrive(const Scene& s, const std::string& user);

} // namespace spall
