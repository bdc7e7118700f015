#!/usr/bin/env bash
# mDBC validation (issue 4) on the CPU: the end-to-end cases of tests/mdbc_e2e with DBC, the
# original mDBC (SlipMode 1) and the new mDBC side by side, and longer/finer variants than the
# ctest tests run. Prints one line per run; takes several minutes on 2 cores.
#   scripts/validate_mdbc.sh [BUILD_DIR] [THREADS]
set -euo pipefail
BUILD=${1:-build}
THREADS=${2:-1}
R="$BUILD/bin/mdbc_e2e_report"
[ -x "$R" ] || { echo "validate_mdbc.sh: $R not found (build the target mdbc_e2e_report)" >&2; exit 1; }
run() { echo "+ mdbc_e2e_report $*" >&2; "$R" "$@" --threads "$THREADS"; }

echo "== still water 1 m deep with the bump, 2 s (wall pressure, gap, spurious speed)"
for b in mdbc-noslip mdbc dbc; do run still_water --boundary $b; done
echo "== still water, finer (dp = 0.025 m, 40 particles over the depth)"
run still_water --boundary mdbc-noslip --dp 0.025
echo "== Poiseuille, Re = 1, 25 across, 6 decay times (steady profile and transient vs the series)"
for b in mdbc-noslip mdbc dbc; do run poiseuille --boundary $b --across 25 --tau 6; done
echo "== Poiseuille, 41 across"
run poiseuille --boundary mdbc-noslip --across 41 --tau 6
echo "== start-up Couette flow, the upper plate a moving boundary, Re = 1, 25 across, 5 decay times"
for b in mdbc-noslip mdbc dbc; do run couette --boundary $b --across 25 --tau 5; done
echo "== Couette, 50 across"
run couette --boundary mdbc-noslip --across 50 --tau 5
echo "== free-slip channel (plug flow), 1 and 6 decay times"
run poiseuille --boundary mdbc-freeslip --across 25 --tau 1
run poiseuille --boundary mdbc-freeslip --across 25 --tau 6
echo "== beach 1:5 with a bore (isolated particles above the still-water line)"
for b in mdbc-noslip mdbc dbc; do run beach --boundary $b; done
run beach --boundary mdbc-noslip --dp 0.0125
echo "== mixed DBC + mDBC walls"
run mixed
