#!/bin/sh
# Builds the G-code interpreter fuzzer with clang's libFuzzer and AddressSanitizer
# (directly, not through CMake) and runs it for 60 s (or $1 seconds) from the
# committed seed corpus. New inputs go to a scratch corpus, not the repository.
# Exit status: 0 when no crash, leak, hang or out-of-memory was found.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
seconds=${1:-60}
work=${FUZZ_WORK:-$(mktemp -d /tmp/basso_parser_fuzz.XXXXXX)}
mkdir -p "$work/corpus"

clang++ -std=c++20 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
    -I"$root/include" \
    "$here/parser_fuzz.cpp" "$root"/src/gcode/parse/*.cpp "$root"/src/core/*.cpp \
    -o "$work/parser_fuzz"

cd "$work"
./parser_fuzz -max_total_time="$seconds" -timeout=5 -rss_limit_mb=2048 -max_len=4096 \
    -print_final_stats=1 corpus "$here/corpus"
echo "parser fuzz: no crash in ${seconds} s (work folder $work)"
