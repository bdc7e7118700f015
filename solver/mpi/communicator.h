#pragma once
// The ranks of a run (docs/DESIGN.md section 7.8). In a build without MPI (SPH_HAVE_MPI not
// defined), or when solve was not started by mpirun, this process is rank 0 of 1 and nothing
// here calls MPI.
#include <cstdlib>
#include <cstring>
#include <string>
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

// Sends send[r] to rank r and returns what each rank sent to this one (MPI_Alltoallv of bytes).
template <class T>
std::vector<std::vector<T>> all_to_all(const std::vector<std::vector<T>>& send) {
  const int n = world_size();
  std::vector<int> scount(n), rcount(n), sdispl(n), rdispl(n);
  for (int r = 0; r < n; ++r) scount[r] = int(send[r].size() * sizeof(T));
  MPI_Alltoall(scount.data(), 1, MPI_INT, rcount.data(), 1, MPI_INT, MPI_COMM_WORLD);
  int stotal = 0, rtotal = 0;
  for (int r = 0; r < n; ++r) {
    sdispl[r] = stotal, stotal += scount[r];
    rdispl[r] = rtotal, rtotal += rcount[r];
  }
  std::vector<char> sbuf(static_cast<size_t>(stotal)), rbuf(static_cast<size_t>(rtotal));
  for (int r = 0; r < n; ++r)
    if (scount[r]) std::memcpy(sbuf.data() + sdispl[r], send[r].data(), size_t(scount[r]));
  MPI_Alltoallv(sbuf.data(), scount.data(), sdispl.data(), MPI_BYTE, rbuf.data(), rcount.data(), rdispl.data(),
                MPI_BYTE, MPI_COMM_WORLD);
  std::vector<std::vector<T>> recv(n);
  for (int r = 0; r < n; ++r) {
    recv[r].resize(size_t(rcount[r]) / sizeof(T));
    if (rcount[r]) std::memcpy(recv[r].data(), rbuf.data() + rdispl[r], size_t(rcount[r]));
  }
  return recv;
}

// An MPI_Ialltoallv of T (as bytes) whose counts both sides know beforehand, so that no count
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
  size_t recv_begin(int r) const { return size_t(rdispl_[size_t(r)]) / sizeof(T); }

  void start() {
    if (pending()) fail("KnownCountsAllToAll::start: the previous exchange was not finished");
    MPI_Ialltoallv(sbuf_.data(), scount_.data(), sdispl_.data(), MPI_BYTE, rbuf_.data(), rcount_.data(),
                   rdispl_.data(), MPI_BYTE, MPI_COMM_WORLD, &request_);
    pending_ = true;
  }
  // Started and not finished (MPI_Test may have completed the request: finish() still has to run).
  bool pending() const { return pending_; }
  void progress() {
    int done = 0;
    if (request_ != MPI_REQUEST_NULL) MPI_Test(&request_, &done, MPI_STATUS_IGNORE);
  }
  // Waits (MPI_Wait); the seconds waited are added to `waited`. The elements from rank r lie at
  // [recv_begin(r), recv_begin(r + 1)) of the result.
  const std::vector<T>& finish(double& waited) {
    const double t0 = MPI_Wtime();
    MPI_Wait(&request_, MPI_STATUS_IGNORE);
    waited += MPI_Wtime() - t0;
    pending_ = false;
    return rbuf_;
  }

 private:
  static void layout(const std::vector<size_t>& counts, std::vector<int>& bytes, std::vector<int>& displ,
                     std::vector<T>& buf) {
    bytes.resize(counts.size());
    displ.resize(counts.size() + 1);
    size_t total = 0;
    for (size_t r = 0; r < counts.size(); ++r) {
      displ[r] = int(total * sizeof(T));
      bytes[r] = int(counts[r] * sizeof(T));
      total += counts[r];
    }
    displ[counts.size()] = int(total * sizeof(T));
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
  int bytes = int(mine.size() * sizeof(T));
  std::vector<int> counts(n), displ(n);
  if (to_all) MPI_Allgather(&bytes, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  else MPI_Gather(&bytes, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  int total = 0;
  for (int r = 0; r < n; ++r) displ[r] = total, total += counts[r];
  const bool receives = to_all || world_rank() == 0;
  std::vector<T> out(receives ? size_t(total) / sizeof(T) : 0);
  if (to_all)
    MPI_Allgatherv(mine.data(), bytes, MPI_BYTE, out.data(), counts.data(), displ.data(), MPI_BYTE, MPI_COMM_WORLD);
  else
    MPI_Gatherv(mine.data(), bytes, MPI_BYTE, out.data(), counts.data(), displ.data(), MPI_BYTE, 0, MPI_COMM_WORLD);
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
