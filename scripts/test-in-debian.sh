#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
# Runs the README's test command (scripts/run-tests.sh) in a chroot of
# another Debian suite, so that one Debian 12 machine proves the project on
# the VTK and ParaView of Debian 13 and unstable as well:
#
#   scripts/test-in-debian.sh SUITE [CTEST ARGUMENTS...]
#   scripts/test-in-debian.sh trixie
#   scripts/test-in-debian.sh sid -R 'DropIn|Lighting'
#
# The chroot ($VO_CHROOT_DIR/SUITE, default /var/tmp/variance-occlusion-
# chroots/SUITE) is made with debootstrap from the host's own apt mirror
# when missing, and reused otherwise: its packages and its build folder
# stay. The working tree (tracked and untracked files that git does not
# ignore) is copied to /build/src in it, and ../shared, where there is
# one, is bind-mounted read-only at /build/shared. Everything mounted is
# unmounted on exit, whatever the outcome. Needs root.
# VO_CHROOT_COMMAND replaces the command run in /build/src, e.g.
# ./scripts/setup-debian.sh to install the packages alone.
set -euo pipefail
suite="${1:?usage: test-in-debian.sh SUITE [CTEST ARGUMENTS...]}"
shift
source_dir="$(cd "$(dirname "$0")/.." && pwd)"
base="${VO_CHROOT_DIR:-/var/tmp/variance-occlusion-chroots}"
root="$base/$suite"
[ "$(id -u)" -eq 0 ] || { echo "test-in-debian: needs root (debootstrap, chroot, mount)" >&2; exit 1; }

for tool in debootstrap rsync; do
  if ! command -v "$tool" > /dev/null; then
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "$tool"
  fi
done

# The host's Debian mirror: the first deb822 URIs or sources.list entry.
mirror="${VO_DEBIAN_MIRROR:-}"
if [ -z "$mirror" ]; then
  mirror="$(cat /etc/apt/sources.list.d/*.sources 2> /dev/null |
    sed -n 's/^URIs: *\([^ ]*debian\)$/\1/p' | head -n 1)"
fi
if [ -z "$mirror" ]; then
  mirror="$(cat /etc/apt/sources.list /etc/apt/sources.list.d/*.list 2> /dev/null |
    sed -n 's/^deb  *\([^ ]*debian\) .*/\1/p' | head -n 1)"
fi
[ -n "$mirror" ] || { echo "test-in-debian: no Debian mirror in /etc/apt; set VO_DEBIAN_MIRROR" >&2; exit 1; }

mounted=()
cleanup() {
  local i
  for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do
    umount -l "${mounted[i]}" 2> /dev/null || true
  done
}
trap cleanup EXIT INT TERM
bind() { # bind SOURCE TARGET [ro]
  mkdir -p "$2"
  mountpoint -q "$2" || {
    mount --bind "$1" "$2"
    mounted+=("$2")
    [ "${3:-}" != ro ] || mount -o remount,bind,ro "$2"
  }
}

start=$(date +%s)
if [ ! -f "$root/.variance-occlusion-ready" ]; then
  echo "test-in-debian: making the $suite chroot in $root from $mirror"
  rm -rf "$root"
  mkdir -p "$base"
  debootstrap --variant=minbase "$suite" "$root" "$mirror" > "$base/$suite-debootstrap.log" 2>&1 ||
    { tail -n 20 "$base/$suite-debootstrap.log"; exit 1; }
  # An unstable suite's Release file may have expired on a mirror.
  echo 'Acquire::Check-Valid-Until "false";' > "$root/etc/apt/apt.conf.d/99variance-occlusion"
  touch "$root/.variance-occlusion-ready"
fi
cp -L /etc/resolv.conf "$root/etc/resolv.conf"
for m in proc sys dev dev/pts; do
  bind "/$m" "$root/$m"
done
if [ -d "$source_dir/../shared" ]; then
  bind "$(cd "$source_dir/../shared" && pwd)" "$root/build/shared" ro
fi

mkdir -p "$root/build/src"
# By content, and stamped with the time of the copy: a file that differs
# from the chroot's copy is newer than what was built from it, whichever
# tree (a clone, the work tree) it came from.
(cd "$source_dir" && git ls-files -z --cached --others --exclude-standard) |
  rsync -rlpD --checksum --from0 --files-from=- "$source_dir/" "$root/build/src/"
# rsync --files-from deletes nothing: drop what is no longer in the tree.
(cd "$source_dir" && git ls-files --cached --others --exclude-standard | sort) > "$root/build/files.txt"
(cd "$root/build/src" && find . -type f -printf '%P\n' | sort) |
  comm -23 - "$root/build/files.txt" | (cd "$root/build/src" && xargs -r -d '\n' rm -f)
echo "test-in-debian: $suite ready after $(($(date +%s) - start)) s"

quoted=""
for argument in "$@"; do
  quoted+=" $(printf '%q' "$argument")"
done
chroot "$root" /usr/bin/env -i HOME=/root PATH=/usr/sbin:/usr/bin:/sbin:/bin LANG=C.UTF-8 \
  BUILD_DIR=/build/build CI="${CI:-}" \
  bash -c "cd /build/src && ${VO_CHROOT_COMMAND:-./scripts/run-tests.sh}$quoted"
echo "test-in-debian: $suite done in $(($(date +%s) - start)) s"
