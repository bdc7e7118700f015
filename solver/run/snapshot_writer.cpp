#include "solver/run/snapshot_writer.h"

namespace sph {

SnapshotWriter::~SnapshotWriter() {
  try {
    wait();
  } catch (...) {
  }
}

void SnapshotWriter::wait() {
  if (writing_.valid()) writing_.get();
}

void SnapshotWriter::write(Backend& backend, int part, const SnapshotInfo& info) {
  wait();
  Backend::PendingDownload finish = backend.begin_download();
  const RunOutput& out = out_;
  writing_ = std::async(std::launch::async, [&out, part, info, finish = std::move(finish)]() mutable {
    ParticleArrays p;
    finish(p);
    out.write_snapshot(part, info, std::move(p));
  });
}

}  // namespace sph
