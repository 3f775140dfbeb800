#include "telos/scenarios/mpi_launch.hpp"

#include <cstdlib>

namespace telos::scenarios {

bool launched_by_mpirun() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMIX_RANK") != nullptr ||
         std::getenv("PMI_RANK") != nullptr;
}

}  // namespace telos::scenarios
