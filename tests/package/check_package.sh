#!/usr/bin/env bash
# Builds the Debian package from a built tree, unpacks it into a scratch root and uses it from
# there as a user would, with nothing of the build tree on any path:
#   - the package's Depends name the libraries the binaries load (dpkg-shlibdeps);
#   - `fragcheck --version` runs and finds the Mesa worker and the kernel headers inside the
#     unpacked tree (not the build or source tree);
#   - the unpacked fragcheck renders a scene on the cpp engine (host compiler + installed headers);
#   - a CMake project finds the package, emits a header from a shader and runs it.
# usage: check_package.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1 src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

(cd "$build" && cpack -G DEB -B "$work/out" > "$work/cpack.log" 2>&1) || { cat "$work/cpack.log"; fail "cpack"; }
deb=$(ls "$work"/out/*.deb)
echo "package: $(basename "$deb") ($(du -k "$deb" | cut -f1) KiB)"
depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
for lib in libosmesa6 libopenimageio2.4 libstdc++6 libc6; do
  [[ "$depends" == *"$lib"* ]] || fail "Depends lacks $lib"
done
root=$work/root
dpkg-deb -x "$deb" "$root"
for f in usr/bin/fragcheck usr/libexec/fragcheck/fragcheck-mesa-worker \
         usr/share/fragcheck/include/codegen/runtime/fragcheck_lanes.h usr/share/fragcheck/include/ir/semantics.h usr/share/fragcheck/include/ir/ops.def \
         usr/share/fragcheck/include/interp/stage_kernel.h usr/lib/cmake/fragcheck/fragcheckConfig.cmake \
         usr/share/doc/fragcheck/README.md; do
  [ -e "$root/$f" ] || fail "the package has no $f"
done

# A clean environment: no FRAGCHECK_* variables pointing back into the build tree.
run() { env -i PATH=/usr/bin:/bin HOME="$work" FRAGCHECK_CACHE_DIR="$work/cache" "$@"; }
version=$(run "$root/usr/bin/fragcheck" --version) || fail "fragcheck --version exited $?"
echo "$version"
grep -q "^fragcheck [0-9]" <<< "$version" || fail "no fragcheck version"
grep -q "^glslang [0-9]" <<< "$version" || fail "no glslang version"
grep -q "^Mesa [0-9].*worker $root/usr/libexec/fragcheck/fragcheck-mesa-worker" <<< "$version" \
  || fail "the Mesa worker was not found in the unpacked tree"
grep -q "runtime headers $root/usr/share/fragcheck/include" <<< "$version" \
  || fail "the kernel headers were not found in the unpacked tree"

run "$root/usr/bin/fragcheck" render "$src/examples/phong/scene.json" -o "$work/phong.png" --engine cpp \
  > "$work/render.log" 2>&1 || { cat "$work/render.log"; fail "render --engine cpp from the package"; }
[ -s "$work/phong.png" ] || fail "render wrote no image"
echo "render --engine cpp from the package: $(head -n 1 "$work/render.log" | cut -c1-60)..."

run cmake -S "$src/tests/package/consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$root/usr" \
  -DSHADER="$src/examples/unit-test/lighting.glsl" > "$work/consumer.log" 2>&1 \
  && run cmake --build "$work/consumer" >> "$work/consumer.log" 2>&1 \
  || { cat "$work/consumer.log"; fail "a CMake project could not use the package"; }
run "$work/consumer/consumer" || fail "the consumer's emitted header computed a wrong value"
echo "package OK"
