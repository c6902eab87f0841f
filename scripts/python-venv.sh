#!/usr/bin/env bash
# Creates the virtual environment the Python robots run in (default: target/python) with
# the pinned dependencies of examples/python/requirements.txt and the repository's
# `swarm_robot` package (python/, `pip install ./python`), unless it is already there and
# up to date. Prints the path of its python.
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
# The package, installed again whenever its sources change (a non-editable install, as a
# user would have it; setuptools from the venv itself, so no download).
stamp="$(cat python/pyproject.toml python/swarm_robot/*.py | sha256sum | cut -d' ' -f1)"
if [ ! -f "$venv/swarm_robot.stamp" ] || [ "$(cat "$venv/swarm_robot.stamp")" != "$stamp" ]; then
    "$venv/bin/pip" install --quiet --disable-pip-version-check --no-deps \
        --no-build-isolation --force-reinstall ./python >&2
    echo "$stamp" > "$venv/swarm_robot.stamp"
fi
echo "$(cd "$venv" && pwd)/bin/python"
