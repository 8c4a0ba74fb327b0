#!/usr/bin/env bash
# Runs every scene of the seed paper's section 3 (configs/paper/), one at a
# time, then makes the figures (tools/plot.py, what `seiche plot` runs) and the
# number tables (benchmarks/paper/paper_table.py) that docs/reproduction.md quotes.
#
#   tools/reproduce.sh [--build DIR] [--out DIR] [--dx DX] [--only LIST] [--threads N]
#                      [--convergence] [--no-figures] [--doc-figures DIR]
#
#   --build DIR   build folder holding bin/seiche (default: build)
#   --out DIR     where runs, figures and tables go (default: reproduction)
#   --dx DX       fluid particle spacing in m for the water and wet scenes
#                 (default: the scenes' own 0.0015, the paper's). 0.003 runs
#                 about 6 times faster with the error docs/reproduction.md gives.
#   --only LIST   comma-separated run names (e.g. pulse_c1_wet,pulse_c1_dry,conv_dx0.003)
#   --threads N   OpenMP threads of the fluid (default: the scene's, 0 = all)
#   --convergence also run the pulse_c1_wet study at dx 3 and 2 mm and, at 3 mm,
#                 alpha 0.1 and 0.3 and c0 20 and 40 m/s (the 1.5 mm point is
#                 the pulse_c1_wet run itself); obeys --only like the others
#   --no-figures  runs and tables only
#   --doc-figures DIR  also copy the figures docs/reproduction.md shows into DIR
#                 (e.g. docs/figures/reproduction), as 128-colour PNGs (< 150 kB)
#
# Every run writes OUT/<name>/run.h5, OUT/<name>.log (its stderr), OUT/<name>.time
# (/usr/bin/time -v: wall, CPU, memory) and OUT/<name>.load (uptime before,
# every 30 s during and after: the machine may be shared). OUT/tables/runs.txt
# (.csv, and .md: the page's columns) and OUT/tables/timing.txt are made from those files alone, as are
# OUT/figures/*/. A run that fails is reported and the script goes on; the exit
# code is the number of failed runs. Runs never overlap.
set -u
# Everything is in main, read whole before it runs: editing this file while it
# runs (it takes an hour) no longer makes bash execute from a shifted offset.
main() {
here="$(cd "$(dirname "$0")/.." && pwd)"
build="$here/build"
out="$here/reproduction"
dx=""
only=""
threads=""
convergence=0
figures=1
doc_figures=""
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --dx) dx="$2"; shift 2 ;;
    --only) only="$2"; shift 2 ;;
    --threads) threads="$2"; shift 2 ;;
    --convergence) convergence=1; shift ;;
    --no-figures) figures=0; shift ;;
    --doc-figures) doc_figures="$2"; shift 2 ;;
    -h|--help) sed -n '2,/^set -u/{/^#/s/^# \{0,1\}//p}' "$0"; exit 0 ;;
    *) echo "reproduce.sh: unknown option '$1' (see --help)" >&2; exit 64 ;;
  esac
done
build="$(cd "$build" 2>/dev/null && pwd || echo "$build")"
seiche="$build/bin/seiche"
py=/usr/bin/python3  # Debian's, with python3-matplotlib and python3-h5py
[ -x "$seiche" ] || { echo "reproduce.sh: no $seiche; build the seiche target first" >&2; exit 66; }
[ -x /usr/bin/time ] || { echo "reproduce.sh: needs /usr/bin/time (Debian package time)" >&2; exit 69; }
export OMP_WAIT_POLICY="${OMP_WAIT_POLICY:-PASSIVE}"  # idle threads must not spin on a shared machine
mkdir -p "$out/tables" "$out/figures"

failed=0
wanted() { [ -z "$only" ] || [[ ",$only," == *",$1,"* ]]; }

# run NAME SCENE [--set ...]: one run into OUT/NAME, timed, with the load average sampled.
# --dx applies to the water and wet scenes; a --set fluid.dx=... in the arguments wins over it.
run() {
  local name="$1" scene="$2"
  shift 2
  wanted "$name" || return 0
  local extra=()
  case "$scene" in *_wet.yaml|*_water.yaml)
    [ -n "$dx" ] && [[ " $* " != *" fluid.dx="* ]] && extra+=(--set "fluid.dx=$dx")
    [ -n "$threads" ] && extra+=(--set "fluid.threads=$threads") ;;
  esac
  local cmd=("$seiche" run "$here/configs/paper/$scene" --output "$out/$name" --quiet "${extra[@]}" "$@")
  echo "== $name: ${cmd[*]}"
  rm -rf "$out/$name"
  { echo "# ${cmd[*]}"; echo "start $(date -u +%FT%TZ) $(uptime)"; } > "$out/$name.load"
  ( while sleep 30; do echo "during $(date -u +%FT%TZ) $(uptime)"; done >> "$out/$name.load" ) &
  local sampler=$!
  /usr/bin/time -v -o "$out/$name.time" "${cmd[@]}" > "$out/$name.log" 2>&1
  local rc=$?
  kill "$sampler" 2>/dev/null
  wait "$sampler" 2>/dev/null
  echo "end $(date -u +%FT%TZ) rc=$rc $(uptime)" >> "$out/$name.load"
  if [ "$rc" != 0 ]; then
    echo "   FAILED, exit code $rc (see $out/$name.log)"
    failed=$((failed + 1))
  fi
  sed -n 's/^\s*\(Elapsed (wall clock) time.*\|User time.*\|System time.*\|Percent of CPU.*\)$/   \1/p' "$out/$name.time"
}

