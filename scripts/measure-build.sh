#!/usr/bin/env bash
# Times CI's phases (.ci/run without the package installation) on a fresh
# clone of a commit, with ccache off: CPU seconds (user + sys of every
# process, which holds on a machine shared with other work) and wall seconds
# per phase, and the CPU seconds of every compile and link
# (scripts/cpu-time-launcher.sh). docs/build-time.md says how to read it.
#   scripts/measure-build.sh [commit] [work-dir]   # default HEAD, a new temp dir
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
commit=${1:-HEAD}
work=${2:-$(mktemp -d "${TMPDIR:-/tmp}/tripodyn-build-time-XXXXXX")}
mkdir -p "$work"
export CCACHE_DISABLE=1
export CPU_TIME_LOG=$work/compile-times.txt
# every CMake configure below (sanitizer build, package test) uses the
# launchers: .ci/run's job slots (scripts/job-slots.pl), then the timer
export CMAKE_CXX_COMPILER_LAUNCHER="$src/scripts/job-slots.pl;$src/scripts/cpu-time-launcher.sh"
export CMAKE_CXX_LINKER_LAUNCHER="$src/scripts/job-slots.pl;$src/scripts/cpu-time-launcher.sh"
: > "$CPU_TIME_LOG"
git clone --quiet --no-checkout "$src" "$work/repo"
git -C "$work/repo" checkout --quiet "$(git -C "$src" rev-parse "$commit")"
cd "$work/repo"
phases=$work/phases.txt
: > "$phases"
phase() {  # phase <name> <command...>: run it, record CPU and wall seconds
  local name=$1; shift
  echo "== $name: $*"
  /usr/bin/time -o "$work/phase.tmp" -f "%U %S %e" "$@"
  awk -v n="$name" '{printf "%-12s %8.1f %8.1f\n", n, $1 + $2, $3}' "$work/phase.tmp" | tee -a "$phases"
}
# the phases of .ci/run, in its order
phase configure cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
phase generator cmake --build build --target tripodyn-gen
phase check ./build/generator/tripodyn-gen --quiet --check generated/ models/*.yaml
# the Release build and its tests beside the sanitized build (scripts/ci-build-and-test.sh)
phase build+test ./scripts/ci-build-and-test.sh
awk '{printf "  of which sanitize (beside it): %.1f s of CPU, %.1f s wall\n", $1 + $2, $3}' build/sanitize.time
echo
echo "commit $(git rev-parse --short HEAD), $(nproc) CPUs: $(lscpu | sed -n 's/^Model name: *//p')"
echo "phase        CPU s   wall s"
cat "$phases"
awk '{c += $2; w += $3} END {printf "%-12s %8.1f %8.1f\n", "total", c, w}' "$phases"
echo "targets compiled or linked: $(wc -l < "$CPU_TIME_LOG"); the 15 costliest (CPU s):"
awk '{printf "%7.1f %s\n", $1 + $2, $4}' "$CPU_TIME_LOG" | sort -rn | head -15
echo "(all in $CPU_TIME_LOG; the build trees in $work/repo)"
