#!/usr/bin/env bash
# Set-up for a Debian 12 machine, used by the two commands in README.md and by .ci/run.
#   packaging/setup.sh run    install what is missing, build in build/, open the sample in the studio
#                             (or, without a display, describe it with `tofmpi info`)
#   packaging/setup.sh test   install what is missing, build in build/, run every test with CTest
set -euo pipefail
mode=${1:-run}
case "$mode" in run|test) ;; *) echo "usage: $0 run|test" >&2; exit 2 ;; esac
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

# 1. Debian packages: install only what is missing (silent and fast when all are present).
mapfile -t pkgs < <(grep -vE '^\s*(#|$)' packaging/debian-packages.txt)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null | grep -qx installed || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "Installing ${#missing[@]} missing Debian packages: ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# 2. Configure and build (Release, all cores).
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >build-configure.log 2>&1 || { cat build-configure.log; exit 1; }
rm -f build-configure.log
cmake --build build -j"$jobs"

# 3. The job.
sample=build/sample/room.bin
if [ "$mode" = test ]; then
  cd build
  exec ctest --output-on-failure -j"$jobs" --timeout 900
fi
if [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then
  exec build/app/tofmpi-studio "$sample"
fi
build/app/tofmpi info "$sample"
cat <<MSG

No display found, so the studio was not started. On a desktop run:
  build/app/tofmpi-studio $sample
or, headless, under a virtual X server:
  xvfb-run -a build/app/tofmpi-studio $sample
MSG
