#!/bin/sh
# Fails (printing file:line and the offending text) when the repository refers to something
# outside itself: a contract, design, style or dependency file that a clone does not have (by
# its name or by one of its sections), or an absolute path of one machine. The docs must carry
# every formula, default and rule they rely on, and the sources cite those docs.
#
#   lint_docs.sh ROOT             README.md and every page under docs/
#   lint_docs.sh --sources ROOT   the source tree: core/ models/ planners/ hardware/ scenarios/
#                                 tools/ tests/ bench/ python/ cmake/ .ci/ and the files at the
#                                 top level (build folders and the .git entry are not read)
#
# The patterns are assembled here so that this script does not match itself.
scope=docs
if [ "$1" = "--sources" ]; then
  scope=sources
  shift
fi
root=${1:-.}
s="SP""EC"
d="DES""IGN"
st="STY""LE"
dep="DEPEN""DENCIES"
outside="(\\b(${s}|${d}|${st}|${dep})\\b|pap""er\\.md|\\.\\./sha""red|/sha""red/)"
machine="(^|[^A-Za-z0-9_.~-])/(wo""rk|ho""me|Users|ro""ot|mnt|scratch)/"

# The files of the scope, one per line.
files() {
  if [ "$scope" = docs ]; then
    echo "$root/README.md"
    find "$root/docs" -name '*.md' | sort
    return
  fi
  for dir in core models planners hardware scenarios tools tests bench python cmake .ci; do
    [ -d "$root/$dir" ] && find "$root/$dir" -type f ! -path '*/__pycache__/*' | sort
  done
  find "$root" -mindepth 1 -maxdepth 1 -type f ! -name .git | sort
}

# One grep over every file (-H: the name even for one file, -I: binary files are skipped).
hits=$(files | tr '\n' '\0' | xargs -0 -r grep -nIHE "$outside|$machine" -- |
  while IFS= read -r hit; do
    file=${hit%%:*}
    rest=${hit#*:}
    echo "${file#"$root"/}:${rest%%:*}: refers to a file outside the repository or to a machine" \
      "path (the $scope must stand alone): ${rest#*:}"
  done)
if [ -n "$hits" ]; then
  echo "$hits"
  exit 1
fi
if [ "$scope" = docs ]; then
  echo "README.md and docs/ refer to nothing outside the repository"
else
  echo "the source tree refers to nothing outside the repository"
fi
