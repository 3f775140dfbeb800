#!/bin/sh
# Fails (printing file:line and the offending text) when README.md or a page under docs/ refers
# to something outside the repository: a contract or design file that a clone does not have,
# or an absolute path of one machine. The docs must carry every formula, default and rule they
# rely on. The patterns are assembled here so that this script does not match itself.
root=${1:-.}
s="SP""EC"
d="DES""IGN"
outside="(\\b(${s}|${d})\\b|\\b(${s}|${d})\\.md|pap""er\\.md|\\.\\./sha""red|/sha""red/)"
machine="(^|[^A-Za-z0-9_.~-])/(wo""rk|ho""me|Users|ro""ot|mnt|scratch)/"
status=0
for f in "$root/README.md" $(find "$root/docs" -name '*.md' | sort); do
  rel=${f#"$root"/}
  hits=$(grep -nE "$outside|$machine" "$f")
  [ -z "$hits" ] && continue
  echo "$hits" | while IFS= read -r line; do
    echo "$rel:${line%%:*}: refers to a file outside the repository or to a machine path" \
      "(the docs must stand alone): ${line#*:}"
  done
  status=1
done
[ $status -eq 0 ] && echo "README.md and docs/ refer to nothing outside the repository"
exit $status
