#pragma once
// MPI for the ptvr process (issue #19): started when the process was launched by mpirun
// (OpenMPI's or a PMI launcher's environment), never otherwise, so a plain `ptvr render`
// pays nothing for the MPI front end. One per process, made in main().
#include <string>
#include <vector>

namespace ptvr::mpi {

// Whether mpirun (or another MPI launcher) started this process.
bool launchedByMpirun();

class MpiSession {
public:
  MpiSession(int* argc, char*** argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  // The OpenMP threads this rank set for itself (cores / ranks on this machine), 0 when
  // OMP_NUM_THREADS chose.
  int localThreads() const { return localThreads_; }
  // The session main() made; null when the process runs alone.
  static MpiSession* current();

  // Every rank passes its own `error` ("" when it has none); all get back the first
  // rank's error with its rank number ("rank 2: ..."; an error that begins so already
  // keeps its text), or "" when no rank has one. A collective: every rank must call it.
  std::string agreeOnError(const std::string& error) const;
  // Throws Error on every rank when `text` (e.g. the command line, the bricks) is not the same on all
  // ranks, naming the first rank that differs from rank 0.
  void requireSame(const std::string& what, const std::string& text) const;
  // Rank 0 gets every rank's `value`; the others an empty vector.
  std::vector<double> gather(double value) const;

private:
  int rank_ = 0, size_ = 1, localThreads_ = 0;
};

}  // namespace ptvr::mpi
