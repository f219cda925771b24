#!/usr/bin/env bash
# Median wall time of as2c compiling: one small class, each example in as2/, a generated
# corpus of 300 classes, and the real libraries of bench/libraries.txt found under
# $BENCH_CORPUS (default /work/corpus; a library whose directory is missing is skipped).
# A benchmark to read, not a test: it exits 0 unless as2c fails on our own sources.
#
#   bench/compile.sh [runs]      (default 11 runs per case)
#
#   AS2C=path       the as2c to time (default: target/release/as2c, built first)
#   BEFORE=path     an earlier as2c, timed in the same run: "before" column and after/before
#   MTASC=path      MTASC, timed in the same run: "mtasc" column and as2c/MTASC
#                   (default: `mtasc` if it is on the PATH)
#   AS2C_THREADS=n  threads as2c uses (default: one a core, one for each 8 classes at most)
set -euo pipefail

root="$(cd "$(dirname "$0")/.." && pwd)"
runs="${1:-11}"
corpus_root="${BENCH_CORPUS:-/work/corpus}"
if [ -z "${AS2C:-}" ]; then
    cargo build --release --quiet --manifest-path "$root/compiler/Cargo.toml"
    AS2C="$root/target/release/as2c"
fi
BEFORE="${BEFORE:-}"
MTASC="${MTASC:-$(command -v mtasc || true)}"
command -v hyperfine >/dev/null || { echo "bench/compile.sh needs hyperfine (Debian: apt-get install hyperfine)" >&2; exit 1; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# Milliseconds (3 decimals) of the median of $runs runs of a command, run in directory $1,
# or "fails" with the compiler's first line. as2c is timed without a shell in between
# (hyperfine -N); MTASC finds its std/ through the shell's $_, so it runs from bash and
# hyperfine subtracts the shell's own start-up time.
median_ms() {
    local dir="$1" shell=(-N)
    shift
    [ "$1" = "$MTASC" ] && shell=(--shell=bash)
    if ! (cd "$dir" && hyperfine "${shell[@]}" --style none --warmup 2 --runs "$runs" --export-json "$work/timing.json" "${*@Q}" >/dev/null 2>&1); then
        printf 'fails: %s' "$( (cd "$dir" && "$@" 2>&1 >/dev/null) | head -1 | cut -c1-60)"
        return
    fi
    python3 -c 'import json,sys; print("%.3f" % (1000 * json.load(open(sys.argv[1]))["results"][0]["median"]))' "$work/timing.json"
}

ratio() {
    python3 -c 'import sys
try: print("%.2f" % (float(sys.argv[1]) / float(sys.argv[2])))
except ValueError: print("-")' "$1" "$2"
}

header=$(printf '%-32s %12s' case "as2c ms")
[ -n "$BEFORE" ] && header+=$(printf ' %12s %8s' "before ms" after/bef)
[ -n "$MTASC" ] && header+=$(printf ' %12s %8s' "mtasc ms" as2c/mt)

# One case: its name, its directory, the arguments ({out} for the SWF), for each compiler.
case_row() {
    local name="$1" dir="$2" line
    shift 2
    local args=("${@//\{out\}/$work/out.swf}")
    local mine
    mine=$(median_ms "$dir" "$AS2C" "${args[@]}")
    line=$(printf '%-32s %12s' "$name" "${mine:0:40}")
    if [ -n "$BEFORE" ]; then
        local before
        before=$(median_ms "$dir" "$BEFORE" "${args[@]}")
        line+=$(printf ' %12s %8s' "${before:0:12}" "$(ratio "$mine" "$before")")
    fi
    if [ -n "$MTASC" ]; then
        local theirs
        theirs=$(median_ms "$dir" "$MTASC" "${args[@]}")
        line+=$(printf ' %12s %8s' "${theirs:0:12}" "$(ratio "$mine" "$theirs")")
    fi
    echo "$line"
    [[ "$mine" != fails* ]] || [ "$dir" != "${dir#"$corpus_root"}" ] || { echo "as2c failed on $name" >&2; exit 1; }
}

echo "Compile times, median of $runs runs (hyperfine), $(nproc) cores ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'))"
echo "as2c: $AS2C${BEFORE:+, before: $BEFORE}${MTASC:+, MTASC: $MTASC}"
echo "$header"

# Our own cases name the output with -swf: with -header, MTASC 1.14 writes a SWF only for
# -swf (-out alone type-checks and writes nothing); as2c writes it for either.

# One small class.
mkdir -p "$work/small"
cat >"$work/small/Main.as" <<'AS'
class Main {
    var count:Number = 0;
    function step(n:Number):Number {
        for (var i:Number = 0; i < n; i++) { count += i * 2; }
        return count;
    }
    static function main(mc:MovieClip):Void { var m:Main = new Main(); trace(m.step(10)); }
}
AS
case_row "one small class" "$work/small" -header 100:100:24 -main -version 8 -cp . -swf "{out}" Main.as

# Each example of the book (a stand-in for the test probe when it is not there).
if compgen -G "$root/as2/*.as" >/dev/null; then
    mkdir -p "$work/probe"
    if [ ! -f "$root/as2/IkProbe.as" ]; then
        printf 'class IkProbe {\n    static function watch(mc:MovieClip):Void {}\n}\n' >"$work/probe/IkProbe.as"
    fi
    for file in "$root"/as2/*.as; do
        name="$(basename "$file" .as)"
        [ "$name" = IkProbe ] && continue
        case_row "as2/$name" "$root/as2" -header 550:400:24 -main -version 8 -cp . -cp "$work/probe" -swf "{out}" "$name.as"
    done
fi

# A generated corpus: 300 classes in 10 packages, each with fields, methods, loops and
# calls into the previous class, all named on the command line.
corpus="$work/corpus"
files=()
for ((i = 0; i < 300; i++)); do
    pkg="gen.p$((i % 10))"
    dir="$corpus/gen/p$((i % 10))"
    mkdir -p "$dir"
    prev=""
    if ((i > 0)); then
        prev="gen.p$(((i - 1) % 10)).C$((i - 1))"
    fi
    {
        echo "class $pkg.C$i {"
        echo "    var total:Number = 0;"
        echo "    var names:Array = [\"a\", \"b\", \"c\"];"
        echo "    static var made:Number = 0;"
        echo "    function C$i() { made++; }"
        echo "    function sum(n:Number):Number {"
        echo "        var s:Number = 0;"
        echo "        for (var k:Number = 0; k < n; k++) { s += k * $i; if (s > 1000) { break; } }"
        echo "        total += s;"
        echo "        return s;"
        echo "    }"
        echo "    function label(o:Object):String {"
        echo "        var out:String = \"\";"
        echo "        for (var key:String in o) { out += key + \"=\" + o[key] + \";\"; }"
        echo "        switch (names.length) { case 3: out += \"three\"; break; default: out += \"other\"; }"
        echo "        return out;"
        echo "    }"
        if [ -n "$prev" ]; then
            echo "    function chain():Number { var p:$prev = new $prev(); return p.sum(3) + sum(2); }"
        fi
        echo "}"
    } >"$dir/C$i.as"
    files+=("gen/p$((i % 10))/C$i.as")
done
case_row "generated corpus, 300 classes" "$corpus" -header 100:100:24 -version 8 -cp . -swf "{out}" "${files[@]}"

# Real libraries, with their own command lines.
while IFS='|' read -r name dir args; do
    name="$(echo "$name" | sed 's/ *$//')"
    dir="$(echo "$dir" | sed 's/^ *//; s/ *$//')"
    [ -d "$corpus_root/$dir" ] || continue
    read -ra argv <<<"$args"
    case_row "$name" "$corpus_root/$dir" "${argv[@]}"
done < <(grep -v '^#' "$root/bench/libraries.txt" | grep -v '^ *$')
