#!/bin/sh
# Builds and runs the Meson consumer (tests/consumer/meson) against dualq in one of two ways:
#   build.sh subproject <snapshot repo> <out dir> <c++ compiler> <version>
#       subprojects/dualq.wrap clones tag v<version> of the snapshot repository (made by
#       tests/packaging/snapshot.sh from the checkout), --wrap-mode=forcefallback;
#   build.sh pkg-config <install prefix> <out dir> <c++ compiler> <version>
#       dependency('dualq') through <prefix>/share/pkgconfig/dualq.pc only, --wrap-mode=nofallback.
# The consumer is configured from scratch in <out dir> and its program run.
set -eu
mode=$1 from=$2 out=$3 cxx=$4 version=$5
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$out"
mkdir -p "$out/src"
cp "$here/meson.build" "$here/meson_options.txt" "$here/../main.cpp" "$out/src/"
case $mode in
  subproject)
    mkdir -p "$out/src/subprojects"
    cat >"$out/src/subprojects/dualq.wrap" <<WRAP
[wrap-git]
url = file://$from
revision = v$version
depth = 1

[provide]
dependency_names = dualq
WRAP
    set -- --wrap-mode=forcefallback -Dexpected_type=internal
    # No installed dualq can be picked instead of the subproject.
    export PKG_CONFIG_LIBDIR="$out/no-pkgconfig"
    ;;
  pkg-config)
    set -- --wrap-mode=nofallback -Dexpected_type=pkgconfig
    # Only this prefix is searched, not the system's pkg-config directories.
    export PKG_CONFIG_LIBDIR="$from/share/pkgconfig"
    ;;
  *) echo "build.sh: unknown mode '$mode'" >&2; exit 2 ;;
esac
unset PKG_CONFIG_PATH
CXX=$cxx meson setup "$out/build" "$out/src" "$@" -Dexpected_version="$version"
meson compile -C "$out/build"
"$out/build/consumer"
