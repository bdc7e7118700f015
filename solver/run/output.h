#pragma once
// Files a run writes into OUTDIR (docs/DESIGN.md section 8.1): case.xml, Part_NNNN.bin snapshots,
// runlog.csv (one row per step) and excluded.csv (one row per excluded particle).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "common/append_file.h"
#include "common/case_description.h"
#include "common/particle_file.h"
#include "solver/backend.h"

namespace sph {

struct LogRow {
  uint64_t step = 0;
  double time = 0, dt = 0;
  const char* dt_limiter = "";
  uint64_t excluded = 0;  // total so far
  double walltime = 0;
  uint64_t fluid = 0;
  StepReductions red;
  // mDBC: boundary particles in each BoundMode after the step's last correction (columns
  // bm_*; empty when the backend reports none, e.g. DBC).
  bool has_boundmode = false;
  uint64_t boundmode[kBoundModeCount] = {};
};

std::string snapshot_path(const std::string& out_dir, int part);

// Copies the header and the rows of `src` whose numeric column `col` is <= limit into `dst`
// (atomically), so that a restart continues the logs where the snapshot was taken.
void filter_csv(const std::filesystem::path& src, const std::filesystem::path& dst, const char* header, int col,
                double limit);

class RunOutput {
 public:
  // `writes` false (the ranks but the first of a run on several MPI ranks): every call does
  // nothing, so that one rank writes OUTDIR.
  explicit RunOutput(std::string out_dir, bool writes = true);

  const std::string& dir() const { return dir_; }
  void write_case(const CaseDescription& cd);
  // Fresh run: new logs. Restart: keep the rows of `from_dir`'s logs up to the restart step
  // and time, then append.
  void open_logs(const std::string* from_dir, uint64_t restart_step, double restart_time);
  void log_step(const LogRow& r);
  void log_excluded(const std::vector<ExcludedParticle>& e, size_t first, double time);
  // Thread-safe against the logs (it touches no member but the directory): the run writes each
  // snapshot from a background thread while it goes on.
  void write_snapshot(int part, const SnapshotInfo& info, ParticleArrays p) const;
  // boundmode.csv (mDBC runs): per snapshot, the boundary particles in each BoundMode.
  void log_boundmode(int part, double time, const uint64_t (&counts)[kBoundModeCount]);
  void flush();

 private:
  std::string dir_;
  bool writes_;
  std::unique_ptr<AppendFile> runlog_, excluded_, boundmode_;
};

}  // namespace sph
