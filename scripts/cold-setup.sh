#!/usr/bin/env bash
# Measures the set-up as a newcomer meets it (README's set-up table): a fresh clone of this
# repository in DIR, with ../shared beside it, an empty CARGO_HOME and npm cache, and no wasm32
# target; with --fresh-apt (as root) also without Debian's chromium packages and assimp-utils.
# Runs a cold `npm test`, then the same again (warm: nothing changed, so it replays the cold
# run's result), then again with `--rerun` (warm, every test run), then a cold `npm start` in a
# second clone until the page is served. Times in DIR/times.txt, logs beside it. It changes the
# machine: the wasm32 target (and with --fresh-apt the apt packages) are removed, and put back
# by the runs themselves.
#   bash scripts/cold-setup.sh /tmp/cold [--fresh-apt]
set -u
dir=${1:?usage: cold-setup.sh DIR [--fresh-apt]}
repo=$(cd "$(dirname "$0")/.." && pwd)
shared=$(cd "$repo/../shared" && pwd)
rm -rf "$dir" && mkdir -p "$dir"
note() { echo "$*" | tee -a "$dir/times.txt"; }
load() { cut -d' ' -f1 /proc/loadavg; }
git clone -q "$repo" "$dir/main" && ln -s "$shared" "$dir/shared"
rustup target remove wasm32-unknown-unknown > "$dir/prep.log" 2>&1
if [ "${2:-}" = --fresh-apt ]; then apt-get remove -y chromium chromium-common chromium-driver chromium-headless-shell assimp-utils >> "$dir/prep.log" 2>&1; fi
note "$(git -C "$dir/main" log --oneline -1) on$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2), $(nproc) threads"
cd "$dir/main"
for run in cold warm rerun; do
  start=$(date +%s); note "$run npm test: start $(date -u +%T), load $(load)"
  # CI=true runs everything, as CI does; the warm run is a developer's plain `npm test`.
  case $run in
    cold) CARGO_HOME="$dir/cargo-home" npm_config_cache="$dir/npm-cache" CI=true npm test > "$dir/test-$run.log" 2>&1 ;;
    warm) env -u CI CARGO_HOME="$dir/cargo-home" npm_config_cache="$dir/npm-cache" npm test > "$dir/test-$run.log" 2>&1 ;;
    rerun) env -u CI CARGO_HOME="$dir/cargo-home" npm_config_cache="$dir/npm-cache" npm test -- --rerun > "$dir/test-$run.log" 2>&1 ;;
  esac
  note "$run npm test: exit $?, $(( $(date +%s) - start )) s, load $(load)"
done
rustup target remove wasm32-unknown-unknown >> "$dir/prep.log" 2>&1
git clone -q "$repo" "$dir/start" && cd "$dir/start"
port=5301; start=$(date +%s); note "cold npm start: start $(date -u +%T), load $(load)"
CARGO_HOME="$dir/cargo-home-start" npm_config_cache="$dir/npm-cache-start" PORT=$port npm start > "$dir/start.log" 2>&1 &
code=000
for _ in $(seq 1 900); do
  sleep 1; code=$(curl -s -o /dev/null -w '%{http_code}' "http://127.0.0.1:$port/")
  [ "$code" = 200 ] && break
done
note "cold npm start: HTTP $code after $(( $(date +%s) - start )) s"
pkill -f "vite preview --config web/vite.config.ts --host 127.0.0.1 --port $port"
