#include "mpi/MpiSession.h"

#include <mpi.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <thread>

#include <omp.h>
#include <cstring>

#include "core/Error.h"
#include "core/Hash.h"

namespace ptvr::mpi {

namespace {
MpiSession* g_session = nullptr;
}

bool launchedByMpirun() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(name)) return true;
  return false;
}

MpiSession::MpiSession(int* argc, char*** argv) {
  // Funneled: OpenMP threads and the brick reader work between MPI calls, which only the
  // main thread makes. MPI's own errors stay fatal (MPI_ERRORS_ARE_FATAL, the default): a
  // failed collective ends the whole job (mpirun says which rank), never a hang.
  int provided = 0;
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  g_session = this;
  // Ranks on one machine share its cores: unless OMP_NUM_THREADS says otherwise, each
  // rank's OpenMP loops get cores / (ranks on this machine), at least one.
  if (!std::getenv("OMP_NUM_THREADS")) {
    MPI_Comm local;
    MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &local);
    int here = 1;
    MPI_Comm_size(local, &here);
    MPI_Comm_free(&local);
    const int cores = std::max(1, int(std::thread::hardware_concurrency()));
    localThreads_ = std::max(1, cores / std::max(1, here));
    omp_set_num_threads(localThreads_);
  }
}

MpiSession::~MpiSession() {
  g_session = nullptr;
  MPI_Finalize();
}

MpiSession* MpiSession::current() { return g_session; }

namespace {

bool namesItsRank(const std::string& text) {
  if (text.rfind("rank ", 0) != 0) return false;
  std::size_t i = 5;
  while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) ++i;
  return i > 5 && text.compare(i, 2, ": ") == 0;
}

}  // namespace

std::string MpiSession::agreeOnError(const std::string& error) const {
  // The lowest rank with an error, then its text.
  const int mine = error.empty() ? size_ : rank_;
  int first = size_;
  MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (first == size_) return "";
  int length = rank_ == first ? int(error.size()) : 0;
  MPI_Bcast(&length, 1, MPI_INT, first, MPI_COMM_WORLD);
  std::string text(std::size_t(length), '\0');
  if (rank_ == first) text = error;
  MPI_Bcast(text.data(), length, MPI_CHAR, first, MPI_COMM_WORLD);
  // An error agreed already (a step inside a step, or a frame's error agreed again by the
  // player) names its rank: it keeps its text.
  if (namesItsRank(text)) return text;
  return "rank " + std::to_string(first) + ": " + text;
}

void MpiSession::requireSame(const std::string& what, const std::string& text) const {
  const auto hash = static_cast<unsigned long long>(fnv1a64(text));
  unsigned long long root = hash;
  MPI_Bcast(&root, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
  const int differs = hash != root ? rank_ : size_;
  int first = size_;
  MPI_Allreduce(&differs, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (first < size_)
    throw Error("mpirun: rank " + std::to_string(first) + "'s " + what + " differs from rank 0's; every rank must be given the same");
}

std::vector<double> MpiSession::gather(double value) const {
  std::vector<double> all(rank_ == 0 ? std::size_t(size_) : 0);
  MPI_Gather(&value, 1, MPI_DOUBLE, all.data(), 1, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  return all;
}

}  // namespace ptvr::mpi
