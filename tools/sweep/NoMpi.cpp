// spall-sweep built without Boost.MPI: a launch under mpirun is refused instead of every rank
// running the whole sweep.
#include "SweepMain.hpp"
#include "core/Error.hpp"

namespace spall::sweep {

int runMpi(int, char**, const Sweep&, bool) {
  throw ConfigError("this spall-sweep was built without MPI (install libboost-mpi-dev and "
                    "rebuild)");
}

} // namespace spall::sweep
