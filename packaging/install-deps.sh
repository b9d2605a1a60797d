#!/usr/bin/env bash
# Installs every build, test and run dependency of colorscan from Debian 12's packages.
# Idempotent and non-interactive: run it as root (or through sudo) as often as you like.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build ccache pkg-config git
  # Qt 6 (Widgets, OpenGL widgets, Test) for the workstation
  qt6-base-dev libqt6opengl6-dev qt6-base-dev-tools
  # VTK 9 for the 3D viewport (only its non-Qt modules are linked)
  libvtk9-dev
  # maths and imaging for the core engine
  libeigen3-dev libopencv-dev
  # cv::aruco for ChArUco boards (core/calibration/planar_detection.cc); also pulled in by libopencv-dev, named as we link it
  libopencv-contrib-dev
  # OpenCV's sample photographs of a chessboard (left01.jpg ..): the real-photograph calibration test
  opencv-doc
  # camera (GigE Vision / USB3 Vision) and GPIO
  libaravis-dev aravis-tools-cli libusb-1.0-0-dev libgpiod-dev gpiod
  # small libraries: JSON files, command line, logging, k-d trees
  nlohmann-json3-dev libcli11-dev libspdlog-dev libnanoflann-dev
  # gzip of the support bundle (core/io/tar_gz.cc); also pulled in by OpenCV, named as we link it
  zlib1g-dev
  # ray casting for the simulated rig, OBJ reading
  libembree-dev libtinyobjloader-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # GUI tests under a virtual X server with software OpenGL, and screenshots
  xvfb xauth libgl1-mesa-dri mesa-utils imagemagick
  # interoperability tests: VTK's and Open3D's readers from Python (tests/interop, issue 8)
  python3-vtk9 python3-open3d  # Open3D also runs the merge peer benchmark (bench/merge_peer_open3d.py)
  # libFuzzer targets of the model readers (fuzz/, docs/fuzzing.md), built with clang
  clang libclang-rt-14-dev
  # the .deb install check in a fresh Debian 12 chroot (docs/packaging.md)
  debootstrap dpkg-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
echo "install-deps: installing ${missing[*]}"
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
