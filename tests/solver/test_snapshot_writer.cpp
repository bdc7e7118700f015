// The snapshot writer (solver/run/snapshot_writer.h): write() returns while the file is still
// being written (the download is finished in the background), the next write() waits for the
// previous one before the backend downloads again, and an error of the background write comes
// back from the next write() or wait(), naming the file.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "common/error.h"
#include "recording_backend.h"
#include "solver/run/output.h"
#include "solver/run/snapshot_writer.h"
#include "tank_builder.h"

namespace sph::test {
namespace {

namespace fs = std::filesystem;

ParticleArrays three_particles() {
  ParticleArrays p;
  p.resize(3, false);
  for (uint32_t i = 0; i < 3; ++i) {
    p.id[i] = i;
    p.pos[i] = {0.1 * i, 0, 0.2};
    p.rho[i] = 1000.f + float(i);
    p.type[i] = uint8_t(ParticleType::Fluid);
    p.mk[i] = 1;
  }
  return p;
}

SnapshotInfo info_at(double t, uint64_t step) {
  SnapshotInfo i;
  i.time = t;
  i.step = step;
  i.dt = 1e-4;
  return i;
}

TEST(SnapshotWriter, WritesInTheBackgroundOneAtATime) {
  const std::string dir = scratch_dir("snapshot_writer");
  RunOutput out(dir);
  RecordingBackend b;
  b.particles = three_particles();
  b.hold_downloads = true;  // the device is slow: nothing is delivered until release()
  SnapshotWriter w(out);
  w.write(b, 0, info_at(0, 0));
  EXPECT_TRUE(w.busy());  // returned while the snapshot is still on its way
  EXPECT_FALSE(fs::exists(snapshot_path(dir, 0)));
  EXPECT_EQ(b.downloads_delivered, 0);
  std::thread later([&b] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    b.release();
  });
  b.particles.rho[0] = 2000.f;  // the run goes on; Part_0000 keeps the state of its step
  w.write(b, 1, info_at(0.1, 10));  // waits for Part_0000 first
  EXPECT_FALSE(b.download_while_pending);
  EXPECT_EQ(b.downloads_delivered, 1);
  EXPECT_TRUE(fs::exists(snapshot_path(dir, 0)));
  w.wait();
  later.join();
  EXPECT_FALSE(w.busy());
  const ParticleFile f0 = read_particle_file(snapshot_path(dir, 0)), f1 = read_particle_file(snapshot_path(dir, 1));
  EXPECT_EQ(f0.info.part, 0);
  EXPECT_EQ(f0.particles.rho[0], 1000.f);
  EXPECT_EQ(f1.info.part, 1);
  EXPECT_EQ(f1.info.time, 0.1);
  EXPECT_EQ(f1.info.step, 10u);
  EXPECT_EQ(f1.info.dt, 1e-4);
  EXPECT_EQ(f1.particles.rho[0], 2000.f);
  EXPECT_EQ(f1.particles.id, b.particles.id);
}

TEST(SnapshotWriter, AFailedWriteComesBackNamingTheFile) {
  const std::string dir = scratch_dir("snapshot_writer_fails");
  fs::create_directories(fs::path(snapshot_path(dir, 1)) / "blocker");  // a directory holds the name
  RunOutput out(dir);
  RecordingBackend b;
  b.particles = three_particles();
  SnapshotWriter w(out);
  w.write(b, 1, info_at(0, 0));
  try {
    w.wait();
    FAIL() << "the write should have failed";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("Part_0001.bin"), std::string::npos) << e.what();
  }
  // The error is reported once; the writer goes on with the next snapshot.
  w.write(b, 2, info_at(0.1, 1));
  w.wait();
  EXPECT_TRUE(fs::exists(snapshot_path(dir, 2)));
  // Also from write(), when it finds the previous write failed.
  fs::create_directories(fs::path(snapshot_path(dir, 3)) / "blocker");
  w.write(b, 3, info_at(0.2, 2));
  EXPECT_THROW(w.write(b, 4, info_at(0.3, 3)), Error);
}

TEST(SnapshotWriter, DestroyingItWaitsForTheWriteInFlight) {
  const std::string dir = scratch_dir("snapshot_writer_dtor");
  RunOutput out(dir);
  RecordingBackend b;
  b.particles = three_particles();
  b.hold_downloads = true;
  std::thread later;
  {
    SnapshotWriter w(out);
    w.write(b, 0, info_at(0, 0));
    later = std::thread([&b] {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      b.release();
    });
  }
  EXPECT_TRUE(fs::exists(snapshot_path(dir, 0)));
  later.join();
}

}  // namespace
}  // namespace sph::test
