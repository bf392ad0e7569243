#!/usr/bin/env bash
# Checks that the layers include one way (docs/architecture.md): a source of a layer includes
# only the project headers of its own layer and of the layers below it.
#   engine <- loader <- study <- report <- app,   loader <- render <- app
# bench/, tests/ and python/ may include anything. A header is found by its name in the
# layers' folders (each library's folder is on its users' include path); a name found in none
# (a system or generated header) is not a project header here. Prints each include that goes
# up, as "file: includes layer/header (file's layer sees ...)", and exits 1 if there is any.
#   scripts/layers.sh
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"

layers="engine loader study report render app"
below() {  # the layers a source of layer $1 may include, itself among them
  case "$1" in
    engine) echo "engine" ;;
    loader) echo "engine loader" ;;
    study) echo "engine loader study" ;;
    report) echo "engine loader study report" ;;
    render) echo "engine loader render" ;;
    app) echo "$layers" ;;
  esac
}

# A header in a layer's subfolder (engine/statistics/, report/findings/) is included by its
# name alone (the subfolder on the include path) or by its path in the layer.
declare -A layerOf
register() {  # name layer
  if [ -n "${layerOf[$1]:-}" ] && [ "${layerOf[$1]}" != "$2" ]; then
    echo "layers: $1 is a header of both ${layerOf[$1]} and $2" >&2
    exit 2
  fi
  layerOf[$1]="$2"
}
for layer in $layers; do
  while IFS= read -r header; do
    register "${header#"$layer"/}" "$layer"
    register "$(basename "$header")" "$layer"
  done < <(find "$layer" -name '*.hpp' | sort)
done

# Generated into study's build folder (study/CMakeLists.txt).
layerOf[code_version.hpp]=study

violations=0
for layer in $layers; do
  allowed=" $(below "$layer") "
  while IFS= read -r source; do
    while IFS= read -r name; do
      owner="${layerOf[$name]:-}"
      [ -n "$owner" ] || continue
      if [[ "$allowed" != *" $owner "* ]]; then
        echo "$source: includes $owner/$name ($layer sees$(echo "$allowed" | sed 's/ $//'))"
        violations=$((violations + 1))
      fi
    done < <(sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' "$source")
  done < <(find "$layer" -name '*.cpp' -o -name '*.hpp' | sort)
done
if [ "$violations" -gt 0 ]; then
  echo "layers: $violations includes go up a layer" >&2
  exit 1
fi
echo "layers: every include goes down or stays in its layer"
