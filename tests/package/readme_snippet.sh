#!/usr/bin/env bash
# readme_snippet.sh README NAME: prints the fenced code block that follows
# the line `<!-- snippet: NAME -->` in README, so that tests run the README's
# snippets exactly as written.
set -euo pipefail
awk -v want="<!-- snippet: $2 -->" '
  $0 == want { armed = 1; next }
  armed && /^```/ { if (inside) exit; inside = 1; next }
  inside { print; found = 1 }
  END { if (!found) { print "no snippet " want > "/dev/stderr"; exit 1 } }' "$1"
