#!/usr/bin/env bash
# Installs what fmu-build's cross-built binaries need on a Debian machine, as root: for win64 (FMI 2.0)
# and x86_64-windows (FMI 3.0) mingw-w64's gcc (the linker; its binutils bring
# x86_64-w64-mingw32-objdump for the import/export tests) and Rust's x86_64-pc-windows-gnu standard
# library; for aarch64-linux (FMI 3.0) gcc-aarch64-linux-gnu and libc6-dev-arm64-cross (the linker
# and glibc) and Rust's aarch64-unknown-linux-gnu standard library; with --wine also what the
# cross-platform host test (tests/python/test_windows_host.py) runs on: Debian's wine64 for win64
# and qemu-user (qemu-aarch64) for aarch64 Linux. Quick and changes nothing when all is there.
# Called by tests/setup_env.sh (and with --wine by tests/run_all.sh); FMU_BUILD_LINUX64_ONLY=1 skips it.
set -euo pipefail
TARGETS=(x86_64-pc-windows-gnu aarch64-unknown-linux-gnu)
with_wine=0
[ "${1:-}" = "--wine" ] && with_wine=1

wine_found() { command -v wine64 >/dev/null || [ -x /usr/lib/wine/wine64 ]; }

packages=()
command -v x86_64-w64-mingw32-gcc >/dev/null || packages+=(gcc-mingw-w64-x86-64)
command -v aarch64-linux-gnu-gcc >/dev/null || packages+=(gcc-aarch64-linux-gnu)
# its C library and start files (a Recommends of gcc-aarch64-linux-gnu, which --no-install-recommends leaves out)
[ -e /usr/aarch64-linux-gnu/lib/crti.o ] || packages+=(libc6-dev-arm64-cross)
if [ "$with_wine" = 1 ]; then
  wine_found || packages+=(wine64)
  command -v qemu-aarch64 >/dev/null || packages+=(qemu-user)
fi
if [ "${#packages[@]}" -gt 0 ]; then
  if [ "$(id -u)" != 0 ] || ! command -v apt-get >/dev/null; then
    echo "setup_cross: missing ${packages[*]}; install them (Debian: apt-get install ${packages[*]}) or build linux64 only with FMU_BUILD_LINUX64_ONLY=1" >&2
    exit 1
  fi
  echo "setup_cross: installing ${packages[*]}"
  start=$SECONDS
  apt-get update -q >/dev/null
  DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${packages[@]}" >/dev/null
  echo "setup_cross: installed in $((SECONDS - start)) s"
fi

for target in "${TARGETS[@]}"; do
  libdir="$(rustc --print target-libdir --target "$target" 2>/dev/null || true)"
  if ! compgen -G "$libdir/libstd-*" >/dev/null; then
    if ! command -v rustup >/dev/null; then
      echo "setup_cross: the Rust standard library for $target is missing and there is no rustup to add it" >&2
      exit 1
    fi
    echo "setup_cross: rustup target add $target"
    rustup target add "$target"
  fi
done
