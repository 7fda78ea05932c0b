#!/usr/bin/env bash
# io's four parts depend one way: scenario <- analysis <- outputs <- run (src/io/CMakeLists.txt).
# Fails, naming the file and the include, when a part includes a part after it, public header
# (cbfstl/io/PART/) or internal (io/PART/) alike.
# Then the same for the four libraries built from them (cbfstl::io_PART): no part needs a symbol
# that only a later part defines, and only the scenario part needs yaml-cpp.
set -euo pipefail
build_dir=${1:?usage: io_layers.test.sh BUILD_DIR SOURCE_DIR}
source_dir=${2:?usage: io_layers.test.sh BUILD_DIR SOURCE_DIR}
parts=(scenario analysis outputs run)
status=0
for ((i = 0; i < ${#parts[@]}; ++i)); do
  part=${parts[i]}
  later=("${parts[@]:i+1}")
  ((${#later[@]} == 0)) && continue
  pattern="#include \"(cbfstl/)?io/($(IFS='|'; echo "${later[*]}"))/"
  for dir in "$source_dir/include/cbfstl/io/$part" "$source_dir/src/io/$part"; do
    [[ -d $dir ]] || { echo "missing part directory $dir"; status=1; continue; }
    if hits=$(grep -rnE --include='*.[ch]pp' "$pattern" "$dir"); then
      echo "io/$part must not include a later part (${later[*]}):"
      echo "$hits"
      status=1
    fi
  done
done
# Every io header and source is in one of the parts.
if stray=$(find "$source_dir/include/cbfstl/io" "$source_dir/src/io" -maxdepth 1 \
                -name '*.[ch]pp' | grep .); then
  echo "io files outside the parts:"
  echo "$stray"
  status=1
fi

# gcc-nm reads the objects of an -flto build too (nm would see only their LTO sections).
nm_tool=$(command -v gcc-nm || command -v nm)
symbols() {  # symbols KIND LIB: its defined or undefined symbols (mangled), one a line
  "$nm_tool" -P "--$1-only" "$2" 2>/dev/null | awk 'NF >= 2 { print $1 }' | sort -u
}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for part in "${parts[@]}"; do
  lib="$build_dir/src/io/libcbfstl_io_$part.a"
  [[ -f $lib ]] || { echo "missing library $lib"; status=1; continue; }
  symbols defined "$lib" >"$work/$part.defined"
  symbols undefined "$lib" >"$work/$part.undefined"
done
for ((i = 0; i < ${#parts[@]}; ++i)); do
  part=${parts[i]}
  [[ -f $work/$part.undefined ]] || continue
  for later in "${parts[@]:i+1}"; do
    [[ -f $work/$later.defined ]] || continue
    if hits=$(comm -12 "$work/$part.undefined" "$work/$later.defined" | grep .); then
      echo "libcbfstl_io_$part.a needs symbols of the later part $later:"
      echo "$hits" | c++filt | head -5
      status=1
    fi
  done
  if [[ $part != scenario ]] && hits=$(grep '^_ZN4YAML' "$work/$part.undefined"); then
    echo "libcbfstl_io_$part.a needs yaml-cpp (only the scenario part may):"
    echo "$hits" | c++filt | head -5
    status=1
  fi
done
grep -q '^_ZN4YAML' "$work/scenario.undefined" 2>/dev/null ||
  { echo "the check sees no yaml-cpp symbol in the scenario part: it cannot fail"; status=1; }
exit $status
