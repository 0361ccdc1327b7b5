#!/usr/bin/env bash
# Runs the texture conformance set (docs/texture-conformance.md) and writes its results table.
# usage: run_texture_set.sh FRAGCHECK CASES_DIR RESULTS_FILE
# Exits 77 (ctest: skipped) when the Mesa engines cannot run at all and nothing else failed:
# the interpreter vs reference criterion was checked, the softpipe one could not be.
set -u
fragcheck=$1 cases=$2 results=$3
mapfile -t files < <(find "$cases" -maxdepth 1 -name '*.json' | sort)
if [ ${#files[@]} -eq 0 ]; then
  echo "no texture cases in $cases" >&2
  exit 2
fi
log=$(mktemp)
trap 'rm -f "$log"' EXIT
"$fragcheck" test --results "$results" "${files[@]}" | tee "$log"
rc=${PIPESTATUS[0]}
if [ "$rc" -eq 0 ] && grep -q '^mesa-softpipe unavailable' "$log"; then
  echo "SKIP: mesa-softpipe unavailable; only interp vs texture-reference was checked"
  exit 77
fi
exit "$rc"
