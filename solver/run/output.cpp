#include "solver/run/output.h"

#include <cinttypes>
#include <filesystem>

#include "common/atomic_file.h"
#include "common/csv_row.h"
#include "common/error.h"
#include "solver/physics/integrate.h"

namespace sph {

namespace fs = std::filesystem;

static const char* kRunlogHeader =
    "step,time,dt,dt_limiter,excluded,walltime,fluid,max_ace,max_vel,max_visc,bm_dbc,bm_first_order,"
    "bm_shepard_low_sum,bm_shepard_det,bm_shepard_condition,bm_rho0,bm_off";
static const char* kExcludedHeader = "id,mk,reason,time,x,y,z,vx,vy,vz,rho";
static const char* kBoundmodeHeader =
    "part,time,dbc,first_order,shepard_low_sum,shepard_det,shepard_condition,rho0,off";

std::string snapshot_path(const std::string& out_dir, int part) {
  char name[32];
  std::snprintf(name, sizeof name, "Part_%04d.bin", part);
  return (fs::path(out_dir) / name).string();
}

RunOutput::RunOutput(std::string out_dir, bool writes) : dir_(std::move(out_dir)), writes_(writes) {
  if (!writes_) return;
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec || !fs::is_directory(dir_)) fail(dir_, ": cannot create the output directory (", ec.message(), ")");
}


void RunOutput::write_case(const CaseDescription& cd) {
  if (writes_) write_case_xml((fs::path(dir_) / "case.xml").string(), cd);
}

void filter_csv(const fs::path& src, const fs::path& dst, const char* header, int col, double limit) {
  std::vector<std::string> keep;
  const std::vector<std::string> lines = complete_lines(src);
  for (size_t k = 1; k < lines.size(); ++k) {
    const std::vector<std::string> cells = split_csv_row(lines[k]);
    double v = 0;
    if (size_t(col) < cells.size() && parse_csv_number(cells[size_t(col)], v) && v <= limit) keep.push_back(lines[k]);
  }
  AtomicFile out(dst, false);
  out.stream() << header << '\n';
  for (const auto& l : keep) out.stream() << l << '\n';
  out.commit();
}

void RunOutput::open_logs(const std::string* from_dir, uint64_t restart_step, double restart_time) {
  if (!writes_) return;
  const fs::path runlog = fs::path(dir_) / "runlog.csv", excl = fs::path(dir_) / "excluded.csv";
  if (from_dir) {
    filter_csv(fs::path(*from_dir) / "runlog.csv", runlog, kRunlogHeader, 0, double(restart_step));
    filter_csv(fs::path(*from_dir) / "excluded.csv", excl, kExcludedHeader, 3, restart_time);
    if (fs::exists(fs::path(*from_dir) / "boundmode.csv"))
      filter_csv(fs::path(*from_dir) / "boundmode.csv", fs::path(dir_) / "boundmode.csv", kBoundmodeHeader, 1,
                 restart_time);
    else
      fs::remove(fs::path(dir_) / "boundmode.csv");
  } else {
    filter_csv(fs::path(), runlog, kRunlogHeader, 0, 0);
    filter_csv(fs::path(), excl, kExcludedHeader, 0, 0);
    fs::remove(fs::path(dir_) / "boundmode.csv");  // a previous run's
  }
  runlog_ = std::make_unique<AppendFile>(runlog);
  excluded_ = std::make_unique<AppendFile>(excl);
}

void RunOutput::log_step(const LogRow& r) {
  if (!writes_) return;
  std::FILE* f = runlog_->get();
  std::fprintf(f, "%" PRIu64 ",%.17g,%.9g,%s,%" PRIu64 ",%.4f,%" PRIu64 ",%.6g,%.6g,%.6g", r.step, r.time,
               r.dt, r.dt_limiter, r.excluded, r.walltime, r.fluid, r.red.max_ace, r.red.max_vel, r.red.max_visc);
  for (int k = 0; k < kBoundModeCount; ++k) {
    if (r.has_boundmode) std::fprintf(f, ",%" PRIu64, r.boundmode[k]);
    else std::fputc(',', f);
  }
  std::fputc('\n', f);
}

void RunOutput::log_excluded(const std::vector<ExcludedParticle>& e, size_t first, double time) {
  if (!writes_) return;
  std::FILE* f = excluded_->get();
  for (size_t k = first; k < e.size(); ++k) {
    const ExcludedParticle& x = e[k];
    std::fprintf(f, "%u,%u,%s,%.17g,%.17g,%.17g,%.17g,%.9g,%.9g,%.9g,%.9g\n", x.id, unsigned(x.mk),
                 exclusion_reason_name(x.reason), time, x.pos.x, x.pos.y, x.pos.z, double(x.vel.x),
                 double(x.vel.y), double(x.vel.z), double(x.rho));
  }
  excluded_->flush();
}

void RunOutput::write_snapshot(int part, const SnapshotInfo& info, ParticleArrays p) const {
  if (!writes_) return;
  ParticleFile f;
  f.info = info;
  f.info.part = part;
  f.particles = std::move(p);
  write_particle_file(snapshot_path(dir_, part), f);
}

void RunOutput::log_boundmode(int part, double time, const uint64_t (&c)[kBoundModeCount]) {
  if (!writes_) return;
  if (!boundmode_) {
    const fs::path path = fs::path(dir_) / "boundmode.csv";
    const bool fresh = !fs::exists(path) || fs::file_size(path) == 0;
    boundmode_ = std::make_unique<AppendFile>(path);
    if (fresh)
      std::fprintf(boundmode_->get(), "%s\n", kBoundmodeHeader);
  }
  std::FILE* f = boundmode_->get();
  std::fprintf(f, "%d,%.17g", part, time);
  for (int k = 0; k < kBoundModeCount; ++k) std::fprintf(f, ",%llu", (unsigned long long)c[k]);
  std::fprintf(f, "\n");
  boundmode_->flush();
}

void RunOutput::flush() {
  if (runlog_) runlog_->flush();
  if (excluded_) excluded_->flush();
}

}  // namespace sph
