#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# A throw-away copy of this system for the package tests (InstalledPackageIT, via ThrowawayRoot).
# Run as root inside its own mount namespace (`unshare --mount --propagation private sh THIS DIR`),
# so none of these mounts is ever seen outside it. DIR gets a tmpfs holding an overlay whose lower
# layer is / (read, never written) and whose upper layer takes every write: `dpkg -i`, adduser,
# the service's files. Prints "ready DIR/root", then holds the mounts until its standard input
# closes (the test closing it, or the test JVM dying), unmounts and exits; the namespace and
# everything written vanish with it.
set -eu
dir=$1
mount -t tmpfs -o size=1g,mode=0700 glovearm-throwaway "$dir"
mkdir "$dir/upper" "$dir/work" "$dir/root"
# The upper layer sits on a tmpfs of its own: in memory, not inside the lower layer (where it would
# show up in its own overlay), and gone with this namespace even if the unmounting below never runs.
mount -t overlay glovearm-throwaway -o "lowerdir=/,upperdir=$dir/upper,workdir=$dir/work" "$dir/root"
root=$dir/root
mount -t proc proc "$root/proc"
mount --rbind /dev "$root/dev"
mount --rbind /sys "$root/sys"
# A fresh /tmp, as the units' PrivateTmp=yes gives the service.
mount -t tmpfs -o mode=1777 tmpfs "$root/tmp"
echo "ready $root"
cat >/dev/null
umount -R "$root"
umount "$dir"
