#!/usr/bin/env bash
# The .deb on a clean Debian: debootstrap a minimal bookworm into a folder, install
# build/blocksim_<version>_amd64.deb there with apt (which fetches its Depends from
# the Debian registry), then, inside that system only:
#   1. run a shipped diagram from /usr/share/blocksim with the installed command;
#   2. configure, build and test examples/out_of_tree against /usr (find_package);
#   3. run its diagram, which loads the block library through <plugin>;
#   4. generate a `blocksim new-block` skeleton, build and test it;
#   5. import the Python module with the recommended python3-numpy and run a diagram.
# Not part of tools/test (it downloads a Debian system, about 10 minutes); run it by
# hand after tools/package, as root:
#   tools/checks/deb_in_chroot.sh [CHROOT_DIR]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
chroot_dir=${1:-$root/build/deb-chroot}
deb=$(ls -t "$root"/build/blocksim_*_amd64.deb 2>/dev/null | head -n 1 || true)
[ -n "$deb" ] || { echo "deb_in_chroot: no build/blocksim_*_amd64.deb: run tools/package first" >&2; exit 2; }
[ "$(id -u)" = 0 ] || { echo "deb_in_chroot: needs root (debootstrap, chroot)" >&2; exit 2; }
command -v debootstrap >/dev/null || apt-get install -y -q debootstrap >/dev/null

if [ ! -x "$chroot_dir/usr/bin/apt-get" ]; then
  echo "deb_in_chroot: debootstrap bookworm into $chroot_dir"
  debootstrap --variant=minbase bookworm "$chroot_dir" http://deb.debian.org/debian >/dev/null
fi
cp /etc/resolv.conf "$chroot_dir/etc/"
mountpoint -q "$chroot_dir/proc" || mount --bind /proc "$chroot_dir/proc"
trap 'umount "$chroot_dir/proc" 2>/dev/null || true' EXIT
rm -rf "$chroot_dir/tmp/blocksim-check" && mkdir -p "$chroot_dir/tmp/blocksim-check"
cp "$deb" "$chroot_dir/tmp/blocksim-check/blocksim.deb"
cp -r "$root/examples/out_of_tree" "$chroot_dir/tmp/blocksim-check/oot"

chroot "$chroot_dir" bash -euo pipefail -c '
  export DEBIAN_FRONTEND=noninteractive
  cd /tmp/blocksim-check
  echo "deb_in_chroot: apt-get install ./blocksim.deb"
  apt-get update -q >/dev/null
  apt-get install -y -q ./blocksim.deb libgtest-dev >/dev/null
  echo "deb_in_chroot: run a shipped diagram"
  blocksim run /usr/share/blocksim/diagrams/closed_loop_cascade.xml --out cascade.csv --quiet
  [ "$(wc -l < cascade.csv)" -gt 10000 ]
  echo "deb_in_chroot: build and test examples/out_of_tree against /usr"
  cmake -S oot -B oot-build >/dev/null
  cmake --build oot-build -j2 >/dev/null
  ctest --test-dir oot-build --output-on-failure | tail -n 1
  blocksim run oot-build/backlash_demo.xml --out backlash.csv --quiet
  head -n 1 backlash.csv | grep -qx "time,u,y"
  echo "deb_in_chroot: new-block skeleton"
  blocksim new-block FirstOrderLag --dir skeleton >/dev/null
  cmake -S skeleton -B skeleton/build >/dev/null
  cmake --build skeleton/build -j2 >/dev/null
  ctest --test-dir skeleton/build --output-on-failure | tail -n 1
  if dpkg-deb -f blocksim.deb Recommends | grep -q python3-numpy; then
    echo "deb_in_chroot: the Python module"
    apt-get install -y -q python3-numpy >/dev/null 2>&1
    python3 -c "import blocksim; r = blocksim.load(\"/usr/share/blocksim/diagrams/closed_loop_cascade.xml\").run(); assert len(r.time) > 10000; print(\"python: x(t_end) =\", r[\"x\"][-1])"
  fi
'
echo "deb_in_chroot: ok"
