#!/usr/bin/env bash
# `cmake --install` and the CMake package: the build is installed into a
# prefix in this test's folder; a program outside the tree, written here,
# finds the package with find_package(laden) (a version too new is refused),
# links laden::laden, compiles every public header, loads the installed demo
# case through the library and runs 1000 DEM steps of it (a free fall,
# checked against -g t); the installed program checks an installed case and,
# the prefix moved elsewhere, finds its campaign relative to itself and runs
# one quick run of it with the installed report script (and says where it
# looked, and --campaign, when the campaign is gone).
set -eu
laden=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMP_WAIT_POLICY=passive
fail() { echo "$1"; [ -z "${2:-}" ] || cat "$2"; exit 1; }

# The build tree of this program: the folder above it holding CMakeCache.txt.
build=$(cd "$(dirname "$laden")" && pwd)
while [ ! -f "$build/CMakeCache.txt" ]; do
  [ "$build" != / ] || fail "no CMakeCache.txt above $laden"
  build=$(dirname "$build")
done
cache() { sed -n "s/^$1:[A-Z]*=//p" "$build/CMakeCache.txt"; }
cmake=$(cache CMAKE_COMMAND)
libdir=$(cache CMAKE_INSTALL_LIBDIR)

# What `cmake --install "$build" --prefix "$prefix"` runs for src/ (every
# install rule of laden is there, cmake/laden_install.cmake), without the
# top-level script's install_manifest.txt in the build tree: this test writes
# only into its own folder.
prefix=$work/prefix
"$cmake" -DCMAKE_INSTALL_PREFIX="$prefix" -P "$build/src/cmake_install.cmake" > "$work/install.log" 2>&1 ||
  fail "the install failed" "$work/install.log"
for file in bin/laden include/laden/config.hpp include/laden/runner.hpp include/laden/particle_store.hpp \
            "$libdir/cmake/laden/ladenConfig.cmake" "$libdir/cmake/laden/ladenConfigVersion.cmake" \
            "$libdir/cmake/laden/laden-targets.cmake" share/laden/cases/demo/settling_bed.toml \
            share/laden/cases/campaigns/paper.toml share/laden/tools/paper_report.py; do
  [ -f "$prefix/$file" ] || fail "not installed: $file" "$work/install.log"
done
for module in core spatial io dem sph fvm coupling run; do
  [ -f "$prefix/$libdir/libladen_$module.a" ] || fail "not installed: $libdir/libladen_$module.a"
done

