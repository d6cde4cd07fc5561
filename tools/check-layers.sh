#!/usr/bin/env bash
# The module layering, checked on the sources: no module includes a module above it.
#
#   tools/check-layers.sh [repository root]     (CTest: layers.includes, label cpu)
#   tools/check-layers.sh --self-test           (CTest: layers.self_test: it does find them)
#
# A module is a folder under src/ (src/core, src/io, ...), or sort/ and sort/gl, or
# src/raycast/gl. For every
# `#include "X/..."` in a module's files, X's module must be the module itself or one in a
# lower layer (peers in one layer include none of each other). GL-free modules include no
# GL module and no GL headers, whatever their layer; core includes no parser or file
# library either. Exits 1 listing every violation as file:line: the include and the rule.
# The order lives here, in LAYERS; a new module must be added to it.
set -euo pipefail

if [[ ${1:-} == --self-test ]]; then
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  mkdir -p "$tmp/src/core" "$tmp/src/io" "$tmp/sort"
  printf '#include "io/MeshReader.h"\n' >"$tmp/src/core/Up.h"
  printf '#include <vector>\n#include "gl/GL.h"\n' >"$tmp/sort/UsesGl.cpp"
  printf '#include "core/TetMesh.h"\n' >"$tmp/src/io/Down.h"
  if out=$(bash "$0" "$tmp" 2>&1); then
    echo "check-layers self-test: no violation found in a tree with two"
    exit 1
  fi
  if grep -q 'src/core/Up.h:1: includes "io/MeshReader.h": core (layer 1) must not include io (layer 2)' <<<"$out" &&
    grep -q 'sort/UsesGl.cpp:2: includes "gl/GL.h": sort is GL-free' <<<"$out" &&
    ! grep -q 'Down.h' <<<"$out"; then
    echo "check-layers self-test: both violations found, nothing else"
    exit 0
  fi
  echo "check-layers self-test: unexpected report:"
  echo "$out"
  exit 1
fi

root="${1:-$(cd "$(dirname "$0")/.." && pwd)}"

# Lowest first: mesh model -> files, GL and the GL-free culling and integration math ->
# sorters and bricks (the k-d partition of a mesh) -> renderer interface -> the renderers' shared stages and the options ->
# renderers -> playback -> front ends.
LAYERS=(
  "core"
  "io gl image culling integration"
  "sort bricks"
  "sort/gl"
  "render"
  "stages scene"
  "reference hapt"
  "raycast"
  "raycast/gl"
  "renderers"
  "play mpi"
  "bench viewer"
  "cli python"
)
# Files whose module is not their folder's ("path module" per line): the raycast renderer
# ties the GL-free CPU walk to its GL compute backend (raycast/gl).
FILE_MODULES=("src/raycast/RaycastRenderer.cpp raycast/gl")
GL_MODULES="gl sort/gl raycast/gl"
GL_FREE="core io image culling integration sort bricks render scene reference raycast play bench"
GL_HEADERS='<(GL|EGL|GLES[0-9]*|GLFW|KHR)/|<(GL/)?osmesa\.h>'
CORE_FORBIDDEN='<(nlohmann|vtk|CLI|OpenEXR|png|imgui)[/.]|"ptvr_(presets|shaders)\.h"'

declare -A rank=()
for i in "${!LAYERS[@]}"; do
  for m in ${LAYERS[$i]}; do rank[$m]=$i; done
done
declare -A fileModule=()
for entry in "${FILE_MODULES[@]}"; do fileModule[${entry% *}]=${entry#* }; done
contains() { [[ " $1 " == *" $2 "* ]]; }

# The module of a file (path relative to the root), or "" outside the modules.
moduleOfFile() {
  local f=$1
  if [[ -n ${fileModule[$f]:-} ]]; then echo "${fileModule[$f]}"; return; fi
  case $f in
    sort/gl/*) echo sort/gl ;;
    sort/*) echo sort ;;
    src/raycast/gl/*) echo raycast/gl ;;
    src/*/*) f=${f#src/}; echo "${f%%/*}" ;;
    *) echo "" ;;
  esac
}

# The module an include path names ("sort/gl/BitonicSorter.h" -> sort/gl), or "".
moduleOfInclude() {
  local inc=$1 top=${1%%/*}
  [[ $inc == */* ]] || { echo ""; return; }
  if [[ $inc == sort/gl/* ]]; then echo sort/gl; return; fi
  if [[ $inc == raycast/gl/* ]]; then echo raycast/gl; return; fi
  if [[ -n ${rank[$top]:-} ]]; then echo "$top"; else echo ""; fi
}

violations=0
report() {
  echo "$1"
  violations=$((violations + 1))
}

cd "$root"
for dir in src/*/; do
  m=${dir#src/}; m=${m%/}
  [[ -n ${rank[$m]:-} ]] || report "src/$m: a module that is not in LAYERS (tools/check-layers.sh): declare its layer"
done

while IFS= read -r f; do
  mod=$(moduleOfFile "$f")
  [[ -n $mod ]] || continue
  while IFS=: read -r line text; do
    if [[ $text =~ ^[[:space:]]*#[[:space:]]*include[[:space:]]*\"([^\"]+)\" ]]; then
      inc=${BASH_REMATCH[1]}
      dep=$(moduleOfInclude "$inc")
      if [[ -n $dep && $dep != "$mod" ]]; then
        if (( ${rank[$dep]} >= ${rank[$mod]} )); then
          report "$f:$line: includes \"$inc\": $mod (layer $((rank[$mod] + 1))) must not include $dep (layer $((rank[$dep] + 1)))"
        elif contains "$GL_FREE" "$mod" && contains "$GL_MODULES" "$dep"; then
          report "$f:$line: includes \"$inc\": $mod is GL-free and must not include $dep"
        fi
      fi
    fi
    if contains "$GL_FREE" "$mod" && [[ $text =~ ^[[:space:]]*#[[:space:]]*include[[:space:]]*($GL_HEADERS) ]]; then
      report "$f:$line: $mod is GL-free and must not include a GL header: ${text#*include}"
    fi
    if [[ $mod == core && $text =~ ^[[:space:]]*#[[:space:]]*include[[:space:]]*($CORE_FORBIDDEN) ]]; then
      report "$f:$line: core includes no file, option or GL library (parsers live in io and scene):${text#*include}"
    fi
  done < <(grep -n '^[[:space:]]*#[[:space:]]*include' "$f" || true)
done < <(find src sort -type f \( -name '*.h' -o -name '*.cpp' -o -name '*.inl' \) | sort)

if (( violations > 0 )); then
  echo "check-layers: $violations violation(s) of the layering (order: tools/check-layers.sh LAYERS)"
  exit 1
fi
echo "check-layers: every include follows the layering (${#LAYERS[@]} layers)"
