#!/usr/bin/env bash
# Lists every function of the project's own sources and headers longer than a threshold (default 60 lines,
# whitespace and comments included), as clang-tidy's readability-function-size counts them,
# then the count. Configures a build folder of its own (default build-tidy; configured, not
# built) without precompiled headers: clang cannot read GCC's, and a unit it cannot parse
# reports no function at all. Any unit clang-tidy cannot read fails the script (exit 2), with
# the unit and clang's first errors, so a silent miss cannot pass for a short function.
# Takes a few minutes on 2 cores.
#   scripts/function_lengths.sh [BUILD_DIR] [THRESHOLD]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build-tidy}"
threshold="${2:-60}"
command -v clang-tidy >/dev/null || { echo "function_lengths: clang-tidy not installed (apt-get install clang-tidy)" >&2; exit 2; }
mkdir -p "$build"
cmake -S "$root" -B "$build" -DGRANUDAMP_PCH=OFF -DCMAKE_EXPORT_COMPILE_COMMANDS=ON > "$build/configure.log" 2>&1 ||
  { echo "function_lengths: configuring $build failed (see $build/configure.log)" >&2; exit 2; }
# The one generated header the sources include (a digest of them, cmake/code_version.cmake).
cmake --build "$build" --target granudamp_code_version >> "$build/configure.log" 2>&1 ||
  { echo "function_lengths: generating code_version.hpp failed (see $build/configure.log)" >&2; exit 2; }
config="{CheckOptions: [{key: readability-function-size.LineThreshold, value: $threshold}]}"
reports="$(mktemp -d)"
trap 'rm -rf "$reports"' EXIT
# The project's translation units (not CMake's or generated ones), each once.
python3 -c '
import json, sys
seen = set()
for entry in json.load(open(sys.argv[1])):
    f = entry["file"]
    if f.startswith(sys.argv[2] + "/") and "/build" not in f[len(sys.argv[2]):] and f not in seen:
        seen.add(f)
        print(f)
' "$build/compile_commands.json" "$root" > "$reports/units"
[ -s "$reports/units" ] || { echo "function_lengths: no units in $build/compile_commands.json" >&2; exit 2; }
# One report a unit: its warnings and, last, its exit status.
export build config reports root
xargs -P "$(nproc)" -I {} sh -c '
  out="$reports/$(echo "$1" | tr / _).txt"
  clang-tidy -p "$build" --quiet -checks="-*,readability-function-size" -config="$config" \
    -header-filter="^$root/(app|bench|engine|loader|python|render|report|study|tests)/" "$1" > "$out" 2>&1
  echo "exit $?" >> "$out"' _ {} < "$reports/units"
failed=0
while read -r unit; do
  out="$reports/$(echo "$unit" | tr / _).txt"
  if ! tail -n 1 "$out" | grep -qx 'exit 0' || grep -q ' error: ' "$out"; then
    echo "function_lengths: clang-tidy could not read ${unit#"$root"/}:" >&2
    grep ' error: ' "$out" | head -n 3 >&2 || tail -n 3 "$out" >&2
    failed=1
  fi
done < "$reports/units"
[ "$failed" -eq 0 ] || exit 2
cat "$reports"/*.txt |
  awk -v root="$root/" '
    /warning: function .* exceeds recommended size/ { split($0, a, ": "); where = a[1]; sub(root, "", where)
                                                     match($0, /function '\''[^'\'']*'\''/); name = substr($0, RSTART + 10, RLENGTH - 11) }
    /note: [0-9]+ lines including whitespace/ { split($0, b, "note: "); split(b[2], c, " "); print c[1] "\t" where "\t" name }' |
  sort -u | sort -k1,1nr |
  awk -v t="$threshold" '{ print } END { print NR " functions over " t " lines" }'
