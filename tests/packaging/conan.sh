#!/bin/sh
# The Conan 2 test: `conan create` of the snapshot repository (tests/packaging/snapshot.sh),
# which packages include/ and builds and runs test_package/, fully offline.
#   conan.sh venv <python3> <venv dir> <conan version>
#       makes <venv dir> with `python3 -m venv` and pip-installs conan==<conan version> from
#       PyPI (kept between runs; remade when the pinned version changes). A pip failure fails.
#   conan.sh create <venv dir> <conan home> <snapshot dir> <c++ compiler> <version>
#       CONAN_HOME=<conan home> (made afresh in the build tree: ~/.conan2 is never touched),
#       `conan profile detect`, `conan create --no-remote`, then checks the package: one
#       package of dualq/<version>, whose id hashes nothing (no settings, options or
#       requirements), holding exactly the files of include/dualq.
set -eu
mode=$1
shift
case $mode in
  venv)
    python=$1 venv=$2 pin=$3
    # The version is asked of the Python package, not of `conan --version`, which would make
    # a ~/.conan2.
    installed() { "$venv/bin/python" -c 'import importlib.metadata as m; print(m.version("conan"))' 2>/dev/null; }
    if [ -x "$venv/bin/python" ] && [ "$(installed)" = "$pin" ]; then
      echo "conan $pin already in $venv"
      exit 0
    fi
    rm -rf "$venv"
    "$python" -m venv "$venv"
    "$venv/bin/python" -m pip install --disable-pip-version-check --quiet "conan==$pin"
    [ "$(installed)" = "$pin" ]
    echo "conan $pin installed in $venv"
    ;;
  create)
    venv=$1 home=$2 snapshot=$3 cxx=$4 version=$5
    rm -rf "$home"
    mkdir -p "$home"
    export CONAN_HOME="$home" CXX="$cxx"
    conan="$venv/bin/conan"
    "$conan" profile detect
    cd "$snapshot"
    "$conan" create . --no-remote -c tools.cmake.cmaketoolchain:generator=Ninja
    # What was packaged: one package of dualq/<version>, its id the SHA-1 of nothing.
    "$conan" list "dualq/$version:*" --format=json >"$home/list.json"
    package_id=$("$venv/bin/python" - "$home/list.json" "$version" <<'PY'
import hashlib, json, sys
listing, version = json.load(open(sys.argv[1])), sys.argv[2]
revisions = listing["Local Cache"]["dualq/" + version]["revisions"]
packages = {i: p for r in revisions.values() for i, p in r.get("packages", {}).items()}
empty = hashlib.sha1(b"").hexdigest()
ok = list(packages) == [empty] and packages[empty].get("info") == {}
print("conan: dualq/%s, package ids %s (%s)" % (version, list(packages),
      "nothing in the id" if ok else "expected only %s with info {}" % empty), file=sys.stderr)
print(empty if ok else "")
sys.exit(0 if ok else 1)
PY
)
    package=$("$conan" cache path "dualq/$version:$package_id")
    diff -r "$snapshot/include/dualq" "$package/include/dualq"
    extra=$(cd "$package" && find . -type f ! -path './include/dualq/*' ! -name conaninfo.txt ! -name conanmanifest.txt)
    if [ -n "$extra" ]; then echo "conan package holds more than include/dualq: $extra" >&2; exit 1; fi
    echo "conan: the package holds exactly include/dualq ($(cd "$package/include/dualq" && find . -type f | wc -l) files)"
    ;;
  *) echo "conan.sh: unknown mode '$mode'" >&2; exit 2 ;;
esac
