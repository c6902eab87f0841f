#!/usr/bin/env bash
# Prints the SHA-256 of trace.csv for every case in tests/golden/cases.txt, run with the
# given `swarm` binary: `scripts/golden-traces.sh target/release/swarm > tests/golden/traces.sha256`.
# tests/golden.rs runs the same cases and compares; regenerate only when a change is meant
# to change traces (and say so in the commit).
set -euo pipefail
swarm=${1:?usage: golden-traces.sh SWARM_BINARY}
here=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
while IFS='|' read -r name args; do
    [[ -z "$name" || "$name" == \#* ]] && continue
    name=$(echo "$name" | xargs)
    if [[ "$args" == *"--remote-robots"* ]]; then
        port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])')
        ep="tcp/127.0.0.1:$port"
        # shellcheck disable=SC2086
        "$swarm" run --quiet --out "$tmp/$name" --listen "$ep" $args &
        main=$!
        sleep 1
        range=$(echo "$args" | sed -E 's/.*--remote-robots ([0-9]+\.\.[0-9]+).*/\1/')
        "$swarm" host --quiet --connect "$ep" --robots "$range" --name golden
        wait $main
    else
        # shellcheck disable=SC2086
        "$swarm" run --quiet --out "$tmp/$name" $args
    fi
    echo "$(sha256sum < "$tmp/$name/trace.csv" | cut -d' ' -f1)  $name"
done < "$here/tests/golden/cases.txt"
