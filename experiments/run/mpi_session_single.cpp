// A build without MPI (PEDILAB_WITH_MPI=OFF): every run is one process. Started by mpirun, it
// refuses rather than run the same points once per rank.
#include <cstdlib>
#include <stdexcept>

#include "experiments/run/mpi_session.hpp"

namespace pedilab {

MpiSession::MpiSession(int*, char***) {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    const char* size = std::getenv(v);
    if (size && std::atoi(size) > 1) {
      throw std::runtime_error("started by mpirun, but this pedilab was built with PEDILAB_WITH_MPI=OFF (one process only)");
    }
  }
}

MpiSession::~MpiSession() = default;

std::string MpiSession::broadcast(const std::string& text) const { return text; }

bool MpiSession::all_ok(bool ok) const { return ok; }

// A single process is rank 0: nothing is ever sent or waiting.
void MpiSession::send_row(const std::string&) const { throw std::logic_error("send_row without MPI"); }
void MpiSession::send_done() const { throw std::logic_error("send_done without MPI"); }
std::optional<MpiSession::Message> MpiSession::poll() const { return std::nullopt; }

}  // namespace pedilab
