#!/usr/bin/env bash
# Is scripts/install-deps.sh --runtime enough to run the binaries the image
# ships? Every shared library that ldd resolves for each binary is mapped to
# its Debian package (dpkg -S); each package must be in the runtime list or
# pulled in by it (its Depends/Pre-Depends closure, read offline from the
# dpkg database of this machine, where the runtime packages are installed as
# dependencies of the -dev ones).
#   check_runtime_packages.sh REPO_ROOT BINARY...
set -euo pipefail
root=${1:?usage: check_runtime_packages.sh REPO_ROOT BINARY...}
shift
[ $# -gt 0 ] || { echo "usage: check_runtime_packages.sh REPO_ROOT BINARY..." >&2; exit 2; }

read -r -a runtime < <(sed -n '/^runtime_pkgs=(/,/)/p' "$root/scripts/install-deps.sh" |
  sed -e 's/runtime_pkgs=(//' -e 's/)//' -e 's/#.*$//' | tr '\n' ' '; echo) || true
[ ${#runtime[@]} -gt 0 ] || { echo "FAIL no runtime_pkgs list in scripts/install-deps.sh"; exit 1; }
echo "runtime list (${#runtime[@]}): ${runtime[*]}"

fails=0
for p in "${runtime[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    echo "FAIL runtime package $p is not installed here (cannot read its dependencies)"
    fails=$((fails + 1))
  fi
done

# Closure of Depends + Pre-Depends (alternatives: all of them), from one
# dpkg-query over the installed packages; each package is visited once.
declare -A depends=()
while IFS=$'\t' read -r name deps; do
  depends[$name]=$deps
done < <(dpkg-query -W -f='${Package}\t${Depends}, ${Pre-Depends}\n')
declare -A closure=()
queue=("${runtime[@]}")
while [ ${#queue[@]} -gt 0 ]; do
  p=${queue[0]}
  queue=("${queue[@]:1}")
  [ -n "${closure[$p]:-}" ] && continue
  closure[$p]=1
  deps=${depends[$p]:-}
  deps=${deps//|/,}
  IFS=',' read -r -a alts <<<"$deps" || true
  for d in "${alts[@]}"; do
    d=${d%%(*}
    d=${d//[[:space:]]/}
    d=${d%:any}
    [ -n "$d" ] && [ -z "${closure[$d]:-}" ] && queue+=("$d")
  done
done
echo "closure: ${#closure[@]} packages"

for bin in "$@"; do
  [ -x "$bin" ] || { echo "FAIL $bin is not an executable (build it first)"; fails=$((fails + 1)); continue; }
  if ldd "$bin" | grep -q "not found"; then
    echo "FAIL $bin: ldd finds no library for: $(ldd "$bin" | grep 'not found' | awk '{print $1}' | tr '\n' ' ')"
    fails=$((fails + 1))
  fi
  mapfile -t libs < <(ldd "$bin" | awk '$2 == "=>" && $3 ~ /^\// { print $3 }')
  # One dpkg -S for all of them (it reads the whole file database each
  # time), under both spellings of merged /usr.
  candidates=()
  for lib in "${libs[@]}"; do candidates+=("$lib" "/usr$lib"); done
  declare -A owner=()
  while IFS= read -r line; do
    pkg=${line%%: *}
    pkg=${pkg%%:*}
    path=${line#*: }
    owner[${path##*/}]=$pkg
  done < <(dpkg -S "${candidates[@]}" 2>/dev/null || true)
  declare -A pkgs=()
  for lib in "${libs[@]}"; do
    name=${lib##*/}
    pkg=${owner[$name]:-}
    if [ -z "$pkg" ]; then # the name ldd saw may be a link nobody owns: its target
      real=$(readlink -f "$lib")
      pkg=$(dpkg -S "$real" "/usr$real" 2>/dev/null | head -1 || true)
      pkg=${pkg%%:*}
    fi
    if [ -n "$pkg" ]; then
      pkgs[$pkg]+="$name "
    else
      echo "FAIL $(basename "$bin"): $lib belongs to no Debian package"
      fails=$((fails + 1))
    fi
  done
  for pkg in $(printf '%s\n' "${!pkgs[@]}" | sort); do
    if [ -n "${closure[$pkg]:-}" ]; then
      how="pulled in"
      [[ " ${runtime[*]} " == *" $pkg "* ]] && how=listed
      echo "ok   $(basename "$bin"): $pkg ($how): ${pkgs[$pkg]}"
    else
      echo "FAIL $(basename "$bin"): $pkg is not installed by install-deps.sh --runtime: ${pkgs[$pkg]}"
      fails=$((fails + 1))
    fi
  done
  unset pkgs owner
done
[ "$fails" -eq 0 ] && echo "runtime packages: enough for $*" || echo "runtime packages: $fails problem(s)"
[ "$fails" -eq 0 ]
