#!/usr/bin/env bash
# A compiler launcher (CMAKE_CXX_COMPILER_LAUNCHER) that runs the command and
# appends "<user+sys s> <wall s> <output>" to $CPU_TIME_LOG: the CPU seconds
# of every compile and link, which wall times (.ninja_log) on a shared
# machine do not give. scripts/measure-build.sh uses it.
out=?
prev=
for a in "$@"; do
  [ "$prev" = -o ] && out=$a
  prev=$a
done
exec /usr/bin/time -a -o "${CPU_TIME_LOG:-/dev/null}" -f "%U %S %e $out" "$@"
