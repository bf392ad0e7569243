#!/usr/bin/env bash
# Lists every function of the project's own sources longer than a threshold (default 80 lines,
# whitespace and comments included), as clang-tidy's readability-function-size counts them,
# then the count. Needs a build folder configured with CMAKE_EXPORT_COMPILE_COMMANDS=ON
# (scripts/build.sh does). Takes a few minutes on 2 cores.
#   scripts/function_lengths.sh [BUILD_DIR] [THRESHOLD]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
threshold="${2:-80}"
[ -f "$build/compile_commands.json" ] || {
  echo "function_lengths: $build/compile_commands.json missing (configure with -DCMAKE_EXPORT_COMPILE_COMMANDS=ON)" >&2
  exit 2
}
command -v clang-tidy >/dev/null || { echo "function_lengths: clang-tidy not installed (apt-get install clang-tidy)" >&2; exit 2; }
# The sources of that build (it may be another clone's).
root="$(sed -n 's/^CMAKE_HOME_DIRECTORY:INTERNAL=//p' "$build/CMakeCache.txt")"
config="{CheckOptions: [{key: readability-function-size.LineThreshold, value: $threshold}]}"
# The project's translation units (not CMake's or generated ones), each once.
python3 -c '
import json, sys
seen = set()
for entry in json.load(open(sys.argv[1])):
    f = entry["file"]
    if f.startswith(sys.argv[2] + "/") and "/build" not in f[len(sys.argv[2]):] and f not in seen:
        seen.add(f)
        print(f)
' "$build/compile_commands.json" "$root" |
  xargs -P "$(nproc)" -n 1 clang-tidy -p "$build" --quiet -checks='-*,readability-function-size' \
    -config="$config" 2>/dev/null |
  awk -v root="$root/" '
    /warning: function .* exceeds recommended size/ { split($0, a, ": "); where = a[1]; sub(root, "", where)
                                                     match($0, /function '\''[^'\'']*'\''/); name = substr($0, RSTART + 9, RLENGTH - 10) }
    /note: [0-9]+ lines including whitespace/ { split($0, b, "note: "); split(b[2], c, " "); print c[1] "\t" where "\t" name }' |
  sort -u | sort -k1,1nr |
  awk -v t="$threshold" '{ print } END { print NR " functions over " t " lines" }'
