#!/usr/bin/env bash
# Runs every scene of the seed paper's section 3 (configs/paper/), then makes
# the figures (tools/plot.py, what `seiche plot` runs) and the number tables
# (benchmarks/paper/paper_table.py) that docs/reproduction.md quotes.
#
#   tools/reproduce.sh [--build DIR] [--out DIR] [--dx DX] [--only LIST] [--threads N]
#
#   --build DIR   build folder holding bin/seiche (default: build)
#   --out DIR     where runs, figures and tables go (default: reproduction)
#   --dx DX       fluid particle spacing in m for the water and wet scenes
#                 (default: the scenes' own 0.0015, the paper's). 0.003 runs
#                 about 8 times faster with the error docs/reproduction.md gives.
#   --only LIST   comma-separated scene names (e.g. pulse_c1_wet,pulse_c1_dry)
#   --threads N   OpenMP threads of the fluid (default: the scene's, 0 = all)
#   --convergence also run the pulse_c1_wet study (dx 3, 2, 1.5 mm; alpha; c0)
#
# Every run writes OUT/<scene>/run.h5; OUT/tables/*.csv and OUT/figures/*/ are
# made from those files alone. A scene that fails is reported and the script
# goes on; the exit code is the number of failed runs.
set -u
here="$(cd "$(dirname "$0")/.." && pwd)"
build="$here/build"
out="$here/reproduction"
dx=""
only=""
threads=""
convergence=0
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --dx) dx="$2"; shift 2 ;;
    --only) only="$2"; shift 2 ;;
    --threads) threads="$2"; shift 2 ;;
    --convergence) convergence=1; shift ;;
    -h|--help) sed -n '2,20p' "$0"; exit 0 ;;
    *) echo "reproduce.sh: unknown option '$1' (see --help)" >&2; exit 64 ;;
  esac
done
seiche="$build/bin/seiche"
py=/usr/bin/python3  # Debian's, with python3-matplotlib and python3-h5py
[ -x "$seiche" ] || { echo "reproduce.sh: no $seiche; build the seiche target first" >&2; exit 66; }
mkdir -p "$out/tables" "$out/figures"

failed=0
wanted() { [ -z "$only" ] || [[ ",$only," == *",$1,"* ]]; }

# run NAME SCENE [--set ...]: one run into OUT/NAME, wall time from /meta.
run() {
  local name="$1" scene="$2"
  shift 2
  wanted "$name" || return 0
  local extra=()
  case "$scene" in *_wet.yaml|*_water.yaml)
    [ -n "$dx" ] && extra+=(--set "fluid.dx=$dx")
    [ -n "$threads" ] && extra+=(--set "fluid.threads=$threads") ;;
  esac
  echo "== $name: seiche run configs/paper/$scene ${extra[*]} $*"
  rm -rf "$out/$name"
  if ! "$seiche" run "$here/configs/paper/$scene" --output "$out/$name" --quiet "${extra[@]}" "$@" \
      > "$out/$name.log" 2>&1; then
    echo "   FAILED (see $out/$name.log)"
    failed=$((failed + 1))
  fi
}

# The paper's runs (section 3.1 Fig. 3-10, section 3.2 Fig. 11-14).
for s in pulse_a pulse_b pulse_c1 elcentro; do run "${s}_dry" "${s}_dry.yaml"; done
for s in pulse_a pulse_b pulse_c1; do run "${s}_water" "${s}_water.yaml"; done
for s in pulse_a pulse_b pulse_c1 elcentro; do run "${s}_wet" "${s}_wet.yaml"; done

if [ "$convergence" = 1 ]; then
  # Speed against error on pulse_c1_wet (docs/reproduction.md, section 5).
  for d in 0.003 0.002 0.0015; do
    only_saved="$only"; only=""
    dx_saved="$dx"; dx=""
    run "conv_dx${d}" pulse_c1_wet.yaml --set "fluid.dx=$d"
    dx="$dx_saved"; only="$only_saved"
  done
  for a in 0.1 0.3; do run "conv_alpha${a}" pulse_c1_wet.yaml --set "fluid.dx=0.003" --set "fluid.viscosity.alpha=$a"; done
  for c in 20 40; do run "conv_c${c}" pulse_c1_wet.yaml --set "fluid.dx=0.003" --set "fluid.sound_speed=$c"; done
fi

# Tables and figures from the run files that exist.
runs=()
for d in "$out"/*/; do [ -f "$d/run.h5" ] && runs+=("$d"); done
if [ ${#runs[@]} -gt 0 ]; then
  "$py" "$here/benchmarks/paper/paper_table.py" "${runs[@]}" --csv "$out/tables/runs.csv" > "$out/tables/runs.txt"
fi
fig() {  # fig NAME RUN [RUN2 ...]: figures of one run or an overlay
  local name="$1"
  shift
  for r in "$@"; do [ -f "$out/$r/run.h5" ] || return 0; done
  local files=()
  for r in "$@"; do files+=("$out/$r/run.h5"); done
  mkdir -p "$out/figures/$name"
  # tools/plot.py directly: `seiche plot` finds it only from a build folder inside the checkout.
  "$py" "$here/tools/plot.py" "${files[@]}" --output "$out/figures/$name" --labels "$@" > /dev/null 2>&1 ||
    echo "   plot $name failed"
}
for s in pulse_a pulse_b pulse_c1 elcentro; do
  fig "${s}_wet" "${s}_wet"
  fig "${s}_wet_vs_dry" "${s}_wet" "${s}_dry"
  fig "${s}_dry" "${s}_dry"
done
for s in pulse_a pulse_b pulse_c1; do fig "${s}_plate_vs_water" "${s}_wet" "${s}_water"; done
fig pulses_wet pulse_a_wet pulse_b_wet pulse_c1_wet
fig pulses_dry pulse_a_dry pulse_b_dry pulse_c1_dry
echo "tables: $out/tables/runs.txt, figures: $out/figures/, failed runs: $failed"
exit "$failed"
