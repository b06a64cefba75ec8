#!/bin/sh
# `meson setup` + `meson install` of dualq itself into a prefix in the build tree:
#   meson_install.sh <meson> <source dir> <meson build dir> <install prefix>
# Meson has no glob, so include/meson.build lists the headers by hand; this checks that the
# installed headers are exactly the files under include/dualq, byte for byte (diff -r also
# reports a file missing on either side), so the list cannot drift.
set -eu
meson=$1 src=$2 build=$3 prefix=$4
rm -rf "$build" "$prefix"
"$meson" setup "$build" "$src" --prefix="$prefix" >/dev/null
"$meson" install -C "$build" --quiet
if ! diff -r "$src/include/dualq" "$prefix/include/dualq"; then
  echo "meson install differs from include/dualq: list every file of include/dualq (\"Only in" >&2
  echo "$src/include/dualq...\" above) in include/meson.build, and no other" >&2
  exit 1
fi
echo "meson install: $(cd "$prefix/include/dualq" && find . -type f | wc -l) files, equal to include/dualq"
