#!/usr/bin/env bash
# Installs, builds and runs the main job: a coupled run of the paper's scene.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
SCENE="${1:-configs/paper/pulse_c1_wet.yaml}"
OUT="${2:-out/main}"
echo "== seiche run $SCENE --output $OUT"
build/bin/seiche run "$SCENE" --output "$OUT"
echo "== plotting into $OUT"
build/bin/seiche plot "$OUT/run.h5" --output "$OUT" || echo "(plotting skipped)"
