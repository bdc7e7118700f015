#pragma once
// The ranks of a run (docs/DESIGN.md section 7.8). In a build without MPI (SPH_HAVE_MPI not
// defined), or when solve was not started by mpirun, this process is rank 0 of 1 and nothing
// here calls MPI.
#include <cstdlib>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "common/error.h"

#if defined(SPH_HAVE_MPI)
#include <mpi.h>
#endif

namespace sph::mpi {

#if defined(SPH_HAVE_MPI)

// MPI_Init when a launcher (mpirun) started this process, MPI_Finalize at the end.
class Session {
 public:
  Session(int& argc, char**& argv);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
};

int world_rank();
int world_size();
// The largest v over the ranks (every rank calls it).
int max_over_ranks(int v);
// Ends every rank of the run with `code` (after an error on one of them).
[[noreturn]] void abort_all(int code);
// This rank's index among the ranks of its node (MPI_COMM_TYPE_SHARED).
int node_local_rank();
// Whether the MPI library can take device pointers: "yes", "no" or "unknown" with why (Open
// MPI's MPIX_Query_cuda_support where its <mpi-ext.h> has it). Informative only: the exchanges
// go through host memory either way.
std::string cuda_aware_mpi();

// T as one MPI element of sizeof(T) bytes (committed at the first use, kept to the end), so that
// counts and displacements count elements, not bytes: an exchange may carry 2^31 - 1 particles,
// not 2 GiB (a snapshot of 30 million particles gathered to rank 0 is more than that).
template <class T>
MPI_Datatype element_type() {
  static_assert(std::is_trivially_copyable_v<T>);
  static const MPI_Datatype type = [] {
    MPI_Datatype t;
    MPI_Type_contiguous(int(sizeof(T)), MPI_BYTE, &t);
    MPI_Type_commit(&t);
    return t;
  }();
  return type;
}
// n as an MPI count or displacement; refuses, naming `what`, one beyond an int.
inline int mpi_count(size_t n, const char* what) {
  if (n > size_t(std::numeric_limits<int>::max()))
    fail("several MPI ranks: ", what, " of ", n, " elements, more than an MPI count holds (2^31 - 1); use more ranks");
  return int(n);
}

// Sends send[r] to rank r and returns what each rank sent to this one (MPI_Alltoallv).
template <class T>
std::vector<std::vector<T>> all_to_all(const std::vector<std::vector<T>>& send) {
  const int n = world_size();
  std::vector<int> scount(n), rcount(n), sdispl(n), rdispl(n);
  for (int r = 0; r < n; ++r) scount[r] = mpi_count(send[r].size(), "an exchange");
  MPI_Alltoall(scount.data(), 1, MPI_INT, rcount.data(), 1, MPI_INT, MPI_COMM_WORLD);
  size_t stotal = 0, rtotal = 0;
  for (int r = 0; r < n; ++r) {
    sdispl[r] = mpi_count(stotal, "an exchange"), stotal += size_t(scount[r]);
    rdispl[r] = mpi_count(rtotal, "an exchange"), rtotal += size_t(rcount[r]);
  }
  std::vector<T> sbuf, rbuf(rtotal);
  sbuf.reserve(stotal);
  for (const std::vector<T>& part : send) sbuf.insert(sbuf.end(), part.begin(), part.end());
  MPI_Alltoallv(sbuf.data(), scount.data(), sdispl.data(), element_type<T>(), rbuf.data(), rcount.data(),
                rdispl.data(), element_type<T>(), MPI_COMM_WORLD);
  std::vector<std::vector<T>> recv(n);
  for (int r = 0; r < n; ++r) recv[r].assign(rbuf.begin() + rdispl[r], rbuf.begin() + rdispl[r] + rcount[r]);
  return recv;
}

// An MPI_Ialltoallv of T whose counts both sides know beforehand, so that no count
// travels: the halo refresh, whose lists hold for the whole step (docs/DESIGN.md section 7.8).
// start() posts it and returns; progress() lets MPI move it on (Open MPI advances a non-blocking
// exchange only inside MPI calls: without them the data would travel only in finish()); finish()
// waits for it. The buffers are kept between exchanges.
template <class T>
class KnownCountsAllToAll {
 public:
  // send[r] elements for rank r, recv[r] from it. send_buffer() then holds room for them, rank
  // after rank, to fill before start().
  void set_counts(const std::vector<size_t>& send, const std::vector<size_t>& recv) {
    if (pending()) fail("KnownCountsAllToAll::set_counts: an exchange is in flight");
    layout(send, scount_, sdispl_, sbuf_);
    layout(recv, rcount_, rdispl_, rbuf_);
  }
  std::vector<T>& send_buffer() { return sbuf_; }

