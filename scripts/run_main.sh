#!/usr/bin/env bash
# Installs, builds and runs the main job: a coupled run of the paper's scene
# (configs/paper/pulse_c1_wet.yaml: the submerged rubber plate under the
# Makris-Black C1 pulse, dx = 1.5 mm), then plots it.
#   bash scripts/run_main.sh [SCENE] [OUTDIR]   (replaces an earlier run in OUTDIR: --overwrite)
#   SEICHE_MAIN_END=0.5 bash scripts/run_main.sh   # a shorter run (default: the paper's 2 s)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
SCENE="${1:-configs/paper/pulse_c1_wet.yaml}"
OUT="${2:-out/main}"
END="${SEICHE_MAIN_END:-2.0}"
echo "== seiche run $SCENE --output $OUT --set time.end=$END --overwrite"
build/bin/seiche run "$SCENE" --output "$OUT" --set "time.end=$END" --overwrite
echo "== plotting into $OUT"
build/bin/seiche plot "$OUT/run.h5" --output "$OUT" || echo "(plotting failed; the run itself is in $OUT/run.h5)"
