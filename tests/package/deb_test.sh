#!/usr/bin/env bash
# CPack's .deb of the built tree: package argus at the project's version, Depends derived
# from the Debian libraries the executables link, everything under /usr. Unpacked into a
# scratch root with dpkg-deb -x (no root, no dpkg database), argus-sim runs from there.
# Usage: deb_test.sh BUILD_DIR WORK VERSION LIBDIR WITH_DDS(ON|OFF)
set -euo pipefail
build=$1 work=$(realpath -m "$2") version=$3 libdir=$4 with_dds=$5
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$work"
mkdir -p "$work"

# -B keeps CPack's staging tree and the .deb out of the build dir's top level.
(cd "$build" && cpack -G DEB -B "$work/out") > "$work/cpack.log" 2>&1 || fail "cpack failed: $(tail -20 "$work/cpack.log")"
debs=("$work"/out/argus_"$version"_*.deb)
[[ -f ${debs[0]} ]] || fail "no argus_${version}_*.deb in $work/out: $(ls "$work/out")"
deb=${debs[0]}

[[ $(dpkg-deb -f "$deb" Package) == argus ]] || fail "package name $(dpkg-deb -f "$deb" Package)"
[[ $(dpkg-deb -f "$deb" Version) == "$version" ]] || fail "version $(dpkg-deb -f "$deb" Version)"
depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
wanted=(libc6 libstdc++6 libyaml-cpp0.7 libopencv-core)
[[ $with_dds == ON ]] && wanted+=(libfastrtps libfastcdr)
for lib in "${wanted[@]}"; do
  grep -q "$lib" <<< "$depends" || fail "Depends lacks $lib: $depends"
done

dpkg-deb -c "$deb" | awk '{print $NF}' > "$work/files.txt"
listed=(./usr/bin/argus-sim ./usr/bin/argus-report "./usr/$libdir/libargus_core.a"
        "./usr/$libdir/cmake/Argus/ArgusConfig.cmake" "./usr/$libdir/cmake/Argus/ArgusConfigVersion.cmake"
        ./usr/share/argus/scenarios/naish2001-straight.yaml ./usr/share/argus/report/charts.py)
[[ $with_dds == ON ]] && listed+=(./usr/bin/argus-launch ./usr/bin/argus-world ./usr/bin/argus-sensor)
for file in "${listed[@]}"; do
  grep -qx -- "$file" "$work/files.txt" || fail "the .deb lacks $file"
done
! grep -v '^\./usr/' "$work/files.txt" | grep -qv '^\./$' || fail "files outside /usr: $(grep -v '^\./usr/' "$work/files.txt")"

dpkg-deb -x "$deb" "$work/root"
# The libraries are static: nothing of Argus's own to put on LD_LIBRARY_PATH.
line=$("$work/root/usr/bin/argus-sim" --version) || fail "argus-sim --version failed"
echo "$line"
grep -qx "argus $version (commit .*)" <<< "$line" || fail "argus-sim --version printed: $line"
"$work/root/usr/bin/argus-sim" --scenario "$work/root/usr/share/argus/scenarios/naish2001-straight.yaml" \
  --system fast --out "$work/sim" > /dev/null 2>&1 || fail "argus-sim from the unpacked root failed"
[[ -s $work/sim/fast/summary.json ]] || fail "no summary.json from the unpacked argus-sim"
echo "$(basename "$deb"): $(wc -l < "$work/files.txt") entries, $(du -h "$deb" | cut -f1)"
rm -rf "$work/out/_CPack_Packages" "$work/root"  # two copies of the whole install, kept only on failure
