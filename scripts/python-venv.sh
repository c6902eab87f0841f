#!/usr/bin/env bash
# Creates the virtual environment the Python robot runs in (default: target/python) with
# the pinned dependencies of examples/python/requirements.txt, unless it is already there.
# Prints the path of its python.
set -euo pipefail
cd "$(dirname "$0")/.."
venv="${1:-target/python}"
req=examples/python/requirements.txt
if [ ! -x "$venv/bin/python" ] || ! cmp -s "$req" "$venv/requirements.txt"; then
    rm -rf "$venv"
    python3 -m venv "$venv" >&2
    "$venv/bin/pip" install --quiet --disable-pip-version-check -r "$req" >&2
    cp "$req" "$venv/requirements.txt"
fi
echo "$(cd "$venv" && pwd)/bin/python"
