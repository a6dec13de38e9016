#!/usr/bin/env bash
# A compiler and linker launcher (CMAKE_CXX_COMPILER_LAUNCHER,
# CMAKE_CXX_LINKER_LAUNCHER) that runs the command once one of
# $TRIPODYN_JOB_SLOTS slots is free, the slots being lock files in
# $TRIPODYN_JOB_SLOTS_DIR shared by every build that uses it. CI runs the
# Release and the sanitized build at once, each ninja with -j $(nproc):
# without the slots that is twice as many compilers as cores, and a compile
# of the gait's library then takes 97 s of CPU instead of 74 (g++ processes
# of a few GB evict each other's caches). Without $TRIPODYN_JOB_SLOTS_DIR it
# runs the command at once.
#   TRIPODYN_JOB_SLOTS_DIR=<dir> TRIPODYN_JOB_SLOTS=2 scripts/job-slots.sh <command...>
set -uo pipefail
dir=${TRIPODYN_JOB_SLOTS_DIR:-}
[ -n "$dir" ] || exec "$@"
slots=${TRIPODYN_JOB_SLOTS:-$(nproc)}
while :; do
  for ((i = 0; i < slots; i++)); do
    exec {lock}>>"$dir/slot$i"
    if flock -n "$lock"; then
      "$@"  # the lock is held until this process exits
      exit
    fi
    exec {lock}>&-
  done
  sleep 0.1
done
