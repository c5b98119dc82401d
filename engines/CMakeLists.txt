# Built-in engines are part of libspall (one file pair per engine, named after what it models).
target_sources(spall PRIVATE
  BondForce.cpp BoundaryConditions.cpp Builtin.cpp Collider.cpp EnergyTracker.cpp HertzLaw.cpp
  HertzValidity.cpp Integrator.cpp LocalDamper.cpp Rk4Integrator.cpp RuptureLog.cpp SpatialHash.cpp
  VelocityVerlet.cpp)
include(vtk.cmake)
include(indentation.cmake OPTIONAL) # indenter load schedule and controller
include(impact.cmake OPTIONAL)      # fragment (spall) detection
# The bond and contact passes vectorise only with a sqrt that need not set errno (g++ 12 reports
# "control flow in loop" otherwise); nothing in spall reads errno.
set_source_files_properties(BondForce.cpp HertzLaw.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
