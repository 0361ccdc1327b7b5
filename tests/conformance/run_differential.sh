#!/usr/bin/env bash
# Differential run of a conformance suite: the interpreter and the cpp engine (compiled C++
# kernels) over the same files; every case must get the same outcome on both (pass, fail, skip),
# and the cpp engine must meet the suite's expected-failure list like the interpreter does.
# usage: run_differential.sh FRAGCHECK SHARED_DIR SUITE EXPECTED_LIST subset|full
#        run_differential.sh FRAGCHECK SHARED_DIR all EXPECTED_DIR subset|full
# `subset` is a fixed, deterministic choice of files (the ctest target: compiling every
# program cold takes ~0.2-0.4 s each, far too long for `make test` over all ~8800 cases);
# `full` is every file (`make differential`). Compiled objects are cached in
# $FRAGCHECK_CACHE_DIR (the caller sets it; see docs/codegen.md), so repeated runs are fast.
# Exits 77 (ctest: skipped) when the shared conformance folder is not there.
set -u
fragcheck=$1 shared=$2 suite=$3 expected=$4 mode=${5:-subset}
if [ "$suite" = all ]; then  # EXPECTED is then the folder of the lists: every suite in turn
  status=0 skipped=0
  for s in deqp_gles2 deqp_gles3 piglit; do
    echo "== $s"
    "$0" "$fragcheck" "$shared" "$s" "$expected/$s.txt" "$mode"
    rc=$?
    if [ $rc = 77 ]; then skipped=$((skipped + 1)); elif [ $rc != 0 ]; then status=1; fi
  done
  [ $status = 0 ] && [ $skipped = 3 ] && exit 77
  exit $status
fi
case $suite in
  deqp_gles2) dir=$shared/conformance/deqp/data/gles2/shaders; pattern='*.test'
              subset="conditionals loops constant_expressions fragdata misc declarations" ;;
  deqp_gles3) dir=$shared/conformance/deqp/data/gles3/shaders; pattern='*.test'
              subset="switch loops indexing conditionals large_constant_arrays fragdata" ;;
  piglit)     dir=$shared/conformance/piglit/tests; pattern='*.shader_test'; subset="" ;;
  *) echo "unknown suite $suite" >&2; exit 2 ;;
esac
if [ ! -d "$dir" ]; then
  echo "SKIP: $dir not found (the external suites live in ../shared/conformance)"
  exit 77
fi
mapfile -t all < <(find "$dir" -name "$pattern" | sort)
files=()
if [ "$mode" = full ]; then
  files=("${all[@]}")
elif [ -n "$subset" ]; then
  for name in $subset; do files+=("$dir/$name.test"); done
else
  for i in "${!all[@]}"; do (( i % 8 == 0 )) && files+=("${all[$i]}"); done  # every 8th piglit file
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
outcomes() {  # engine -> sorted "outcome name" lines
  "$fragcheck" test -v --engine "$1" --expected-failures "$expected" "${files[@]}" > "$tmp/$1.log" 2>&1
  echo $? > "$tmp/$1.rc"
  sed -nE 's/^(pass|FAIL|xfail|skip|FIXED) +([^ :]+).*/\1 \2/p' "$tmp/$1.log" | sed 's/^xfail/FAIL/' | sort > "$tmp/$1.outcomes"
}
start=$(date +%s)
outcomes interp
mid=$(date +%s)
outcomes cpp
end=$(date +%s)
echo "interp: $(tail -n 1 "$tmp/interp.log")  ($((mid - start)) s)"
echo "cpp:    $(tail -n 1 "$tmp/cpp.log")  ($((end - mid)) s, ${#files[@]} files)"
status=0
if ! diff -u "$tmp/interp.outcomes" "$tmp/cpp.outcomes" > "$tmp/diff"; then
  echo "DIFFERENT outcomes (interp -, cpp +):"
  grep -E '^[-+][a-zA-Z]' "$tmp/diff" | head -50
  grep -E '^FAIL' "$tmp/cpp.log" | head -20
  status=1
fi
if [ "$(cat "$tmp/cpp.rc")" != 0 ]; then
  echo "the cpp engine does not meet $expected:"
  grep -E '^(FAIL|FIXED)' "$tmp/cpp.log" | head -20
  status=1
fi
[ "$(wc -l < "$tmp/interp.outcomes")" -gt 0 ] || { echo "no cases ran"; status=1; }
echo "$(wc -l < "$tmp/cpp.outcomes") cases compared"
exit $status
