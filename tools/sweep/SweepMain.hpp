#pragma once
// The parts of spall-sweep shared by the local and the MPI drivers.
#include "Coordinator.hpp"

namespace spall::sweep {

// Statistics and tables of the finished runs, the failures on stderr; the exit code.
int finishSweep(const Sweep& s, const Coordinator& c);

// MPI driver (MpiSweep.cpp): every rank runs one run at a time, rank 0 hands out the runs and
// writes the tables. True when this process was started by an MPI launcher.
bool launchedByMpi();
int runMpi(int argc, char** argv, const Sweep& s, bool progress);

} // namespace spall::sweep
