#!/usr/bin/env bash
# case.simd: an unknown value is exit 2 naming the key; "portable" runs the
# AVX2 + FMA builds whatever wider units the processor has, so on an AVX-512
# processor it ends in the same state_digest as "avx2" (the digest of the
# AVX2 machines), for SPH alone and for SPH-DEM, and "native" (8 lanes there)
# in another one (so the check can fail); the DEM's bits do not depend on
# the width ("sse2" and "avx2" give one digest).
set -u
laden=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

digest() { grep -o '"state_digest": "[0-9a-f]*"' "$1/summary.json" | cut -d'"' -f4; }

poiseuille="$src/cases/paper/poiseuille.toml"
single="$src/cases/paper/single_particle.toml"
bed="$src/cases/demo/settling_bed.toml"
sph=(--set case.end_time=0.002 --set "sph.analysis.times=[0.001]")
sph_dem=(--set case.end_time=0.03 --set sph.spacing=0.008 --set sph.smoothing_length=0.012
         --set sph.settling.duration=0.01 --set coupling.release_time=0.02
         --set sph.packing.steps=50 --set sph.packing.gravity_duration=0.01)  # the case packs 5000 steps and 1 s under gravity (about 25 s); 50 steps and 0.01 s keep both stages in the run
dem=(--set case.end_time=0.02)

# An unknown value: exit 2, the key and the value named, no output folder.
msg=$("$laden" run "$poiseuille" --out "$work/unknown" --set case.simd=avx1024 2>&1)
rc=$?
if [ $rc -ne 2 ] || ! grep -qF "case.simd" <<< "$msg" || ! grep -qF "avx1024" <<< "$msg" || [ -e "$work/unknown" ]; then
  echo "FAIL unknown value: exit $rc, '$msg'"; failures=$((failures + 1))
else
  echo "ok   unknown value: $msg"
fi

runs() {  # name simd case_file args...: runs the case, prints its digest (empty on failure)
  local name=$1 simd=$2 case_file=$3
  shift 3
  "$laden" run "$case_file" --out "$work/$name.$simd" --threads 1 --set case.output_interval=0 \
    --set case.simd="$simd" "$@" > "$work/$name.$simd.log" 2>&1 && digest "$work/$name.$simd"
}

same() {  # what, digest a, digest b
  if [ -z "$2" ] || [ "$2" != "$3" ]; then echo "FAIL $1: $2 and $3"; failures=$((failures + 1))
  else echo "ok   $1 ($2)"; fi
}
differ() {
  if [ -z "$2" ] || [ -z "$3" ] || [ "$2" = "$3" ]; then echo "FAIL $1: '$2' and '$3'"; failures=$((failures + 1))
  else echo "ok   $1 ($2, $3)"; fi
}

# Does this processor run the AVX-512 and AVX2 builds? (an input error else)
"$laden" check "$poiseuille" --set case.simd=avx512 > /dev/null 2>&1 && wide=1 || wide=0
"$laden" check "$poiseuille" --set case.simd=avx2 > /dev/null 2>&1 && avx2=1 || avx2=0

if [ $wide -eq 1 ]; then
  same "SPH: portable as avx2" "$(runs sph portable "$poiseuille" "${sph[@]}")" "$(runs sph avx2 "$poiseuille" "${sph[@]}")"
  differ "SPH: native (8 lanes) not as portable" "$(digest "$work/sph.portable")" \
    "$(runs sph native "$poiseuille" "${sph[@]}")"
  same "SPH-DEM: portable as avx2" "$(runs sph_dem portable "$single" "${sph_dem[@]}")" \
    "$(runs sph_dem avx2 "$single" "${sph_dem[@]}")"
  differ "SPH-DEM: native (8 lanes) not as portable" "$(digest "$work/sph_dem.portable")" \
    "$(runs sph_dem native "$single" "${sph_dem[@]}")"
else
  echo "skip portable against avx2 and native: this processor has no AVX-512"
fi

if [ $avx2 -eq 1 ]; then
  same "DEM: sse2 as avx2" "$(runs dem sse2 "$bed" "${dem[@]}")" "$(runs dem avx2 "$bed" "${dem[@]}")"
else
  echo "skip the DEM widths: this processor has no AVX2"
fi
[ $failures -eq 0 ]