# A program outside the tree, against the installed package only: the free
# fall below, and every public header.
mkdir -p "$work/consumer"
cat > "$work/consumer/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.20)
project(free_fall LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(laden ${WANTED_VERSION} REQUIRED)
add_executable(free_fall free_fall.cpp)
add_library(every_header OBJECT every_header.cpp)
target_link_libraries(every_header PRIVATE laden::laden)
target_link_libraries(free_fall PRIVATE laden::laden)
target_compile_definitions(free_fall PRIVATE DEMO_CASE="${laden_DATA_DIR}/cases/demo/settling_bed.toml")
CMAKE
cat > "$work/consumer/free_fall.cpp" <<'CPP'
// The installed demo case through the library: 1000 steps, then the number
// of spheres, the time and their mean vertical velocity.
#include <cstdio>
#include <laden/config.hpp>
#include <laden/domain.hpp>
#include <laden/output_dir.hpp>
#include <laden/particle_store.hpp>
#include <laden/program.hpp>

int main(int, char** argv) {
  const laden::Schema schema = laden::run::full_schema();
  const laden::Config config = laden::Config::load(DEMO_CASE, {}, schema);
  const laden::Domain domain = laden::domain_from_config(config);
  laden::io::OutputDir out(argv[1]);
  auto simulation = laden::run::full_registry().make(config.string("fluid.method"), config, domain, out);
  for (int step = 0; step < 1000; ++step) simulation->advance();
  const laden::dem::ParticleStore& spheres = *simulation->solid_particles();
  double w = 0.0;
  for (std::size_t i = 0; i < spheres.owned(); ++i) w += spheres.velocity[i].z;
  std::printf("spheres %zu steps %llu time %.17g mean_w %.17g\n", spheres.owned(),
              static_cast<unsigned long long>(simulation->step_count()), simulation->time(), w / spheres.owned());
}
CPP
# Every installed header compiles with what the package gives, except the
# lane bodies (*_body.hpp, and the pack one that reads its wrapper's
# LADEN_*_NAMESPACE) that a wrapper header includes with its macros defined.
for header in "$prefix"/include/laden/*.hpp; do
  case $header in *_body.hpp) continue ;; esac
  if grep -q "LADEN_[A-Z_]*NAMESPACE" "$header" && ! grep -q "#define LADEN_" "$header"; then continue; fi
  echo "#include <laden/$(basename "$header")>"
done > "$work/consumer/every_header.cpp"
[ "$(wc -l < "$work/consumer/every_header.cpp")" -gt 100 ] || fail "too few headers installed" "$work/consumer/every_header.cpp"
version=$("$prefix/bin/laden" --version | sed 's/^laden //')
configure() {  # $1: the version asked for
  "$cmake" -S "$work/consumer" -B "$work/consumer/build" -DCMAKE_BUILD_TYPE= -DCMAKE_PREFIX_PATH="$prefix" \
    -DCMAKE_CXX_COMPILER="$(cache CMAKE_CXX_COMPILER)" -DWANTED_VERSION="$1" > "$work/configure.log" 2>&1
}
if configure 99.0; then fail "find_package(laden 99.0) accepted version $version" "$work/configure.log"; fi
grep -q "version: $version" "$work/configure.log" || fail "the version file was not consulted" "$work/configure.log"
rm -rf "$work/consumer/build"
configure "$version" || fail "find_package(laden $version) failed" "$work/configure.log"
"$cmake" --build "$work/consumer/build" --parallel 2 > "$work/build.log" 2>&1 || fail "the outside program did not build" "$work/build.log"
"$work/consumer/build/free_fall" "$work/free_fall_out" > "$work/free_fall.txt" 2>&1 ||
  fail "the outside program failed" "$work/free_fall.txt"
# The demo: counts = [12, 12, 15] spheres, 1 mm gaps (jitter at most 0.4 mm
# each way), the lowest centre 10 mm above the floor: no contact before
# t = sqrt(2 (0.010 - 0.002 - 0.0004) / 9.81) = 0.039 s, so until then every
# sphere falls freely, w = -g t (Newton's second law; a velocity update of
# -g dt per step is exact up to rounding).
read -r _ spheres _ steps _ time _ mean_w < "$work/free_fall.txt"
[ "$spheres" = 2160 ] || fail "the outside program saw $spheres spheres, expected 12 x 12 x 15 = 2160" "$work/free_fall.txt"
[ "$steps" = 1000 ] || fail "the outside program ran $steps steps, expected 1000" "$work/free_fall.txt"
awk -v t="$time" -v w="$mean_w" 'BEGIN {
  if (!(t > 0.002 && t < 0.039)) { print "time " t " outside the free fall (0.002, 0.039) s"; exit 1 }
  d = (w + 9.81 * t) / (9.81 * t); if (d < 0) d = -d
  if (d > 1e-9) { print "mean w " w " against -g t = " -9.81 * t ": relative deviation " d; exit 1 } }' ||
  fail "not a free fall" "$work/free_fall.txt"

# The installed program, the prefix moved: it finds its cases and campaign
# relative to itself.
mv "$prefix" "$work/moved"
prefix=$work/moved
"$prefix/bin/laden" check "$prefix/share/laden/cases/demo/settling_bed.toml" > "$work/check.log" 2>&1 ||
  fail "the installed laden check failed" "$work/check.log"
grep -q "valid" "$work/check.log" || fail "laden check did not say valid" "$work/check.log"
"$prefix/bin/laden" paper --quick --only poiseuille --out "$work/report" > "$work/paper.log" 2>&1 ||
  fail "the installed laden paper failed" "$work/paper.log"
grep -q "^laden paper: 1 runs (quick tier)" "$work/paper.log" || fail "not the one run asked for" "$work/paper.log"
grep -q "poiseuille .*done" "$work/paper.log" || fail "the run did not run" "$work/paper.log"
grep -qF "$prefix/share/laden/cases/campaigns/../../tools/paper_report.py" "$work/paper.log" ||
  fail "the report script is not the installed one" "$work/paper.log"
[ -f "$work/report/index.html" ] || fail "no report written" "$work/paper.log"

# No campaign next to the program: exit 2, naming the paths tried and --campaign.
rm -r "$prefix/share/laden/cases/campaigns"
set +e
"$prefix/bin/laden" paper --quick --out "$work/report2" > "$work/missing.log" 2>&1
rc=$?
set -e
[ "$rc" -eq 2 ] || fail "a missing campaign gave exit $rc, expected 2" "$work/missing.log"
grep -qF "$prefix/share/laden/cases/campaigns/paper.toml" "$work/missing.log" || fail "the path tried is not named" "$work/missing.log"
grep -q -- "--campaign" "$work/missing.log" || fail "--campaign is not named" "$work/missing.log"
set +e
"$prefix/bin/laden" paper --campaign "$work/no_such_campaign.toml" > "$work/missing.log" 2>&1
rc=$?
set -e
[ "$rc" -eq 2 ] || fail "a missing --campaign file gave exit $rc, expected 2" "$work/missing.log"
grep -qF -- "--campaign $work/no_such_campaign.toml: no such campaign file" "$work/missing.log" ||
  fail "the missing --campaign file is not named" "$work/missing.log"
echo "ok"
