#!/usr/bin/env bash
# Proves both README set-up commands on a pristine Debian 12: builds a minbase root with
# debootstrap, copies this checkout into it and, chrooted there with nothing of this
# machine's packages visible, runs
#   1. README command 2 verbatim (install, build, every test), then
#   2. README command 1 as far as a headless machine can: its install and build, the demo
#      drawn once without a display (run-demo.sh --headless), and the application started
#      on the demo under Xvfb, which must still be running after a while.
# Run as root: bash installer/check-fresh-debian12.sh   (CI's .ci/run does just this)
#
# Only the base root is cached (a tarball in $COALESCE_ROOT_CACHE, default
# /var/cache/coalesce-ci); the packages are installed afresh on every run. The chroot
# runs in private mount and PID namespaces: its /proc, /sys and /dev mounts exist only
# there and vanish with it on every exit path, and every process it started dies with
# it. The scratch folder is deleted only once nothing is mounted below it.
# Logs and the demo image go to build/fresh-root/ in this checkout.
set -euo pipefail

readonly TEST_COMMAND='bash installer/run-tests.sh'   # README set-up command 2
readonly SUITE=bookworm
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cache_dir="${COALESCE_ROOT_CACHE:-/var/cache/coalesce-ci}"
report_dir="$repo/build/fresh-root"

say() { printf '[fresh-root %(%H:%M:%S)T] %s\n' -1 "$*"; }
die() { say "error: $*" >&2; exit 1; }

[ "$(id -u)" = 0 ] || die "run as root (debootstrap, chroot and mounts need it)"
command -v git >/dev/null || die "git is needed to list the checkout's files"

# The Debian mirror this machine already uses for $SUITE (deb822 .sources or one-line
# sources.list entries); Debian's redirector when none is found.
debian_mirror() {
    local f
    for f in /etc/apt/sources.list.d/*.sources; do
        [ -f "$f" ] || continue
        awk -v suite="$SUITE" '
            /^[[:space:]]*$/ { if (uri != "" && ok) { print uri; exit } uri = ""; ok = 0; next }
            /^URIs:/   { uri = $2 }
            /^Suites:/ { for (i = 2; i <= NF; ++i) if ($i == suite) ok = 1 }
            END        { if (uri != "" && ok) print uri }' "$f"
    done
    for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
        [ -f "$f" ] || continue
        sed -E 's/\[[^]]*\]//' "$f" | awk -v suite="$SUITE" '$1 == "deb" && $3 == suite { print $2 }'
    done
    echo http://deb.debian.org/debian
}
mirror="$(debian_mirror | grep -v -e '-security' | head -n 1)"

if ! command -v debootstrap >/dev/null; then
    say "installing debootstrap on this machine"
    DEBIAN_FRONTEND=noninteractive apt-get update -q
    DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends debootstrap
fi

# Every scratch path lies below $work; mounts below it exist only inside the chroot's
# namespace, and this check makes sure before anything is deleted.
work="$(mktemp -d /var/tmp/coalesce-fresh-root.XXXXXX)"
mounted_below_work() {
    awk -v w="$work/" 'index($5, w) == 1 { found = 1 } END { exit !found }' /proc/self/mountinfo
}
cleanup() {
    if mounted_below_work; then
        say "something is still mounted below $work; it is left in place" >&2
    else
        rm -rf --one-file-system "$work"
    fi
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# Base root: debootstrap once, then reuse the tarball (keyed by suite and mirror).
mkdir -p "$cache_dir"
base_tar="$cache_dir/debian12-minbase-$(printf '%s' "$mirror" | md5sum | cut -c1-8).tar"
if [ ! -s "$base_tar" ]; then
    say "building a Debian 12 minbase root from $mirror (cached afterwards in $base_tar)"
    unshare --mount --propagation private \
        debootstrap --variant=minbase "$SUITE" "$work/base" "$mirror" >"$work/debootstrap.log" 2>&1 \
        || { tail -n 30 "$work/debootstrap.log" >&2; die "debootstrap failed"; }
    tar -C "$work/base" --numeric-owner -cf "$base_tar.part" .
    mv "$base_tar.part" "$base_tar"
    rm -rf --one-file-system "$work/base"
fi

root="$work/root"
mkdir -p "$root"
say "unpacking the base root"
tar -C "$root" --numeric-owner -xf "$base_tar"
cp -L /etc/resolv.conf "$root/etc/resolv.conf"

# The checkout as a fresh clone would have it plus uncommitted work: tracked files and
# untracked ones git does not ignore (so no build folder travels).
mkdir -p "$root/coalesce"
git -C "$repo" ls-files -z --cached --others --exclude-standard \
    | (cd "$repo" && tar --null --files-from=- --ignore-failed-read -cf -) \
    | tar -C "$root/coalesce" -xf -

cat >"$root/fresh-root-check.sh" <<SCRIPT
#!/bin/bash
set -euo pipefail
cd /coalesce
step() { printf '[fresh-root %(%H:%M:%S)T] %s\n' -1 "\$*"; }
step "README command 2: $TEST_COMMAND"
start=\$SECONDS
$TEST_COMMAND
step "command 2 passed in \$((SECONDS - start)) s"

step "README command 1, headless: bash installer/run-demo.sh --headless /tmp/demo.png"
bash installer/run-demo.sh --headless /tmp/demo.png
oiiotool --info --stats /tmp/demo.png | grep -q 'Constant: No' \
    || { echo "the demo image is missing or one flat colour" >&2; exit 1; }

step "README command 1's application on the demo under Xvfb for 30 s"
set +e
timeout 30 xvfb-run -a -s "-screen 0 1280x1024x24" build/app/coalesce resources/demo/traj.dump.gz
status=\$?
set -e
[ "\$status" = 124 ] || { echo "the application exited with status \$status within 30 s" >&2; exit 1; }
step "command 1 passed"
SCRIPT

# The chroot in its own mount and PID namespaces (see the header). Only /proc (this
# namespace's own), /sys and /dev come from the host; the environment is a clean one.
# --kill-child: if this script is stopped, killing unshare kills the namespace's first
# process, and with it every process in the namespace. unshare ignores INT and TERM while
# it waits for its child, hence KILL.
say "entering the pristine root"
unshare --mount --pid --fork --kill-child --propagation private bash -c '
    set -e
    root="$1"
    mount -t proc proc "$root/proc"
    mount --rbind /sys "$root/sys"
    mount --rbind /dev "$root/dev"
    exec chroot "$root" /usr/bin/env -i HOME=/root LANG=C.UTF-8 TERM=dumb CI="${CI:-}" \
        PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
        /bin/bash /fresh-root-check.sh
' fresh-root "$root" &
chroot_pid=$!
trap 'kill -KILL "$chroot_pid" 2>/dev/null; wait "$chroot_pid"; exit 130' INT TERM
status=0
wait "$chroot_pid" || status=$?

mkdir -p "$report_dir"
[ -f "$root/tmp/demo.png" ] && cp "$root/tmp/demo.png" "$report_dir/demo.png"
if [ -d "$root/coalesce/build/Testing/Temporary" ]; then
    cp "$root/coalesce/build/Testing/Temporary/LastTest.log" "$report_dir/" 2>/dev/null || true
fi
grep '^Package:' "$root/var/lib/dpkg/status" | cut -d' ' -f2 | sort >"$report_dir/packages.txt"
say "the root ended with $(wc -l <"$report_dir/packages.txt") packages; their list, the demo image and the test log are in $report_dir"
[ "$status" = 0 ] || die "the pristine-root check failed (status $status)"
say "both README commands passed in a pristine Debian 12 root"
