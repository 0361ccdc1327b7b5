#!/usr/bin/env bash
# Runs one external conformance suite against its expected-failure list.
# usage: run_suite.sh FRAGCHECK SHARED_DIR SUITE EXPECTED_LIST
# Exits 77 (ctest: skipped) when the shared conformance folder is not there.
set -u
fragcheck=$1 shared=$2 suite=$3 expected=$4
case $suite in
  deqp_gles2) dir=$shared/conformance/deqp/data/gles2/shaders; pattern='*.test' ;;
  deqp_gles3) dir=$shared/conformance/deqp/data/gles3/shaders; pattern='*.test' ;;
  piglit)     dir=$shared/conformance/piglit/tests; pattern='*.shader_test' ;;
  *) echo "unknown suite $suite" >&2; exit 2 ;;
esac
if [ ! -d "$dir" ]; then
  echo "SKIP: $dir not found (the external suites live in ../shared/conformance)"
  exit 77
fi
mapfile -t files < <(find "$dir" -name "$pattern" | sort)
exec "$fragcheck" test --expected-failures "$expected" "${files[@]}"
