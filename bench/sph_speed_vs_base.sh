#!/usr/bin/env bash
# The SPH water box of bench_sph_water_box (21,168 particles, cubic spline,
# ghost walls on five sides, from a hydrostatic start) in this build and in
# the build of an earlier commit, side by side in one script: 1 and 2
# threads, STEPS steps each (default 200), the two builds alternating,
# REPEATS times (default 3). Prints the CPU, the load average, each run's
# wall and CPU seconds and particle-steps per CPU second, and per thread
# count the ratio new/base of each repetition, and each build's gain from
# its second thread. Waiting threads sleep
# (OMP_WAIT_POLICY=passive) so that a loaded machine slows both builds alike.
# The base build goes to BUILD/../build-base (the commit's sources from
# `git archive`, only the benchmark target), once, with this tree's
# bench/sph_water_box.cpp in place of the commit's: the same driver times
# both libraries. `--shuffle` as a fifth argument passes it to both (the
# particles in a random order first: a fluid that has mixed).
# Usage: bench/sph_speed_vs_base.sh [BUILD_DIR] [BASE_COMMIT] [REPEATS] [STEPS] [--shuffle]
set -u
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build}
base_commit=${2:-86ae326}
repeats=${3:-3}
steps=${4:-200}
extra=${5:-}
base_root="$(cd "$build/.." && pwd)/build-base"
base_bench="$base_root/src/build/bench/bench_sph_water_box"
new_bench="$build/bench/bench_sph_water_box"
[ -x "$new_bench" ] || { echo "no $new_bench: build the bench target first"; exit 1; }
if [ "$(cat "$base_root/commit" 2>/dev/null)" != "$base_commit" ]; then
  echo "sources of $base_commit into $base_root/src"
  rm -rf "$base_root/src" && mkdir -p "$base_root/src" || exit 1
  git -C "$here" archive "$base_commit" | tar -x -C "$base_root/src" || exit 1
  echo "$base_commit" >"$base_root/commit"
fi
cmp -s "$here/bench/sph_water_box.cpp" "$base_root/src/bench/sph_water_box.cpp" ||
  cp "$here/bench/sph_water_box.cpp" "$base_root/src/bench/sph_water_box.cpp"
if [ ! -f "$base_root/src/build/CMakeCache.txt" ]; then
  cmake -S "$base_root/src" -B "$base_root/src/build" -DCMAKE_BUILD_TYPE=Release >/dev/null || exit 1
fi
cmake --build "$base_root/src/build" -j "$(nproc)" --target bench_sph_water_box >/dev/null || exit 1
echo "cpu: $(lscpu | sed -n 's/^Model name: *//p'), family $(lscpu | sed -n 's/^CPU family: *//p'), model $(lscpu | sed -n 's/^Model: *//p'), $(nproc) cores"
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
results=$(mktemp)
for r in $(seq "$repeats"); do
  for threads in 1 2; do
    for which in base new; do
      bench=$base_bench
      [ "$which" = new ] && bench=$new_bench
      line=$(OMP_NUM_THREADS=$threads OMP_WAIT_POLICY=passive "$bench" --profile-steps="$steps" $extra | grep '^wall ') ||
        { echo "run failed ($which, $threads threads)"; exit 1; }
      echo "run $r  $threads thread(s)  $which: $line"
      echo "$r $threads $which $(echo "$line" | sed -E 's/^wall [0-9.]+ s: ([0-9.e+]+) .*cpu [0-9.]+ s: ([0-9.e+]+) .*/\2 \1/')" >>"$results"
    done
  done
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "particle-steps per CPU second, new / base, repetition by repetition:"
for threads in 1 2; do
  awk -v t="$threads" '$2 == t { rate[$1 " " $3] = $4; reps[$1] = 1 }
    END { printf "  %d thread(s):", t; for (r in reps) printf " %.3f", rate[r " new"] / rate[r " base"]; printf "\n" }' "$results"
done
echo "gain of the second thread (particle-steps per wall second, 2 threads / 1), repetition by repetition:"
for which in base new; do
  awk -v w="$which" '$3 == w { rate[$1 " " $2] = $5; reps[$1] = 1 }
    END { printf "  %s:", w; for (r in reps) printf " %.3f", rate[r " 2"] / rate[r " 1"]; printf "\n" }' "$results"
done
rm -f "$results"
