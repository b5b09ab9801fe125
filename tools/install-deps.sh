#!/usr/bin/env bash
# Installs everything nurbsd builds, tests and benchmarks with: Debian 12 packages, and the
# Python test peers (python-can, canopen, Cyclone DDS binding, ...) into a venv under the build
# folder. Idempotent: a second run only checks.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${NURBSD_BUILD:-$here/build}

debian_packages=(
  build-essential cmake ninja-build pkg-config git ca-certificates
  clang libclang-rt-14-dev
  libeigen3-dev libfmt-dev libspdlog-dev libtomlplusplus-dev libcli11-dev
  liburdfdom-dev liburdfdom-headers-dev
  cyclonedds-dev cyclonedds-tools
  openssl  # tools/nurbsd-cell: the DDS Security PKI of a cell
  libssl-dev  # the subject of a peer's certificate (hal/dds/security)
  libgtest-dev libgmock-dev libbenchmark-dev
  liborocos-kdl-dev libkdl-parser-dev
  libocct-foundation-dev libocct-modeling-data-dev libocct-modeling-algorithms-dev
  libtbb-dev  # OpenCASCADE's cmake targets link libtbb.so (no dependency of the Debian package)
  can-utils iproute2
  time  # /usr/bin/time -v: peak memory in tools/bench
  qemu-system-x86 busybox-static cpio kmod
  python3 python3-venv python3-dev python3-matplotlib
  libboost-dev nlohmann-json3-dev  # nurbsd-web: Boost.Beast HTTP server, JSON for the page's API
  chromium chromium-driver  # nurbsd-web's browser tests (Selenium drives Debian's Chromium)
  linuxcnc-uspace  # rs274, LinuxCNC's standalone interpreter: the G-code test peer (tests/interp)
)

missing=()
for p in "${debian_packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "install-deps: installing ${missing[*]}"
  sudo_cmd=(); [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  "${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# Python peers: Debian's interpreter, so that the venv matches the Debian C libraries.
venv=$build/venv
python_packages=(numpy==1.* python-can==4.* canopen==2.* geomdl==5.* ruckig==0.* selenium==4.*)
if [ ! -x "$venv/bin/python" ]; then
  mkdir -p "$build"
  /usr/bin/python3 -m venv --system-site-packages "$venv"
fi
stamp=$venv/.nurbsd-packages
want="${python_packages[*]}"
if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$want" ]; then
  "$venv/bin/pip" install -q --disable-pip-version-check "${python_packages[@]}"
  echo "$want" > "$stamp"
fi
# Cyclone DDS Python binding, built from its source package against Debian's C library: its setup
# looks for one CYCLONEDDS_HOME prefix, so make one out of links to the Debian files.
dds_home=$build/cyclonedds-home
libdir=/usr/lib/$(dpkg-architecture -qDEB_HOST_MULTIARCH 2>/dev/null || gcc -print-multiarch)
mkdir -p "$dds_home/lib" "$dds_home/bin"
for f in "$libdir"/libddsc* "$libdir"/libcycloneddsidl*; do
  ln -sfn "$f" "$dds_home/lib/$(basename "$f")"
done
ln -sfn "$libdir/cmake" "$dds_home/lib/cmake"
ln -sfn /usr/include "$dds_home/include"
ln -sfn /usr/bin/idlc "$dds_home/bin/idlc"
dds_python=cyclonedds==0.10.2
if ! "$venv/bin/python" -c 'import cyclonedds.domain, sys; import importlib.metadata as m; sys.exit(m.version("cyclonedds") != "0.10.2")' 2>/dev/null; then
  echo "install-deps: building $dds_python against $dds_home"
  CYCLONEDDS_HOME=$dds_home "$venv/bin/pip" install -q --disable-pip-version-check --no-binary cyclonedds "$dds_python"
fi
echo "install-deps: ok"
