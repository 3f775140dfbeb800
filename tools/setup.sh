#!/bin/sh
# Installs the Debian 12 packages telos needs to build, test and plot. Idempotent: when every
# package is already installed it does nothing (and never calls apt-get).
set -eu

PACKAGES="
  build-essential cmake ninja-build ccache pkg-config
  libeigen3-dev libfcl-dev libompl-dev
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  librapidcheck-dev googletest libgtest-dev libgmock-dev libbenchmark-dev
  libyaml-cpp-dev libcli11-dev libsqlite3-dev sqlite3 nlohmann-json3-dev jq
  python3-matplotlib python3-numpy python3-scipy python3-pandas python3-statsmodels
  libjs-three chromium chromium-driver python3-selenium
  python3-yaml python3-pil
  pybind11-dev python3-pybind11 python3-pytest
  clang libclang-rt-14-dev
  openmpi-bin libopenmpi-dev
  libroscpp-dev libgeometry-msgs-dev libsensor-msgs-dev libstd-msgs-dev catkin
  ros-message-generation python3-rosmaster python3-roslaunch python3-rostopic rosout
  python3-rosbag python3-sensor-msgs python3-std-msgs
"

missing=""
for p in $PACKAGES; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing="$missing $p"
  fi
done

if [ -z "$missing" ]; then
  exit 0
fi

echo "telos setup: installing$missing" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
$SUDO apt-get update -qq
# shellcheck disable=SC2086
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends $missing >&2
