#!/usr/bin/env bash
# System packages LUCID needs. Idempotent: installs only what is missing.
#   libllvm19     Dr.Jit's LLVM backend (Sionna RT on the CPU); LLVM 14-16 crash the process.
#   libusb-1.0-0  lets open3d import (only used by the decimation benchmark).
#   chromium      the headless browser the report test renders `lucid report` in (driven by playwright,
#                 never `playwright install`, which downloads).
set -euo pipefail
pkgs=(libllvm19 libusb-1.0-0 chromium)
missing=()
for p in "${pkgs[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "installing system packages: ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
