#pragma once
// Snapshots written while the run goes on: the backend's download is begun at the snapshot's
// step (Backend::begin_download), and a background thread finishes it and writes
// OUTDIR/Part_NNNN.bin (RunOutput::write_snapshot), at most one at a time.
#include <future>

#include "common/particle_file.h"
#include "solver/backend.h"
#include "solver/run/output.h"

namespace sph {

class SnapshotWriter {
 public:
  // `out` must outlive the writer; so must every backend given to write().
  explicit SnapshotWriter(const RunOutput& out) : out_(out) {}
  SnapshotWriter(const SnapshotWriter&) = delete;
  SnapshotWriter& operator=(const SnapshotWriter&) = delete;
  // Waits for a write in flight; its error, if any, is dropped (call wait() to see it).
  ~SnapshotWriter();

  // Snapshot `part` of the particles `backend` holds now: waits for the previous write (its
  // download must be unpacked before the backend downloads again, and its error is rethrown
  // here), begins the download and returns; the file is written in the background.
  void write(Backend& backend, int part, const SnapshotInfo& info);
  // Waits for the write in flight, if any; rethrows its error (sph::Error naming the file,
  // e.g. a full disk).
  void wait();
  bool busy() const { return writing_.valid(); }

 private:
  const RunOutput& out_;
  std::future<void> writing_;
};

}  // namespace sph
