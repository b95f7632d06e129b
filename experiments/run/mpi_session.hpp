#pragma once
// MPI for `mpirun -np N pedilab run ...`: ranks share the points, and every finished row travels
// to rank 0, the only writer. Without mpirun (no launcher in the environment) the run is a
// single process and MPI is not initialised at all. Only the main thread calls MPI.

#include <optional>
#include <string>

namespace pedilab {

class MpiSession {
 public:
  MpiSession(int* argc, char*** argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool distributed() const { return size_ > 1; }

  // Rank 0's word to all: the text (e.g. the list of points still to do) reaches every rank.
  std::string broadcast(const std::string& text) const;
  // Whether every rank reports ok (an error on any rank stops all).
  bool all_ok(bool ok) const;

  void send_row(const std::string& row) const;  // to rank 0
  void send_done() const;                       // to rank 0: this rank has no more rows
  // Rank 0: a row or a done message from any rank, if one is waiting.
  struct Message {
    bool done = false;
    std::string row;
  };
  std::optional<Message> poll() const;

 private:
  [[maybe_unused]] bool initialised_ = false;  // unused in a build without MPI (mpi_session_single.cpp)
  int rank_ = 0;
  int size_ = 1;
};

}  // namespace pedilab
