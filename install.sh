#!/usr/bin/env bash
# Sets up Lighting Explorer on a Debian/Ubuntu machine: the system libraries
# it needs (Mesa's EGL and software GL, for rendering with or without a GPU),
# then a virtual environment in .venv with the package installed (editable).
#
#   ./install.sh         the program
#   ./install.sh --dev   and what the tests need: Xvfb and xdotool for the
#                        window tests, pytest and the other test tools
#
# No compiler: every dependency installs from a wheel. Other systems: see
# docs/platforms.md (pip install the package into any Python 3.11+).
set -euo pipefail
cd "$(dirname "$0")"

fail() { echo "install.sh: $*" >&2; exit 1; }

dev=0
for arg in "$@"; do
  case "$arg" in
    --dev) dev=1 ;;
    *) fail "unknown argument '$arg' (usage: ./install.sh [--dev])" ;;
  esac
done

command -v apt-get >/dev/null 2>&1 ||
  fail "no apt-get here: this script sets up Debian/Ubuntu; elsewhere run 'python3 -m pip install .' (docs/platforms.md)"

PYTHON=${PYTHON:-python3}
# Python first, before anything is installed: an old one would only fail
# later, inside pip, after the system packages. (A bare Debian has no
# python3 at all: that one comes from apt below, and is checked there.)
python_ok() { "$PYTHON" -c 'import sys; sys.exit(sys.version_info < (3, 11))' 2>/dev/null; }
too_old() { fail "$PYTHON is Python $("$PYTHON" -c 'import platform; print(platform.python_version())'); Lighting Explorer needs 3.11 or newer (PYTHON=python3.12 ./install.sh picks another)"; }
if command -v "$PYTHON" >/dev/null 2>&1; then python_ok || too_old; fi

SYSTEM_PACKAGES=(libegl1 libegl-mesa0 libgl1 libgl1-mesa-dri)
[ "$dev" = 1 ] && SYSTEM_PACKAGES+=(xvfb xdotool)
# Debian's python3 makes virtual environments only with python3-venv (ensurepip).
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
python_ok || too_old

[ -x .venv/bin/python ] || "$PYTHON" -m venv .venv
.venv/bin/python -m pip install -q --upgrade pip >/dev/null 2>&1 || true
if [ "$dev" = 1 ]; then .venv/bin/python -m pip install -q -e ".[dev]"; else .venv/bin/python -m pip install -q -e .; fi
# An editable install leaves the project's own modules uncompiled: writing
# their bytecode now spares the first start compiling ~200 of them (a
# quarter of a second of the window's start-up on a 2-core machine).
.venv/bin/python -m compileall -q app
