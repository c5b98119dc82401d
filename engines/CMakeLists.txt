# The built-in engines: one file pair per engine, named after what it models; each registers
# itself with one SPALL_REGISTER_ENGINE line in its .cpp. A new engine is one line here.
add_library(spall_engines OBJECT
  BondForce.cpp
  BondLaw.cpp
  BoundaryConditions.cpp
  Collider.cpp
  ElasticPlasticContact.cpp
  EnergyTracker.cpp
  HertzLaw.cpp
  HertzValidity.cpp
  ImpactRecorder.cpp
  IndenterDepth.cpp
  IndenterDrive.cpp
  IndenterLoad.cpp
  IndenterStop.cpp
  Integrator.cpp
  LatticeBonds.cpp
  LocalDamper.cpp
  OliverPharrAnalysis.cpp
  PhRecorder.cpp
  Rk4Integrator.cpp
  RuptureLimit.cpp
  RuptureLog.cpp
  SpallDetector.cpp
  VelocityVerlet.cpp
  VtkErrors.cpp
  VtkReader.cpp
  VtkRecorder.cpp)
target_link_libraries(spall_engines PUBLIC spall_core)
target_sources(spall PRIVATE $<TARGET_OBJECTS:spall_engines>)

# VTK stays in the adapter (VtkRecorder.cpp, VtkErrors.cpp, VtkReader.cpp): no other file includes its headers.
target_link_libraries(spall_engines PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
target_link_libraries(spall PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
vtk_module_autoinit(TARGETS spall_engines MODULES VTK::CommonCore VTK::CommonDataModel VTK::IOXML)

# The bond and contact passes vectorise only with a sqrt that need not set errno (g++ 12 reports
# "control flow in loop" otherwise); nothing in spall reads errno.
set_source_files_properties(BondForce.cpp HertzLaw.cpp HertzValidity.cpp LatticeBonds.cpp TARGET_DIRECTORY spall_engines
                            PROPERTIES COMPILE_OPTIONS -fno-math-errno)
# The lattice pass's explicit vectors (core/VectorClones.hpp Lanes) are returned by file-local
# inline functions: the note that 64-byte returns change the ABI in the baseline clone concerns no
# call between files.
set_property(SOURCE LatticeBonds.cpp TARGET_DIRECTORY spall_engines APPEND PROPERTY COMPILE_OPTIONS
             -Wno-psabi)
