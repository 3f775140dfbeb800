#!/bin/sh
# Fails (and prints the offending lines) when a source file uses randomness that is global,
# implementation-defined or seeded from the clock. The pattern list is assembled here so that
# this script does not match itself.
root=${1:-.}
r="ra""nd"
pattern="(\\b(s)?${r}\\(|${r}om_device|std::normal_distribution|std::uniform_(int|real)_distribution|std::mt19937|default_${r}om_engine|time\\(NULL\\)|time\\(nullptr\\)|system_clock::now\\(\\)\\.time_since_epoch)"
hits=$(grep -rnE "$pattern" --include='*.cpp' --include='*.hpp' --include='*.h' --include='*.cc' \
  "$root/core" "$root/models" "$root/planners" "$root/hardware" "$root/scenarios" "$root/tools" \
  "$root/tests" "$root/bench" 2>/dev/null)
if [ -n "$hits" ]; then
  echo "forbidden randomness:"
  echo "$hits"
  exit 1
fi
echo "no global randomness found"