# The paper's runs (section 3.1 Fig. 2-10, section 3.2 Fig. 11-14).
run dry_vibration dry_vibration.yaml
for s in pulse_a pulse_b pulse_c1 elcentro; do run "${s}_dry" "${s}_dry.yaml"; done
for s in pulse_a pulse_b pulse_c1; do run "${s}_wet" "${s}_wet.yaml"; done
for s in pulse_a pulse_b pulse_c1; do run "${s}_water" "${s}_water.yaml"; done
run elcentro_wet elcentro_wet.yaml

conv=(pulse_c1_wet)
if [ "$convergence" = 1 ]; then
  # Speed against error on pulse_c1_wet (docs/reproduction.md, section 7).
  for d in 0.003 0.002; do run "conv_dx${d}" pulse_c1_wet.yaml --set "fluid.dx=$d"; conv+=("conv_dx${d}"); done
  for a in 0.1 0.3; do
    run "conv_alpha${a}" pulse_c1_wet.yaml --set "fluid.dx=0.003" --set "fluid.viscosity.alpha=$a"
    conv+=("conv_alpha${a}")
  done
  for c in 20 40; do
    run "conv_c${c}" pulse_c1_wet.yaml --set "fluid.dx=0.003" --set "fluid.sound_speed=$c"
    conv+=("conv_c${c}")
  done
fi

# Tables from the run files that exist.
runs=()
for d in "$out"/*/; do [ -f "$d/run.h5" ] && runs+=("$d"); done
if [ ${#runs[@]} -gt 0 ]; then
  "$py" "$here/benchmarks/paper/paper_table.py" "${runs[@]}" --csv "$out/tables/runs.csv" > "$out/tables/runs.txt"
  "$py" "$here/benchmarks/paper/paper_table.py" "${runs[@]}" --markdown > "$out/tables/runs.md"
fi
{
  printf '%-22s %6s %10s %9s %9s %5s  %s\n' run rc wall_s user_s sys_s cpu load_1min_start/max/end
  for d in "${runs[@]}"; do
    n="$(basename "$d")"
    [ -f "$out/$n.time" ] || continue
    awk -v n="$n" -F': ' '
      /Elapsed \(wall clock\)/ { k = split($2, p, ":"); w = 0; for (i = 1; i <= k; i++) w = w * 60 + p[i] }
      /User time/ { u = $2 } /System time/ { s = $2 } /Percent of CPU/ { c = $2 } /Exit status/ { r = $2 }
      END { printf "%-22s %6s %10.1f %9.1f %9.1f %5s  ", n, r, w, u, s, c }' "$out/$n.time"
    awk '{ for (i = 1; i <= NF; i++) if ($i == "average:") { v = $(i + 1) + 0; if (!n++) a = v; if (v > m) m = v; e = v } }
      END { printf "%.2f/%.2f/%.2f\n", a, m, e }' "$out/$n.load"
  done
} > "$out/tables/timing.txt"

[ "$figures" = 1 ] || { echo "tables: $out/tables/, failed runs: $failed"; exit "$failed"; }
fig() {  # fig NAME RUN [RUN2 ...]: figures of one run or an overlay
  local name="$1"
  shift
  for r in "$@"; do [ -f "$out/$r/run.h5" ] || return 0; done
  local files=()
  for r in "$@"; do files+=("$out/$r/run.h5"); done
  local snaps=auto
  [ $# -gt 1 ] && snaps=none  # particle snapshots only in the one-run figures
  mkdir -p "$out/figures/$name"
  # tools/plot.py directly: `seiche plot` finds it only from a build folder inside the checkout.
  "$py" "$here/tools/plot.py" "${files[@]}" --output "$out/figures/$name" --labels "$@" --snapshots "$snaps" \
    > /dev/null 2>&1 ||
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
present=()
for r in "${conv[@]}"; do [ -f "$out/$r/run.h5" ] && present+=("$r"); done
if [ ${#present[@]} -gt 1 ]; then
  fig convergence "${present[@]}"
  mkdir -p "$out/figures/convergence"
  "$py" "$here/benchmarks/paper/paper_table.py" "${present[@]/#/$out/}" \
    --convergence-plot "$out/figures/convergence/convergence.png" > "$out/tables/convergence.txt"
fi
if [ -n "$doc_figures" ]; then
  mkdir -p "$doc_figures"
  # page name = figure made above; a missing one is skipped
  "$py" - "$out/figures" "$doc_figures" <<'PY'
import os, sys
from PIL import Image
src, dst = sys.argv[1:3]
for name, made in [
    ("dry_pulses_tip", "pulses_dry/compare_tip_displacement"),
    ("elcentro_dry_tip", "elcentro_dry/tip_displacement"),
    ("wet_pulses_tip", "pulses_wet/compare_tip_displacement"),
    ("c1_wet_vs_dry_tip", "pulse_c1_wet_vs_dry/compare_tip_displacement"),
    ("elcentro_wet_vs_dry_tip", "elcentro_wet_vs_dry/compare_tip_displacement"),
    ("a_plate_vs_water_levels", "pulse_a_plate_vs_water/compare_water_level"),
    ("b_plate_vs_water_levels", "pulse_b_plate_vs_water/compare_water_level"),
    ("c1_plate_vs_water_levels", "pulse_c1_plate_vs_water/compare_water_level"),
    ("convergence_c1", "convergence/convergence"),
    ("c1_convergence_tip", "convergence/compare_tip_displacement"),
]:
    f = os.path.join(src, made + ".png")
    if os.path.exists(f):
        im = Image.open(f).convert("RGB").quantize(colors=128, method=Image.Quantize.MEDIANCUT)
        im.save(os.path.join(dst, name + ".png"), optimize=True)
        print(f"   {name}.png <- {made}.png")
PY
fi
echo "tables: $out/tables/, figures: $out/figures/, failed runs: $failed"
exit "$failed"
}
main "$@"; exit
