#!/bin/sh
# The pkg-config consumer: compiles tests/consumer/main.cpp with nothing but
# $(pkg-config --cflags dualq) from an installed prefix, runs it, and checks what pkg-config says.
#   build.sh <install prefix> <out dir> <c++ compiler> <version>
set -eu
prefix=$1 out=$2 cxx=$3 version=$4
here=$(cd "$(dirname "$0")" && pwd)
# Only this prefix is searched, not the system's pkg-config directories.
export PKG_CONFIG_LIBDIR="$prefix/share/pkgconfig"
unset PKG_CONFIG_PATH
pkg-config --print-errors --exists "dualq = $version"
echo "pkg-config: dualq $(pkg-config --modversion dualq), cflags: $(pkg-config --cflags dualq)"
# The headers come from the prefix, not from the source tree.
includedir=$(pkg-config --variable=includedir dualq)
if [ "$(cd "$includedir" && pwd -P)" != "$(cd "$prefix/include" && pwd -P)" ]; then
  echo "dualq.pc points to $includedir, not to $prefix/include" >&2
  exit 1
fi
rm -rf "$out"
mkdir -p "$out"
# shellcheck disable=SC2046
"$cxx" -std=c++17 -Wall -Wextra -Wpedantic -Werror $(pkg-config --cflags dualq) \
  "$here/../main.cpp" -o "$out/consumer"
"$out/consumer"
