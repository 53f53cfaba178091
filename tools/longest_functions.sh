#!/usr/bin/env bash
# tools/longest_functions.sh [N] [PATH...]: the N (default 15) longest named functions of the
# tracked C++ (or of the PATHs given), longest first: lines from the signature to the closing
# brace, FILE:LINE and the qualified name. Lambdas count in the function that holds them.
# Contest scene headers (scenes/, bad_scenes/, good_scenes/) are data, not code.
# Needs universal-ctags (Debian's universal-ctags). Changes nothing.
set -euo pipefail
cd "$(dirname "$0")/.."
count="${1:-15}"
shift || true
if ! ctags --version 2>/dev/null | grep -q 'Universal Ctags'; then
  echo "longest_functions: universal-ctags is missing (apt-get install universal-ctags)" >&2
  exit 2
fi
git ls-files -- "${@:-*.cpp}" "${@:-*.h}" | grep -E '\.(cpp|h)$' |
  grep -Ev '(^|/)(scenes|bad_scenes|good_scenes)/' |
  ctags -L - -x --languages=C++ --kinds-C++=f --fields=+ne \
        --_xformat='%{end}	%n	%F	%{scope}	%N' -o - |
  awk -F'\t' '$5 !~ /^__anon/ && $1 != "" {
                name = ($4 == "" || $4 == "-") ? $5 : $4 "::" $5
                gsub(/__anon[0-9a-f]+::/, "", name)
                printf "%5d  %s:%s  %s\n", $1 - $2 + 1, $3, $2, name }' |
  sort -k1,1nr -k2,2 | head -n "$count"
