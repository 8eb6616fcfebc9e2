#!/usr/bin/env bash
# Set-up for a Debian 12 machine, used by the two commands in README.md and by .ci/run.
#   packaging/setup.sh run    install what is missing, build in build/, open the sample in the studio
#                             (or, without a display, describe it with `tofmpi info`)
#   packaging/setup.sh test   install what is missing, build in build/, run every test with CTest;
#                             then the same suite built by clang with AddressSanitizer + UBSan (build-asan/)
#                             and every libFuzzer target for 20 s (clang, build-fuzz/)
#                             (TOFMPI_QUICK=1 stops after the first stage; TOFMPI_FUZZ_SECONDS=N)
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
  status=0
  (cd build && ctest --output-on-failure -j"$jobs" --timeout 900) || status=1
  if [ "${TOFMPI_QUICK:-0}" = 1 ]; then exit $status; fi

  # 4. The whole suite again, built with AddressSanitizer and UndefinedBehaviorSanitizer (any
  #    report aborts its test). -O1 and line tables only keep the build short, and clang (a
  #    second compiler after gcc's release build) compiles the libtorch files ~30 % faster.
  echo "== the test suite with AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/, clang)"
  CC=clang CXX=clang++ cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTOFMPI_SANITIZE=ON \
        -DTOFMPI_BUILD_BENCHMARKS=OFF "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" \
        "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1" >build-configure.log 2>&1 \
    || { cat build-configure.log; exit 1; }
  cmake --build build-asan -j"$jobs"
  (cd build-asan && ASAN_OPTIONS="detect_leaks=1:abort_on_error=1" \
     LSAN_OPTIONS="suppressions=$root/tests/sanitizer/lsan.supp:print_suppressions=0" \
     UBSAN_OPTIONS=print_stacktrace=1 ctest --output-on-failure -j"$jobs" --timeout 1800) || status=1

  # 5. Fuzzing: every reader, the project file, model metadata, the parameter parsers and the
  #    batch manifests, 20 s each (clang, libFuzzer, ASan + UBSan, -O1 as the ASan build); any
  #    finding fails.
  echo "== fuzzing (build-fuzz/)"
  CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTOFMPI_FUZZ=ON \
        -DTOFMPI_BUILD_GUI=OFF -DTOFMPI_WITH_MODEL=OFF -DTOFMPI_BUILD_TESTS=OFF \
        -DTOFMPI_BUILD_BENCHMARKS=OFF "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" \
        "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1" >build-configure.log 2>&1 || { cat build-configure.log; exit 1; }
  rm -f build-configure.log
  cmake --build build-fuzz -j"$jobs"
  tests/fuzz/run_fuzzers.sh build-fuzz "${TOFMPI_FUZZ_SECONDS:-20}" || status=1
  exit $status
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
