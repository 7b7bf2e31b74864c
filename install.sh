#!/usr/bin/env bash
# Sets up Lighting Explorer on a fresh Debian/Ubuntu machine: the system
# libraries it needs (Mesa's EGL and software GL for headless rendering, Xvfb
# and xdotool for the window tests, a C++ compiler for meshoptimizer), then a
# virtual environment in .venv with the package installed (editable) and its
# test tools.
set -euo pipefail
cd "$(dirname "$0")"

PYTHON=${PYTHON:-python3}
# g++ and python3-dev build meshoptimizer, which PyPI has as source only.
SYSTEM_PACKAGES=(libegl1 libegl-mesa0 libgl1 libgl1-mesa-dri xvfb xdotool g++ python3-dev)
# A bare Debian has no python3, and its python3 makes virtual environments only
# with python3-venv (ensurepip).
"$PYTHON" -c "import ensurepip, venv" 2>/dev/null || SYSTEM_PACKAGES+=(python3 python3-venv)
missing=()
for pkg in "${SYSTEM_PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "install.sh: installing system packages: ${missing[*]}"
  sudo_cmd=(); [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -q
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

[ -x .venv/bin/python ] || "$PYTHON" -m venv .venv
.venv/bin/python -m pip install -q --upgrade pip >/dev/null 2>&1 || true
.venv/bin/python -m pip install -q -e ".[dev]"
# An editable install leaves the project's own modules uncompiled: writing
# their bytecode now spares the first start compiling ~200 of them (a
# quarter of a second of the window's start-up on a 2-core machine).
.venv/bin/python -m compileall -q app
