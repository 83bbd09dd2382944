#!/bin/sh
# Code and data size of every model's firmware controller on a Cortex-M4F, and the stack of one step.
# usage: size-table.sh OUT.md [BUILD_DIR]   (`make embedded-size`: docs/embedded-size.md)
# ARM_CC and ARM_SIZE name another compiler and size tool. Without them: one error line saying what to
# install, exit 1, nothing written. OUT.md is replaced only when the whole table is made.
set -eu
out=$1
build=${2:-build/m4}
cc=${ARM_CC:-arm-none-eabi-gcc}
size=${ARM_SIZE:-arm-none-eabi-size}
for tool in "$cc" "$size"; do
    if ! command -v "$tool" >/dev/null 2>&1; then
        echo "error: $tool not found: install the ARM toolchain (Debian, Ubuntu: apt-get install gcc-arm-none-eabi), or set ARM_CC and ARM_SIZE" >&2
        exit 1
    fi
done
flags="-std=c99 -Wall -Wextra -Werror -pedantic -Wconversion -Wshadow -Wdouble-promotion -Wcast-qual -Wstrict-prototypes -O2"
m4="-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard"
tmp=$out.tmp
trap 'rm -f "$tmp"' EXIT
trap 'exit 130' INT TERM HUP
mkdir -p "$build" "$(dirname "$out")"
{
    echo "# Firmware controller size on a Cortex-M4F"
    echo
    echo "GENERATED FILE: written by \`make embedded-size\` (examples/embedded/size-table.sh) from generated/;"
    echo "do not edit by hand. Each model's controller compiled alone with"
    echo "\`$cc $m4 -O2 -c\` ($($cc -dumpversion)), sizes from \`$size\` (bytes)."
    echo "text holds the code and its constants, data and bss are zero: the controller keeps no global"
    echo "state. The double build runs on the M4F's single-precision FPU through libgcc's soft double"
    echo "routines, which are not counted. Step stack: the deepest path of one \`NAME_controller_step\` call,"
    echo "the \`-fstack-usage\` frames of step and of the one static function left out of line under it"
    echo "(\`ctrl_observe\`, into which GCC inlines the kernels); libm's sinf/cosf frames not counted. One source per"
    echo "model, NAME_controller.c, compiled twice: as it is (double) and with \`-DEXO_SINGLE\` (float)."
    echo
    echo "| model | joints | build | text | data | bss | step stack |"
    echo "|---|---:|---|---:|---:|---:|---:|"
    for toml in models/*.toml; do
        m=$(basename "$toml" .toml)
        joints=$(grep -c '^\[\[joints\]\]' "$toml")
        for v in _f32 ""; do
            obj=$build/${m}_controller$v.o
            if [ -n "$v" ]; then single=-DEXO_SINGLE; else single=; fi
            $cc $flags $m4 $single -fstack-usage -c "generated/${m}_controller.c" -o "$obj"
            set -- $($size "$obj" | awk 'NR == 2 {print $1, $2, $3}')
            stack=$(awk '/controller_step/ {s = $2} /ctrl_observe/ {o = $2} END {print s + o}' "${obj%.o}.su")
            if [ -n "$v" ]; then build_name=float; else build_name=double; fi
            echo "| $m | $joints | $build_name | $1 | $2 | $3 | $stack |"
        done
    done
} > "$tmp"
mv "$tmp" "$out"
cat "$out"
