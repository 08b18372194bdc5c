#!/usr/bin/env bash
# Installs exactly the Debian 12 packages that rotcheck needs and that are missing.
# As root it runs apt-get; otherwise through sudo when sudo works without a password;
# otherwise it prints the exact apt-get line and exits non-zero.
# Usage: tools/deps.sh [--peers] [--check]
#   --peers: the optional ecosystem peers' packages instead (make peers; tools/deps-peers.sh)
#   --check: only report, never install
set -euo pipefail

name=deps after="'make test SKIP_DEPS=1' or 'make report SKIP_DEPS=1'"
if [ "${1:-}" = "--peers" ]; then
  shift
  name=deps-peers after="'make peers SKIP_DEPS=1'"
  PACKAGES=(
    libbullet-dev           # Bullet 3.24: btQuaternion, btMatrix3x3 (float and double builds)
    libtf2-dev              # tf2: tf2::Quaternion, tf2::Matrix3x3
    libassimp-dev           # Assimp: aiQuaterniont, aiMatrix3x3t
    libopenscenegraph-dev   # OpenSceneGraph: osg::Quat, osg::Matrixd
    libogre-1.12-dev        # OGRE 1.12: Ogre::Quaternion, Ogre::Matrix3
    libirrlicht-dev         # Irrlicht: irr::core::quaternion
    liborocos-kdl-dev       # Orocos KDL: KDL::Rotation
    libceres-dev            # Ceres Solver: ceres/rotation.h
    libboost-dev            # Boost.QVM
  )
else
PACKAGES=(
  cmake g++ make ninja-build pkg-config git
  libgtest-dev libgmock-dev librapidcheck-dev
  libboost-dev libmpfr-dev libgmp-dev
  libbenchmark-dev libeigen3-dev libglm-dev
  libcli11-dev nlohmann-json3-dev libfmt-dev
  gnuplot-nox chromium
  slurmctld slurmd slurm-client munge   # the cluster test's throw-away Slurm (tests/cluster)
)
fi

if ! command -v dpkg-query >/dev/null 2>&1 || ! command -v apt-get >/dev/null 2>&1; then
  echo "$name: this is not a Debian system (no dpkg-query/apt-get)." >&2
  echo "$name: install these (Debian 12 names; use your system's equivalents):" >&2
  echo "  ${PACKAGES[*]}" >&2
  echo "$name: then run $after." >&2
  exit 2
fi

missing=()
for p in "${PACKAGES[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)
  [ "$status" = "installed" ] || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "$name: all ${#PACKAGES[@]} packages present."
  exit 0
fi

line="apt-get install -y --no-install-recommends ${missing[*]}"
if [ "${1:-}" = "--check" ]; then
  echo "$name: missing: ${missing[*]}" >&2
  echo "$name: run: $line" >&2
  exit 1
fi

if [ "$(id -u)" -eq 0 ]; then
  SUDO=()
elif command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
  SUDO=(sudo -n)
else
  echo "$name: missing packages: ${missing[*]}" >&2
  echo "$name: not root and no password-less sudo; run as root:" >&2
  echo "  apt-get update && $line" >&2
  exit 1
fi

echo "$name: installing: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${SUDO[@]}" apt-get update -qq
"${SUDO[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "$name: installed ${#missing[@]} package(s)."
