#!/bin/sh
# SPDX-License-Identifier: BSD-3-Clause
# Evidence for issue 17 (not part of ./perch-dev test: it needs the Debian
# mirror and root): the .deb packages installed by apt into a clean Debian 12
# root made by debootstrap, and the installed programs run there against
# the HIL's pty flight controller, which runs outside the root (the host
# build's perch-hil-land), joined only by the pty and the frame socket.
#
#   sh cmake/package.sh                       # build-package/*.deb
#   cmake --build build --target perch-hil-land
#   sh cmake/try-debs-in-debian12.sh [ROOT]   # default /var/tmp/perch-deb/root
#   (PERCH_DEB_DIR=DIR takes the .deb files from DIR instead of build-package/)
#
# Steps: debootstrap --variant=minbase bookworm ROOT (with the mirror of
# /etc/apt/sources.list.d/debian.sources) when ROOT does not exist; apt-get
# install the three packages (apt resolves OpenCV, libapriltag, libserial,
# yaml-cpp from the mirror); --version of every program; perch-pad render;
# perch-companion doctor with no devices (fails, as it must); then
# perch-hil-land with the installed perch-companion run (chrooted) in the
# companion's place: a real-time landing; then the same with doctor.
set -eu
src=$(cd "$(dirname "$0")/.." && pwd)
root=${1:-/var/tmp/perch-deb/root}
mirror=$(sed -n 's/^URIs: *//p' /etc/apt/sources.list.d/debian.sources 2>/dev/null | head -n 1)
mirror=${mirror:-http://deb.debian.org/debian}
step() { printf '\n==> %s\n' "$*"; }

if [ ! -x "$root/bin/sh" ]; then
  step "debootstrap bookworm $root ($mirror)"
  debootstrap --variant=minbase bookworm "$root" "$mirror"
fi
mkdir -p "$root/tmp/debs"
debs=${PERCH_DEB_DIR:-$src/build-package}
rm -f "$root"/tmp/debs/*.deb
cp "$debs"/*.deb "$root/tmp/debs/"
mountpoint -q "$root/proc" || mount -t proc proc "$root/proc"
mountpoint -q "$root/dev" || mount --bind /dev "$root/dev"
mountpoint -q "$root/dev/pts" || mount --bind /dev/pts "$root/dev/pts"
cleanup() { umount "$root/dev/pts" "$root/dev" "$root/proc" 2>/dev/null || true; }
trap cleanup EXIT
in_root() { chroot "$root" "$@"; }

step "apt-get install the packages"
in_root sh -c 'apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends /tmp/debs/*.deb' | tail -n 3
in_root dpkg -l perch-companion perch-tools libperch-fw-dev | tail -n 3

step "installed programs"
for p in perch-companion perch-mission perch-mav perch-pad perch-modal perch-replay; do
  in_root "/usr/bin/$p" --version
done
in_root perch-pad render --pad /usr/share/perch/companion/pad_default.yaml -o /tmp/pad.pdf
in_root ls -l /tmp/pad.pdf
echo "perch-companion: $(in_root sh -c 'ldd /usr/bin/perch-companion | wc -l') libraries"

step "doctor with the shipped /etc/perch/companion.yaml and no devices (must fail)"
in_root perch-companion doctor --config /etc/perch/companion.yaml --log-dir /tmp --listen-s 1 || echo "doctor exit $?"

# The companion, installed in the root, in perch-hil-land's place: paths
# under the root are given to it without the root prefix.
work="$root/tmp/hil"
rm -rf "$work"; mkdir -p "$work"
wrap="$work/companion-in-root.sh"
run_hil() {  # command (run|doctor), extra options for it
  cmd=$1; shift
  cat >"$wrap" <<WRAP
#!/bin/sh
shift
for a in "\$@"; do
  shift
  case "\$a" in
    unix:$root*) a="unix:\${a#unix:$root}" ;;
    $root*) a="\${a#$root}" ;;
  esac
  set -- "\$@" "\$a"
done
exec chroot "$root" /usr/bin/perch-companion $cmd "\$@" $*
WRAP
  chmod +x "$wrap"
  "$src/build/bin/perch-hil-land" --scenario "$src/hil/scenarios/calm.yaml" --start-alt-m 3 \
    --companion "$wrap" --calib "$root/usr/share/perch/companion/c270_640x480.yaml" \
    --pad "$root/usr/share/perch/companion/pad_default.yaml" --work-dir "$work/$cmd" \
    --timeout-s 60 --quiet --json "$work/$cmd.json" || true
}
mkdir -p "$work/run" "$work/doctor"
step "perch-hil-land with the installed perch-companion run (in the root)"
run_hil run
tail -n 4 "$work/run/companion.log"
python3 -c "import json,sys; j=json.load(open('$work/run.json')); print('landed', j.get('landed'), 'error_m', j.get('landing_error_m'))" || cat "$work/run.json"

step "perch-hil-land with the installed perch-companion doctor (in the root)"
run_hil doctor --log-dir /tmp --listen-s 3 --camera-s 2 --rate-hz 30
cat "$work/doctor/companion.log"

# systemd-nspawn: boot the root's systemd and start, watch and stop the
# installed unit from a one-shot unit inside (the host's systemd is not
# needed: --register=no --keep-unit). The container has no camera, so run
# exits 2 each time and Restart=on-failure restarts it every 2 s; the
# journal shows the dynamic user, the restarts and the stop.
if command -v systemd-nspawn >/dev/null 2>&1 && [ -x "$root/lib/systemd/systemd" ]; then
  step "systemd-nspawn --boot: start and stop perch-companion.service"
  cleanup
  cat >"$root/root/nspawn-check.sh" <<'CHECK'
#!/bin/sh
out=/root/nspawn-result.txt
{
  echo "--- systemctl start perch-companion"
  systemctl start perch-companion; echo "start exit $?"
  sleep 7
  systemctl status --no-pager perch-companion | head -n 12
  echo "--- NRestarts=$(systemctl show -p NRestarts --value perch-companion)"
  systemctl stop perch-companion; echo "stop exit $?"
  echo "--- after stop: $(systemctl is-active perch-companion)"
  journalctl -u perch-companion --no-pager | tail -n 12
  echo "--- /var/log/perch:"; ls -l /var/log/ /var/log/perch/ 2>&1 | grep -i perch
  head -n 3 /var/log/perch/perch-companion-run.log
} >"$out" 2>&1
systemctl poweroff
CHECK
  chmod +x "$root/root/nspawn-check.sh"
  cat >"$root/etc/systemd/system/perch-nspawn-check.service" <<'UNIT'
[Unit]
Description=start, watch and stop perch-companion (evidence)
After=multi-user.target
[Service]
Type=oneshot
ExecStart=/root/nspawn-check.sh
[Install]
WantedBy=multi-user.target
UNIT
  ln -sf /etc/systemd/system/perch-nspawn-check.service \
    "$root/etc/systemd/system/multi-user.target.wants/perch-nspawn-check.service"
  rm -f "$root/root/nspawn-result.txt"
  timeout 120 systemd-nspawn -q --register=no --keep-unit --boot -D "$root" >"$work/nspawn.log" 2>&1 || true
  cat "$root/root/nspawn-result.txt" 2>/dev/null || { echo "nspawn did not boot:"; tail -n 20 "$work/nspawn.log"; }
fi
