#!/usr/bin/env bash
# make fuzz: every cargo-fuzz target (fuzz/fuzz_targets: state, machine, coefficients, uri)
# for FUZZ_SECONDS each (default 300) with libFuzzer and AddressSanitizer, from a seed corpus
# of the presets, the test data and a serialized state of the default machine. Needs a nightly
# toolchain (rustup) and cargo-fuzz (installed once into $HG_CACHE/cargo-fuzz from crates.io);
# where either cannot be had it says so and exits 1. A crash leaves its input in
# fuzz/artifacts/TARGET/; turn it into a regression test (tests/fuzz_regressions.rs).
set -u
cd "$(dirname "$0")/.."
secs=${FUZZ_SECONDS:-300}
rm -rf fuzz/artifacts
cache=${HG_CACHE:-$HOME/.cache/hydrogenerator}
fuzz_bin=$cache/cargo-fuzz/bin/cargo-fuzz
if ! rustup run nightly rustc -V >/dev/null 2>&1; then
  echo "fuzz: UNAVAILABLE: no nightly Rust toolchain (rustup toolchain install nightly); libFuzzer's instrumentation needs it"
  exit 1
fi
if [ ! -x "$fuzz_bin" ]; then
  echo "fuzz: installing cargo-fuzz into $cache/cargo-fuzz"
  cargo install --quiet --locked --root "$cache/cargo-fuzz" cargo-fuzz ||
    { echo "fuzz: UNAVAILABLE: cargo-fuzz could not be installed (crates.io unreachable?)"; exit 1; }
fi
fuzz() { PATH="$cache/cargo-fuzz/bin:$PATH" cargo +nightly fuzz "$@"; }
corpus=target/fuzz-corpus
mkdir -p "$corpus"/{state,machine,coefficients,uri}
cp src/machine/presets/*.toml tests/data/*.toml "$corpus/machine/"
cp tests/data/*.txt "$corpus/coefficients/" 2>/dev/null || true
printf '%s' "file:///home/user/fmu/resources/" >"$corpus/uri/posix"
printf '%s' "file:///C:/Users/a%20b/resources" >"$corpus/uri/windows"
printf '%s' "file://server/share/x%2Fy/" >"$corpus/uri/share"
printf '%s' "file:/tmp/r" >"$corpus/uri/short"
echo "fuzz: building the targets (nightly, AddressSanitizer)"
fuzz build --release --fuzz-dir fuzz >target/fuzz-build.log 2>&1 || { echo "fuzz: FAILED to build the targets"; exit 1; }
# the state corpus: the default machine's serialized state, framed and as a body
HG_FUZZ_SEEDS=$corpus/state fuzz run --release --fuzz-dir fuzz state -- -runs=1 >/dev/null 2>&1
rc=0
for t in state machine coefficients uri; do
  t0=$SECONDS
  log=target/fuzz-$t.log
  if fuzz run --release --fuzz-dir fuzz "$t" "$corpus/$t" -- -max_total_time="$secs" -max_len=65536 -timeout=20 -rss_limit_mb=4096 >"$log" 2>&1; then
    echo "fuzz $t: no crash in $((SECONDS - t0)) s ($(grep -o 'Done [0-9]* runs' "$log" | tail -1 | sed 's/Done //'), corpus $(ls "$corpus/$t" | wc -l) inputs)"
  else
    echo "fuzz $t: FAILED after $((SECONDS - t0)) s: $(grep -m1 -E 'ERROR|panicked|SUMMARY' "$log") (see $log, fuzz/artifacts/$t/)"
    rc=1
  fi
done
exit $rc
