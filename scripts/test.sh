#!/usr/bin/env bash
# Installs, builds and runs every test (unit, component and validation).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
echo "== running the tests"
# Tests run two at a time on 2 cores, each with OpenMP threads: idle threads
# should sleep, not spin, or they steal the other test's core.
export OMP_WAIT_POLICY="${OMP_WAIT_POLICY:-PASSIVE}"
ctest --test-dir build --output-on-failure -j "${SEICHE_TEST_JOBS:-2}" --timeout 1500
