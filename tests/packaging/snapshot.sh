#!/bin/sh
# Makes the repository that the FetchContent, Meson-wrap and Conan tests fetch from:
#   snapshot.sh <source dir> <dest dir> <version>
# <dest dir> becomes a fresh git repository with one commit, tagged v<version>, holding the
# checkout's files as they are on disk: tracked files (with uncommitted edits) and untracked
# files that .gitignore does not exclude. So the packaging tests see the same tree as every
# other test, not the last commit. (Outside a git checkout, e.g. an unpacked archive, every
# file but the build directories and .git is taken.) Nothing in <source dir> is written.
set -eu
src=$1 dest=$2 version=$3
rm -rf "$dest"
mkdir -p "$dest"
cd "$src"
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  git ls-files --cached --others --exclude-standard | while IFS= read -r f; do
    if [ -f "$f" ]; then printf '%s\n' "$f"; fi   # skips files deleted in the work tree
  done | tar -cf - -T - | tar -xf - -C "$dest"
else
  find . \( -path './build*' -o -path './.git' \) -prune -o -type f -print | tar -cf - -T - | tar -xf - -C "$dest"
fi
cd "$dest"
git="git -c user.name=dualq-test -c user.email=test@dualq.invalid -c commit.gpgsign=false -c tag.gpgsign=false -c core.hooksPath=/dev/null -c init.defaultBranch=main"
$git init -q
$git add -A
$git commit -q -m "dualq $version: snapshot of the checkout under test"
$git tag "v$version"
echo "snapshot: $(git rev-parse --short HEAD) (v$version), $(git ls-files | wc -l) files, in $dest"
