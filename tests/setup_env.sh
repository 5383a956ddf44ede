#!/usr/bin/env bash
# Creates .venv with the Python test harness (tests/python/requirements.txt) and the campaign runner
# (pyproject.toml, editable) if it is missing or stale,
# and installs the cross toolchains, Windows and aarch64 Linux (tests/setup_cross.sh), unless FMU_BUILD_LINUX64_ONLY is set.
# Sourced by examples/run_default.sh and tests/run_all.sh; needs python3 with venv and the registries
# (the cross toolchain: root on Debian, or installed beforehand).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
REQ="$ROOT/tests/python/requirements.txt"
VENV="$ROOT/.venv"
STAMP="$VENV/.requirements.sha256"
want="$(cat "$REQ" "$ROOT/pyproject.toml" | sha256sum | cut -d' ' -f1)"
if [ ! -x "$VENV/bin/python" ] || [ "$(cat "$STAMP" 2>/dev/null)" != "$want" ]; then
  echo "setting up $VENV from tests/python/requirements.txt"
  python3 -m venv "$VENV"
  "$VENV/bin/python" -m pip install --quiet --disable-pip-version-check -r "$REQ"
  # the campaign runner as an editable package: the marine-campaign command (pyproject.toml)
  "$VENV/bin/python" -m pip install --quiet --disable-pip-version-check --no-deps -e "$ROOT"
  echo "$want" > "$STAMP"
fi
if [ -z "${FMU_BUILD_LINUX64_ONLY:-}" ] || [ "${FMU_BUILD_LINUX64_ONLY}" = 0 ]; then
  bash "$ROOT/tests/setup_cross.sh"
fi
PY="$VENV/bin/python"
export PY
