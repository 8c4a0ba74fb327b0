#!/usr/bin/env bash
# Installs, builds and runs every test (unit, component and validation).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
echo "== running the tests"
ctest --test-dir build --output-on-failure -j "${SEICHE_TEST_JOBS:-2}" --timeout 1500
