#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Stands in for systemctl in a throw-away root where InstalledPackageIT pretends systemd runs
# (/run/systemd/system exists): records every call in /run/systemctl.log, one line each, and
# answers the queries deb-systemd-invoke makes before it starts a unit.
echo "$*" >> /run/systemctl.log
case " $* " in
*" --version "*) echo "systemd 252 (252.38-1~deb12u1)" ;;
*" is-enabled "*) echo enabled ;;
esac
exit 0
