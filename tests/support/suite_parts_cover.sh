#!/bin/sh
# suite_parts_cover.sh <executable> <filter>: every visible test case of a suite executable
# (tripodyn_add_test_suite) is in one of its parts, whose file tags <filter> joins. A test case
# written in a header would carry the header's tag and be run by no part.
set -eu
all=$("$1" --list-test-names-only | grep -c .)
parts=$("$1" "-#" "$2" --list-test-names-only | grep -c .)
echo "$1: $all test cases, $parts in its parts"
[ "$all" = "$parts" ]
