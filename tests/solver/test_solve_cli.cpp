// The `solve` command line: a run writes the documented files, options override the case, a
// restart continues from a snapshot given without .bin, and bad input exits non-zero with a
// message on stderr.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "common/case_fingerprint.h"
#include "solver/run/output.h"
#include "tank_builder.h"

namespace sph::test {
namespace {

namespace fs = std::filesystem;

int run(const std::string& args, const std::string& err_file) {
  const std::string cmd = std::string(SPH_SOLVE_EXE) + " " + args + " > /dev/null 2> " + err_file;
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// solve with `args` exits with `rc` and names `what` on stderr.
void expect_failure(const std::string& args, const std::string& err, int rc, const std::string& what) {
  EXPECT_EQ(run(args, err), rc) << args;
  EXPECT_NE(slurp(err).find(what), std::string::npos) << slurp(err);
}

BuiltCase tiny() {
  TankSpec s;
  s.dp = 0.02;
  s.length = 0.3;
  s.height = 0.3;
  s.fluid_length = 0.1;
  s.fluid_height = 0.2;
  return build_tank(s, [](CaseDescription& cd) {
    cd.parameters.time_max = 1.0;  // overridden below
    cd.parameters.time_out = 0.5;
  });
}

TEST(SolveCli, RunOverridesAndRestart) {
  const std::string dir = scratch_dir("cli");
  const std::string casep = write_case(tiny(), dir + "/case", "tiny");
  const std::string out = dir + "/out", err = dir + "/err.txt";
  ASSERT_EQ(run(casep + " " + out + " --device cpu --tmax 0.02 --tout 0.01 --threads 1 --quiet", err), 0)
      << slurp(err);
  for (const char* f : {"case.xml", "Part_0000.bin", "Part_0001.bin", "Part_0002.bin", "runlog.csv", "excluded.csv"})
    EXPECT_TRUE(fs::exists(fs::path(out) / f)) << f;
  EXPECT_FALSE(fs::exists(fs::path(out) / "Part_0003.bin"));
  const SnapshotInfo last = read_particle_info(snapshot_path(out, 2));
  EXPECT_NEAR(last.time, 0.02, 0.001);
  // The resolved case in OUTDIR carries the overrides, so post-processing needs OUTDIR only.
  const CaseDescription cd = read_case_xml(out + "/case.xml");
  EXPECT_EQ(cd.parameters.time_max, 0.02);
  EXPECT_EQ(cd.parameters.time_out, 0.01);
  // Restart from Part_0001 (no .bin) to a later time, into the same folder.
  ASSERT_EQ(run("--restart " + out + "/Part_0001 " + out + " --device cpu --tmax 0.03 --quiet", err), 0) << slurp(err);
  EXPECT_TRUE(fs::exists(snapshot_path(out, 3)));
  EXPECT_NEAR(read_particle_info(snapshot_path(out, 3)).time, 0.03, 0.001);
}

TEST(SolveCli, BadInputFailsWithAMessage) {
  const std::string dir = scratch_dir("cli_bad");
  const std::string err = dir + "/err.txt";
  expect_failure(dir + "/nothing " + dir + "/out --device cpu", err, 1, "nothing.xml");
  EXPECT_FALSE(fs::exists(dir + "/out/Part_0000.bin"));

  const std::string casep = write_case(tiny(), dir + "/case", "tiny");
  EXPECT_NE(run(casep + " " + dir + "/out2 --boundary wall", err), 0);  // not a wall model
  EXPECT_NE(run(casep, err), 0);                                         // no OUTDIR
  expect_failure("--restart " + dir + "/out3/Part_0007 " + dir + "/out3", err, 1, "Part_0007.bin");
  // A corrupt particle file is named in the error.
  std::ofstream(dir + "/case/tiny.bin", std::ios::trunc) << "garbage";
  expect_failure(casep + " " + dir + "/out4 --device cpu", err, 1, "tiny.bin");
}

// --tout-window adds snapshots every DT inside [T0, T1] to those every TimeOut, numbered in
// time order; a malformed window (bad values, or not three numbers) exits non-zero, naming the
// option, before any output.
TEST(SolveCli, ToutWindowAddsSnapshots) {
  const std::string dir = scratch_dir("cli_window");
  const std::string casep = write_case(tiny(), dir + "/case", "tiny");
  const std::string out = dir + "/out", err = dir + "/err.txt";
  ASSERT_EQ(run(casep + " " + out + " --device cpu --tmax 0.04 --tout 0.02 --tout-window 0.005,0.015,0.005 "
                "--threads 1 --quiet", err), 0)
      << slurp(err);
  const std::vector<double> expected = {0, 0.005, 0.01, 0.015, 0.02, 0.04};
  for (size_t k = 0; k < expected.size(); ++k)
    EXPECT_NEAR(read_particle_info(snapshot_path(out, int(k))).time, expected[k], 0.001) << "Part " << k;
  EXPECT_FALSE(fs::exists(snapshot_path(out, int(expected.size()))));
  expect_failure(casep + " " + dir + "/out2 --device cpu --tout-window 0.02,0.01,0.001", err, 1, "--tout-window");
  EXPECT_FALSE(fs::exists(dir + "/out2/Part_0000.bin"));
  EXPECT_NE(run(casep + " " + dir + "/out3 --device cpu --tout-window 0.01,0.02", err), 0);
  EXPECT_NE(slurp(err).find("--tout-window"), std::string::npos) << slurp(err);
}

// Snapshots are written by a background thread while the run goes on: a snapshot that cannot be
// written (a directory already holds its name) still stops the run with exit 1 and the file's
// name, and leaves no temporary behind; the snapshots before it are complete.
TEST(SolveCli, ASnapshotThatCannotBeWrittenFailsTheRun) {
  const std::string dir = scratch_dir("cli_unwritable");
  const std::string casep = write_case(tiny(), dir + "/case", "tiny");
  const std::string out = dir + "/out", err = dir + "/err.txt";
  fs::create_directories(fs::path(out) / "Part_0001.bin" / "blocker");
  expect_failure(casep + " " + out + " --device cpu --tmax 0.03 --tout 0.01 --threads 1 --quiet", err, 1,
                 "Part_0001.bin");
  EXPECT_NEAR(read_particle_info(snapshot_path(out, 0)).time, 0.0, 1e-12);
  for (const auto& e : fs::directory_iterator(out))
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
}

// Shifting takes DualSPHysics's modes 0-3 and the Symplectic scheme, ShiftCorrection 0 or 1:
// other values exit 1 naming the key, the value and what is expected, before any snapshot is
// written; mode 3 runs, with and without the density correction.
TEST(SolveCli, ShiftingIsValidated) {
  const std::string dir = scratch_dir("cli_shifting");
  const std::string err = dir + "/err.txt";
  auto refused = [&](const std::string& name, const std::function<void(Parameters&)>& set, const char* message) {
    BuiltCase c = tiny();
    set(c.cd.parameters);
    const std::string casep = write_case(c, dir + "/" + name, "tiny");
    EXPECT_EQ(run(casep + " " + dir + "/out_" + name + " --device cpu --tmax 0.01 --quiet", err), 1) << name;
    EXPECT_NE(slurp(err).find(message), std::string::npos) << slurp(err);
    EXPECT_FALSE(fs::exists(dir + "/out_" + name + "/Part_0000.bin")) << name;
  };
  refused("mode7", [](Parameters& p) { p.shifting = 7; }, "Shifting = 7: expected 0 (none), 1");
  refused("negative", [](Parameters& p) { p.shifting = -1; }, "Shifting = -1: expected");
  refused("verlet", [](Parameters& p) {
    p.shifting = 3;
    p.step_algorithm = StepAlgorithm::Verlet;
  }, "needs StepAlgorithm = 2 (Symplectic)");
  refused("tfs", [](Parameters& p) {
    p.shifting = 3;
    p.shift_tfs = 2.5;  // above the 2D maximum of div r
  }, "ShiftTFS = 2.5: expected 0");
  refused("correction", [](Parameters& p) {
    p.shifting = 3;
    p.shift_correction = 2;
  }, "ShiftCorrection = 2: expected 0 (the shift leaves the density as it is");
  refused("correction_unshifted", [](Parameters& p) { p.shift_correction = -1; }, "ShiftCorrection = -1: expected 0");

  for (int correction : {0, 1}) {
    BuiltCase c = tiny();
    c.cd.parameters.shifting = 3;
    c.cd.parameters.shift_tfs = 1.5;
    c.cd.parameters.shift_correction = correction;
    const std::string name = "full" + std::to_string(correction);
    const std::string casep = write_case(c, dir + "/" + name, "tiny");
    EXPECT_EQ(run(casep + " " + dir + "/out_" + name + " --device cpu --tmax 0.01 --threads 1 --quiet", err), 0)
        << slurp(err);
    EXPECT_TRUE(fs::exists(dir + "/out_" + name + "/Part_0001.bin"));
  }
}

// TensileControl takes 0 or 1: other values exit 1 naming the key, the value and what is
// expected, before any snapshot; 1 runs and says so.
TEST(SolveCli, TensileControlIsValidated) {
  const std::string dir = scratch_dir("cli_tensile");
  const std::string err = dir + "/err.txt";
  for (int bad : {2, -1}) {
    BuiltCase c = tiny();
    c.cd.parameters.tensile_control = bad;
    const std::string name = "bad" + std::to_string(bad + 1);
    const std::string casep = write_case(c, dir + "/" + name, "tiny");
    EXPECT_EQ(run(casep + " " + dir + "/out_" + name + " --device cpu --tmax 0.01 --quiet", err), 1) << name;
    const std::string message = "TensileControl = " + std::to_string(bad) + ": expected 0 (the pressure term sums";
    EXPECT_NE(slurp(err).find(message), std::string::npos) << slurp(err);
    EXPECT_FALSE(fs::exists(dir + "/out_" + name + "/Part_0000.bin")) << name;
  }
  BuiltCase c = tiny();
  c.cd.parameters.tensile_control = 1;
  const std::string casep = write_case(c, dir + "/on", "tiny");
  const std::string out = dir + "/out.txt";
  const std::string cmd =
      std::string(SPH_SOLVE_EXE) + " " + casep + " " + dir + "/out_on --device cpu --tmax 0.01 --threads 1 > " + out + " 2>&1";
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, 0) << slurp(out);
  EXPECT_NE(slurp(out).find("tensile instability control (TensileControl = 1)"), std::string::npos) << slurp(out);
  EXPECT_TRUE(fs::exists(dir + "/out_on/Part_0001.bin"));
}

// --probe X,Y,Z (repeatable), --probe-every N, --probe-dry S: a run writes probes.csv with one
// column per probe and a row every N steps; malformed values exit 2 naming the option and what
// is expected, before any output.
TEST(SolveCli, ProbeOptions) {
  const std::string dir = scratch_dir("cli_probes");
  const std::string casep = write_case(tiny(), dir + "/case", "tiny");
  const std::string out = dir + "/out", err = dir + "/err.txt";
  ASSERT_EQ(run(casep + " " + out + " --device cpu --tmax 0.01 --threads 1 --quiet --probe 0.05,0,0.05 "
                "--probe 0.2,0,0.25 --probe-every 2 --probe-dry 0.4", err), 0)
      << slurp(err);
  std::ifstream in(out + "/probes.csv");
  std::string line, header;
  size_t comments = 0, rows = 0;
  while (std::getline(in, line)) {
    if (line.rfind("# ", 0) == 0) ++comments;
    else if (header.empty()) header = line;
    else ++rows;
  }
  EXPECT_EQ(comments, 3u);
  EXPECT_EQ(header, "time,P0,P1");
  size_t steps = 0;
  std::ifstream log(out + "/runlog.csv");
  std::getline(log, line);
  while (std::getline(log, line)) ++steps;
  EXPECT_EQ(rows, (steps + 1) / 2) << "a row at the start of steps 0, 2, 4, ...";
  EXPECT_NE(slurp(out + "/probes.csv").find("below 0.4)"), std::string::npos);

  auto refused = [&](const std::string& opts, const std::string& what) {
    EXPECT_NE(run(casep + " " + dir + "/bad --device cpu " + opts, err), 0) << opts;
    EXPECT_NE(slurp(err).find(what), std::string::npos) << opts << ": " << slurp(err);
  };
  refused("--probe 1,2", "--probe (x,y,z) '1,2': expected 3 comma-separated numbers, got 2");
  refused("--probe 0,0,0 --probe 1,2,3,4", "--probe (x,y,z) '1,2,3,4': expected 3");
  refused("--probe x,0,0", "--probe");
  refused("--probe", "--probe");
  refused("--probe 0,0,0 --probe-every 0", "--probe-every: expected a whole number of steps >= 1, got 0");
  refused("--probe 0,0,0 --probe-every -2", "--probe-every: expected a whole number of steps >= 1, got -2");
  refused("--probe 0,0,0 --probe-every 1.5", "--probe-every");
  refused("--probe 0,0,0 --probe-dry -1", "--probe-dry");
  refused("--probe 0,0,0 --probe-dry wet", "--probe-dry");
  // The GPU neighbour lists' options are checked on every device.
  refused("--neighbour-list sometimes", "--neighbour-list");
  refused("--list-skin 0", "--list-skin: expected a fraction of 2h in (0, 1] (0.5 at most in 3D), got 0");
  refused("--list-skin 1.5", "--list-skin: expected a fraction of 2h in (0, 1]");
  refused("--list-skin wide", "--list-skin");
  EXPECT_EQ(run(casep + " " + dir + "/bad --device cpu --probe 1,2", err), 2);
  EXPECT_FALSE(fs::exists(dir + "/bad"));
}

// Every case solve reads goes through the validation gencase runs (common/case_checks.h): a
// hand-edited CASE.xml with a refused value exits 1 before any output, with one
// "solve: error:" line per refused value naming the file, the key, the value and what is
// allowed; a value an option overrides names the option. The examples' cases pass
// (tests/gencase/test_case_checks.cpp).
TEST(SolveCli, CaseValuesAreValidated) {
  const std::string dir = scratch_dir("cli_validation");
  const std::string casep = write_case(tiny(), dir + "/case", "tiny"), xml = casep + ".xml";
  const std::string original = slurp(xml), err = dir + "/err.txt";
  int n = 0;
  // CASE.xml with `pattern` replaced by `by` (std::regex), as a hand edit would.
  auto edited = [&](const std::vector<std::pair<std::string, std::string>>& edits) {
    std::string text = original;
    for (const auto& [pattern, by] : edits) {
      const std::string before = text;
      text = std::regex_replace(text, std::regex(pattern), by);
      EXPECT_NE(text, before) << pattern << " is not in the case";
    }
    const std::string d = dir + "/edit" + std::to_string(++n);
    fs::create_directories(d);
    fs::copy_file(casep + ".bin", d + "/tiny.bin");
    std::ofstream(d + "/tiny.xml") << text;
    return d + "/tiny";
  };
  auto param = [](const std::string& key, const std::string& value) {
    return std::pair<std::string, std::string>("key=\"" + key + "\" value=\"[^\"]*\"",
                                               "key=\"" + key + "\" value=\"" + value + "\"");
  };
  auto constant = [](const std::string& key, const std::string& value) {
    return std::pair<std::string, std::string>(" " + key + "=\"[^\"]*\"", " " + key + "=\"" + value + "\"");
  };
  // solve exits 1 with exactly these error lines, and writes nothing.
  auto refused = [&](const std::string& c, const std::string& opts, const std::vector<std::string>& lines) {
    const std::string out = dir + "/out" + std::to_string(++n);
    EXPECT_EQ(run(c + " " + out + " --device cpu --quiet " + opts, err), 1) << c << " " << opts;
    std::string expected;
    for (const auto& l : lines) expected += "solve: error: " + l + "\n";
    EXPECT_EQ(slurp(err), expected);
    EXPECT_FALSE(fs::exists(out)) << "output written for a refused case";
  };
  std::string c = edited({constant("dp", "-0.01")});
  refused(c, "", {c + ".xml: constants dp = -0.01: expected a number > 0 (the particle spacing, m)"});
  c = edited({constant("h", "-0.03")});
  refused(c, "", {c + ".xml: constants h = -0.03: expected a number > 0 (the smoothing length, m: coefh sqrt(dim) "
                      "dp, or hdp dp)"});
  c = edited({constant("dp", "-0.01"), constant("cflnumber", "0"), param("Kernel", "3"), param("DtMin", "0"),
              param("RhopOutMin", "1200")});
  refused(c, "", {c + ".xml: constants dp = -0.01: expected a number > 0 (the particle spacing, m)",
                  c + ".xml: constants cflnumber = 0: expected a number in (0, 1] (the Courant number of the time "
                      "step; DualSPHysics's default 0.2)",
                  c + ".xml: parameter Kernel = 3: expected 1 (cubic spline) or 2 (Wendland)",
                  c + ".xml: parameter DtMin = 0: expected a number > 0 (the smallest time step, s; gencase resolves "
                      "0 to CoefDtMin h / c0)",
                  c + ".xml: parameter RhopOutMin = 1200: expected a density below rho0 = 1000 kg/m^3 (fluid whose "
                      "density leaves RhopOutMin..RhopOutMax is excluded)"});
  c = edited({{"<posmin x=\"([^\"]*)\" y=\"([^\"]*)\" z=\"[^\"]*\"", "<posmin x=\"$1\" y=\"$2\" z=\"0\""}});
  refused(c, "", {c + ".xml: simulationdomain posmin.z = 0: expected at most the particles' smallest z = -0.05: "
                      "63 of 203 particles lie outside the domain, e.g. id 0 at (-0.05, 0, -0.05)"});
  c = edited({param("Boundary", "2")});
  refused(c, "", {c + ".xml: parameter Boundary = 2: expected 1 (DBC), or boundary normals in the particles (mDBC "
                      "needs them; the case has none: run gencase with Boundary = 2)"});
  // Options that override the case are checked as the case's values, under their own name.
  refused(casep, "--boundary mdbc", {"--boundary mdbc: parameter Boundary = 2: expected 1 (DBC), or boundary normals "
                                     "in the particles (mDBC needs them; the case has none: run gencase with "
                                     "Boundary = 2)"});
  refused(casep, "--tout 0", {"--tout: parameter TimeOut = 0: expected a number > 0 (the interval between "
                              "snapshots, s)"});
  refused(casep, "--tmax -1", {"--tmax: parameter TimeMax = -1: expected a number >= 0 (the simulated time to "
                               "reach, s)"});
  c = edited({param("TimeOut", "0")});
  EXPECT_EQ(run(c + " " + dir + "/out_tout --device cpu --quiet --tmax 0.01 --tout 0.01 --threads 1", err), 0)
      << slurp(err);

  // DtIni has no counterpart in this solver: a value other than the h/c0 gencase writes warns.
  c = edited({param("DtIni", "0.5")});
  EXPECT_EQ(run(c + " " + dir + "/out_dtini --device cpu --quiet --tmax 0.01 --threads 1", err), 0) << slurp(err);
  EXPECT_NE(slurp(err).find("solve: warning: " + c + ".xml: parameter DtIni = 0.5: not used: the first step's dt "
                            "comes from the same rule as every step's"),
            std::string::npos)
      << slurp(err);

  // A restart reads OUTDIR/case.xml: checked as well.
  const std::string out = dir + "/run";
  ASSERT_EQ(run(casep + " " + out + " --device cpu --quiet --tmax 0.02 --tout 0.01 --threads 1", err), 0) << slurp(err);
  const std::string run_case = slurp(out + "/case.xml");
  std::ofstream(out + "/case.xml") << std::regex_replace(run_case, std::regex(" h=\"[^\"]*\""), " h=\"-1\"");
  EXPECT_EQ(run("--restart " + out + "/Part_0001 " + dir + "/run2 --device cpu --quiet", err), 1);
  EXPECT_EQ(slurp(err), "solve: error: " + out + "/case.xml: constants h = -1: expected a number > 0 (the smoothing "
                        "length, m: coefh sqrt(dim) dp, or hdp dp)\n");
  EXPECT_FALSE(fs::exists(dir + "/run2"));
}

// A restart continues its own case only: the CASE argument must exist, and the snapshot's case
// fingerprint must be that of CASE.xml and of OUTDIR/case.xml; its particles must be the case's
// (count with the excluded, each id once). Each refusal is one line and writes nothing. A
// snapshot of format version 1 (no fingerprint) is still read, with a warning.
TEST(SolveCli, RestartChecksTheSnapshotBelongsToTheCase) {
  const std::string dir = scratch_dir("cli_restart_checks");
  const std::string casep = write_case(tiny(), dir + "/case", "tiny"), err = dir + "/err.txt";
  TankSpec other_spec;
  other_spec.dp = 0.02;
  other_spec.length = 0.3;
  other_spec.height = 0.3;
  other_spec.fluid_length = 0.1;
  other_spec.fluid_height = 0.2;
  other_spec.cfl = 0.15;  // the same particles, another time step rule
  const std::string other = write_case(build_tank(other_spec), dir + "/case", "other");
  const std::string out = dir + "/run", snap = out + "/Part_0001";
  ASSERT_EQ(run(casep + " " + out + " --device cpu --quiet --tmax 0.02 --tout 0.01 --threads 1", err), 0) << slurp(err);
  const std::string opts = " --device cpu --quiet --threads 1";
  auto refused = [&](const std::string& args, const std::string& line, const std::string& out_dir) {
    EXPECT_EQ(run(args + opts, err), 1) << args;
    EXPECT_EQ(slurp(err), "solve: error: " + line + "\n") << args;
    EXPECT_FALSE(fs::exists(out_dir)) << "output written for a refused restart";
  };
  refused("--restart " + snap + " " + dir + "/nowhere/tiny " + dir + "/r1",
          "--restart: " + dir + "/nowhere/tiny.xml: case file not found (the CASEDIR/CASE the run was made from)",
          dir + "/r1");
  const std::string fp_tiny = fingerprint_text(case_fingerprint(read_case_xml(casep + ".xml")));
  const std::string fp_other = fingerprint_text(case_fingerprint(read_case_xml(other + ".xml")));
  ASSERT_NE(fp_tiny, fp_other);
  refused("--restart " + snap + " " + other + " " + dir + "/r2",
          "--restart: " + snap + ".bin is a snapshot of another case than " + other + ".xml (case fingerprint " +
              fp_tiny + " in the snapshot, " + fp_other + " of the case; docs/FORMATS.md says what it covers)",
          dir + "/r2");
  // OUTDIR/case.xml replaced by another case's.
  const std::string swapped = dir + "/swapped";
  fs::copy(out, swapped);
  fs::copy_file(other + ".xml", swapped + "/case.xml", fs::copy_options::overwrite_existing);
  refused("--restart " + swapped + "/Part_0001 " + dir + "/r3",
          "--restart: " + swapped + "/Part_0001.bin is a snapshot of another case than " + swapped +
              "/case.xml (case fingerprint " + fp_tiny + " in the snapshot, " + fp_other +
              " of the case; docs/FORMATS.md says what it covers)",
          dir + "/r3");
  // The right case restarts, with or without the CASE argument.
  EXPECT_EQ(run("--restart " + snap + " " + casep + " " + dir + "/r4" + opts, err), 0) << slurp(err);
  EXPECT_EQ(slurp(err), "");

  // A particle listed twice.
  ParticleFile f = read_particle_file(snap + ".bin");
  f.particles.id[1] = f.particles.id[0];
  const std::string dup = dir + "/dup";
  fs::copy(out, dup);
  write_particle_file(dup + "/Part_0001.bin", f);
  refused("--restart " + dup + "/Part_0001 " + dir + "/r5",
          "--restart: " + dup + "/Part_0001.bin: particle id " + std::to_string(f.particles.id[0]) + " appears twice",
          dir + "/r5");

  // Version 1: the header without the fingerprint (8 bytes less; every field offset 8 lower).
  std::string bytes = slurp(snap + ".bin");
  const size_t header_v2 = 72, entry = 32;
  uint32_t fields = 0;
  std::memcpy(&fields, bytes.data() + 24, 4);
  uint32_t version = 1;
  std::memcpy(bytes.data() + 8, &version, 4);
  for (uint32_t k = 0; k < fields; ++k) {
    uint64_t offset = 0;
    char* at = bytes.data() + header_v2 + k * entry + 24;
    std::memcpy(&offset, at, 8);
    offset -= 8;
    std::memcpy(at, &offset, 8);
  }
  bytes.erase(header_v2 - 8, 8);
  const std::string v1 = dir + "/v1";
  fs::copy(out, v1);
  std::ofstream(v1 + "/Part_0001.bin", std::ios::binary | std::ios::trunc) << bytes;
  const ParticleFile old = read_particle_file(v1 + "/Part_0001.bin");
  EXPECT_EQ(old.info.case_fingerprint, 0u);
  EXPECT_EQ(old.particles.pos, read_particle_file(snap + ".bin").particles.pos);
  EXPECT_EQ(run("--restart " + v1 + "/Part_0001 " + casep + " " + dir + "/r6" + opts, err), 0) << slurp(err);
  EXPECT_EQ(slurp(err), "solve: warning: " + v1 + "/Part_0001.bin: written without a case fingerprint (particle "
                        "file version 1): only its particle count and ids are checked against the case\n");
}

// solve --help names every wall model, and probes.csv's numbering as the file has it.
TEST(SolveCli, HelpSaysWhatRunsAndWhatIsWritten) {
  const std::string dir = scratch_dir("cli_help");
  const std::string out = dir + "/help.txt";
  const int rc = std::system((std::string(SPH_SOLVE_EXE) + " --help > " + out + " 2>&1").c_str());
  EXPECT_EQ(WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, 0);
  const std::string help = slurp(out);
  EXPECT_EQ(help.find("(DBC walls"), std::string::npos) << help;  // it runs every wall model
  EXPECT_NE(help.find("walls: DBC, mDBC or the new mDBC, as the case's Boundary and"), std::string::npos) << help;
  EXPECT_NE(help.find("header time,P0,P1,...: P0 is the first --probe"), std::string::npos) << help;
  EXPECT_NE(help.find("'# Pk at x=... y=... z=... m'"), std::string::npos) << help;
}

}  // namespace
}  // namespace sph::test
