#!/usr/bin/env bash
# The newcomer's path, measured: a fresh Debian 12 (bookworm) chroot with only git, make and
# ca-certificates, the repository cloned alone, then `make test && make report` as root.
# Writes the times and outcomes to docs/measured/timings.json (README.md's "How long it
# takes" reads them) and copies the logs beside it.
#
# usage (as root, on a Debian machine with debootstrap, network to deb.debian.org):
#   tools/fresh-chroot-run.sh [CHROOT_DIR]        (default /var/tmp/rotcheck-bookworm)
#   tools/fresh-chroot-run.sh --record CHROOT_DIR  only record the results of an earlier run
# NOTE="..." is recorded with the times (say what else the machine was doing).
# The chroot is kept (delete it with: umount -R CHROOT_DIR/sys/fs/cgroup; umount CHROOT_DIR/{proc,sys,dev/pts,dev,src}; rm -rf CHROOT_DIR).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
record_only=0
if [ "${1:-}" = "--record" ]; then record_only=1; shift; fi
C=${1:-/var/tmp/rotcheck-bookworm}
out="$here/docs/measured"

if [ $record_only = 0 ]; then
  [ "$(id -u)" = 0 ] || { echo "fresh-chroot-run: run as root (debootstrap, chroot)" >&2; exit 2; }
  command -v debootstrap >/dev/null || apt-get install -y --no-install-recommends debootstrap
  [ -x "$C/bin/bash" ] || debootstrap --variant=minbase bookworm "$C" http://deb.debian.org/debian
  cp /etc/resolv.conf "$C/etc/resolv.conf"
  mountpoint -q "$C/proc" || mount -t proc proc "$C/proc"
  mountpoint -q "$C/sys" || mount -t sysfs sys "$C/sys"
  # slurmd (the cluster test) needs the cgroup file system a booted machine has mounted.
  mountpoint -q "$C/sys/fs/cgroup" || mount --rbind /sys/fs/cgroup "$C/sys/fs/cgroup"
  mountpoint -q "$C/dev" || mount --bind /dev "$C/dev"
  mountpoint -q "$C/dev/pts" || mount --bind /dev/pts "$C/dev/pts"
  mkdir -p "$C/src"
  mountpoint -q "$C/src" || mount --bind "$here" "$C/src"
  chroot "$C" bash -c 'apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends git make ca-certificates'
  chroot "$C" bash -c 'cd /root && rm -rf rotcheck && git clone -q /src rotcheck && cd rotcheck && git rev-parse --short HEAD > /root/commit.txt &&
    export DEBIAN_FRONTEND=noninteractive; s=$(date +%s); make test > /root/make-test.log 2>&1; echo "make test rc=$? in $(( $(date +%s) - s )) s" > /root/times.txt;
    s=$(date +%s); make report > /root/make-report.log 2>&1; echo "make report rc=$? in $(( $(date +%s) - s )) s" >> /root/times.txt'
fi

# Record: the two lines of times.txt, the test count and skips from make test's log.
t="$C/root/times.txt"
[ -f "$t" ] || { echo "fresh-chroot-run: no $t (has the run finished?)" >&2; exit 1; }
read_line() { sed -n "s/^$1 rc=\([0-9]*\) in \([0-9]*\) s$/\\$2/p" "$t"; }
test_rc=$(read_line "make test" 1); test_s=$(read_line "make test" 2)
report_rc=$(read_line "make report" 1); report_s=$(read_line "make report" 2)
log="$C/root/make-test.log"
summary=$(grep -E '^[0-9]+% tests passed, [0-9]+ tests failed out of [0-9]+' "$log" | tail -1 || true)
total=$(echo "$summary" | sed -n 's/.* out of \([0-9]*\)$/\1/p')
failed=$(echo "$summary" | sed -n 's/.*passed, \([0-9]*\) tests failed.*/\1/p')
skipped=$(sed -n 's/^== Skipped tests: \([0-9]*\), by reason$/\1/p' "$log" | tail -1)
ctest_s=$(sed -n 's/^Total Test time (real) = *\([0-9.]*\) sec$/\1/p' "$log" | tail -1)
mkdir -p "$out"
cat > "$out/timings.json.tmp" <<JSON
{
  "what": "a fresh Debian 12 chroot (debootstrap --variant=minbase bookworm, then git, make, ca-certificates), the repository cloned alone, make test then make report, as root",
  "recorded_utc": "$(date -u +%Y-%m-%dT%H:%M:%SZ)",
  "finished_utc": "$(date -u -r "$t" +%Y-%m-%dT%H:%M:%SZ)",
  "commit": "$(cat "$C/root/commit.txt" 2>/dev/null || git -C "$C/root/rotcheck" rev-parse --short HEAD 2>/dev/null || echo unknown)",
  "note": "${NOTE:-none}",
  "machine": {"cpu": "$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1)", "logical_cpus": $(nproc)},
  "make_test": {"exit_status": ${test_rc:-null}, "seconds": ${test_s:-null}, "minutes": $(awk "BEGIN{printf \"%.0f\", ${test_s:-0}/60}"),
                "tests": ${total:-null}, "failed": ${failed:-null}, "skipped": ${skipped:-0}, "ctest_seconds": ${ctest_s:-null}},
  "make_report": {"exit_status": ${report_rc:-null}, "seconds": ${report_s:-null}, "minutes": $(awk "BEGIN{printf \"%.0f\", ${report_s:-0}/60}")}
}
JSON
mv "$out/timings.json.tmp" "$out/timings.json"
grep -A4 "^== Skipped tests" "$log" > "$out/skips.txt" || true
echo "fresh-chroot-run: recorded $out/timings.json"; cat "$out/timings.json"
