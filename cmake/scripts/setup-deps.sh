#!/usr/bin/env bash
# Installs the Debian 12 packages the project needs (as root, or with sudo).
# Does nothing when everything is already there.
set -euo pipefail
PKGS=(cmake ninja-build g++ ccache pkg-config
      qt6-base-dev libqcustomplot-dev libgl-dev
      libopencv-dev libeigen3-dev nlohmann-json3-dev
      libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev libvisp-dev
      libgif-dev xvfb xauth clang-format
      cyclonedds-dev cyclonedds-tools libfastcdr-dev  # core/middleware (DDS), its golden-bytes test
      libssl-dev  # core/security: keys, certificates, S/MIME (DDS Security, libddsc0debian's plugins)
      libddsc0debian openssl  # the DDS Security plugins; the openssl tool of the SROS2 keystore test
      clang libclang-rt-14-dev  # sanitizer build and libFuzzer targets
      dpkg-dev fakeroot file binutils help2man desktop-file-utils  # cpack -G DEB (dpkg-shlibdeps), man pages
      python3-dev pybind11-dev python3-pybind11 python3-numpy  # the Python module (app/python)
      python3-pytest python3-matplotlib  # its tests (tests/python), samples/python/tour.py
      python3-dask python3-distributed)  # grasp_workbench.distributed, samples/python/distributed_*.py
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  echo "Installing: ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
