#!/usr/bin/env bash
# Prepared in session 7 for the warp-walk branch (carry build-devJ build-devK build-devK1 scripts/dev/device_warp_walk.sh):
# gpu tests of build-devK (the branch, SPH_WALK_TILES=4; includes GpuWarpWalk for 1, 2, 4 tiles), then bench
# v8 (build-devJ, main at 87abafc) against K1 (1 tile per flush) and K (4) at 5.3 M, on one machine.
# Predictions (bench/warp_stats, 1.4 M): body runs -22 % (1 tile), -44 % (4 tiles); tests +28 %.
set -u
mkdir -p /work; [ -e /work/main ] || ln -s "$PWD" /work/main
R=$OUT/r; mkdir -p $R
nvidia-smi --query-gpu=name,driver_version --format=csv > $R/gpu.txt 2>&1
rm -f build-cuda; ln -s build-devK build-cuda
timeout 120 ctest --test-dir build-cuda -L gpu --output-on-failure > $R/gpu_tests_K.txt 2>&1; echo "ctest K rc=$? at $SECONDS s"; grep -E "tests passed|Failed|\*\*\*" $R/gpu_tests_K.txt | head -8
tar czf $OUT/r.tgz -C $OUT r
export BENCH_DP=0.0055 BENCH_STEPS=200 BENCH_MEMORY_MAX=0 BENCH_WORK=/tmp/sph_bench BENCH_BUDGET_S=55
for b in J K1 K; do
  OUT=$R/$b BENCH_MODELS="dbc mdbc" timeout 80 scripts/bench build-dev$b > /dev/null 2>&1; echo "== $b"; sed -n 3,4p $R/$b/report.txt
  tar czf $OUT/r.tgz -C $OUT r
done
echo "done at $SECONDS s"
