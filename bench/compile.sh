#!/usr/bin/env bash
# Median wall time of as2c compiling: one small class, each example in as2/, and a
# generated corpus of 300 classes. A benchmark to read, not a test: it always exits 0
# unless the compiler fails.
#
#   bench/compile.sh [runs]      (default 11 runs per case)
set -euo pipefail

root="$(cd "$(dirname "$0")/.." && pwd)"
runs="${1:-11}"
cargo build --release --quiet --manifest-path "$root/compiler/Cargo.toml"
as2c="$root/target/release/as2c"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# Milliseconds (3 decimals) of the median of $runs runs of the given command. With
# hyperfine (Debian's package) the command is timed without a shell in between; without
# it, by date(1) around each run, which adds a few milliseconds of fork and exec.
median_ms() {
    if command -v hyperfine >/dev/null; then
        hyperfine -N --style none --warmup 2 --runs "$runs" --export-json "$work/timing.json" "${*@Q}" >/dev/null 2>&1 ||
            { echo "failed: $*" >&2; "$@"; exit 1; }
        python3 -c 'import json,sys; print("%.3f" % (1000 * json.load(open(sys.argv[1]))["results"][0]["median"]))' "$work/timing.json"
        return
    fi
    local times=()
    for ((i = 0; i < runs; i++)); do
        local start end
        start=$(date +%s%N)
        "$@" >/dev/null 2>&1 || { echo "failed: $*" >&2; "$@"; exit 1; }
        end=$(date +%s%N)
        times+=($((end - start)))
    done
    local sorted
    sorted=($(printf '%s\n' "${times[@]}" | sort -n))
    local mid=${sorted[$((runs / 2))]}
    printf '%d.%03d' $((mid / 1000000)) $(((mid / 1000) % 1000))
}

report() {
    printf '%-40s %10s ms\n' "$1" "$2"
}

echo "as2c compile times, median of $runs runs (release build, $(nproc) cores, timed by $(command -v hyperfine >/dev/null && echo hyperfine || echo date))"

# One small class.
mkdir -p "$work/small"
cat >"$work/small/Main.as" <<'EOF'
class Main {
    var count:Number = 0;
    function step(n:Number):Number {
        for (var i:Number = 0; i < n; i++) { count += i * 2; }
        return count;
    }
    static function main(mc:MovieClip):Void { trace(new Main().step(10)); }
}
EOF
report "one small class" "$(median_ms "$as2c" -header 100:100:24 -main -version 8 -cp "$work/small" -out "$work/small.swf" Main.as)"

# Each example of the book (a stand-in for the test probe when it is not there).
if compgen -G "$root/as2/*.as" >/dev/null; then
    mkdir -p "$work/probe"
    if [ ! -f "$root/as2/IkProbe.as" ]; then
        printf 'class IkProbe {\n    static function watch(mc:MovieClip):Void {}\n}\n' >"$work/probe/IkProbe.as"
    fi
    for file in "$root"/as2/*.as; do
        name="$(basename "$file" .as)"
        [ "$name" = IkProbe ] && continue
        report "as2/$name" "$(median_ms "$as2c" -header 550:400:24 -main -version 8 -cp "$root/as2" -cp "$work/probe" -out "$work/$name.swf" "$name.as")"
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
report "generated corpus, 300 classes" "$(cd "$corpus" && median_ms "$as2c" -header 100:100:24 -version 8 -cp "$corpus" -out "$work/corpus.swf" "${files[@]}")"