  void start() {
    if (pending()) fail("KnownCountsAllToAll::start: the previous exchange was not finished");
    MPI_Ialltoallv(sbuf_.data(), scount_.data(), sdispl_.data(), element_type<T>(), rbuf_.data(), rcount_.data(),
                   rdispl_.data(), element_type<T>(), MPI_COMM_WORLD, &request_);
    pending_ = true;
  }
  // Started and not finished (MPI_Test may have completed the request: finish() still has to run).
  bool pending() const { return pending_; }
  void progress() {
    int done = 0;
    if (request_ != MPI_REQUEST_NULL) MPI_Test(&request_, &done, MPI_STATUS_IGNORE);
  }
  // Waits (MPI_Wait); the seconds waited are added to `waited`. The result holds the elements
  // received rank after rank, each rank's as many as set_counts() said.
  const std::vector<T>& finish(double& waited) {
    const double t0 = MPI_Wtime();
    MPI_Wait(&request_, MPI_STATUS_IGNORE);
    waited += MPI_Wtime() - t0;
    pending_ = false;
    return rbuf_;
  }

 private:
  static void layout(const std::vector<size_t>& counts, std::vector<int>& count, std::vector<int>& displ,
                     std::vector<T>& buf) {
    count.resize(counts.size());
    displ.resize(counts.size() + 1);
    size_t total = 0;
    for (size_t r = 0; r < counts.size(); ++r) {
      displ[r] = mpi_count(total, "a halo refresh");
      count[r] = mpi_count(counts[r], "a halo refresh");
      total += counts[r];
    }
    displ[counts.size()] = mpi_count(total, "a halo refresh");
    buf.resize(total);
  }

  std::vector<int> scount_, sdispl_, rcount_, rdispl_;
  std::vector<T> sbuf_, rbuf_;
  MPI_Request request_ = MPI_REQUEST_NULL;
  bool pending_ = false;
};

// Every rank's `mine`, concatenated in rank order, on every rank (all) or on rank 0 (root only;
// the others get nothing).
template <class T>
std::vector<T> gather(const std::vector<T>& mine, bool to_all) {
  const int n = world_size();
  int count = mpi_count(mine.size(), "a gather");
  std::vector<int> counts(n), displ(n);
  if (to_all) MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  else MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  const bool receives = to_all || world_rank() == 0;
  size_t total = 0;
  if (receives)
    for (int r = 0; r < n; ++r) displ[r] = mpi_count(total, "a gather"), total += size_t(counts[r]);
  std::vector<T> out(total);
  const MPI_Datatype type = element_type<T>();
  if (to_all)
    MPI_Allgatherv(mine.data(), count, type, out.data(), counts.data(), displ.data(), type, MPI_COMM_WORLD);
  else
    MPI_Gatherv(mine.data(), count, type, out.data(), counts.data(), displ.data(), type, 0, MPI_COMM_WORLD);
  return out;
}

#else

class Session {
 public:
  Session(int&, char**&) {}
};
inline int world_rank() { return 0; }
inline int world_size() { return 1; }
inline int max_over_ranks(int v) { return v; }
[[noreturn]] inline void abort_all(int code) { std::exit(code); }

#endif

}  // namespace sph::mpi
