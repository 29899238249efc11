#!/bin/sh
# make consumer-test: tests/consumer/main.c built against walkmech every way a user takes, each
# run (it checks two hand values): find_package after `make install` into a DESTDIR and after
# `cmake --install`, add_subdirectory, FetchContent from a clone of this repository (its
# committed HEAD), pkg-config; then `make uninstall` leaves nothing behind. Ends with
# "N passed, M failed". Needs cmake, pkg-config and git.
set -u
root=$(pwd)
d=$root/build/consumer
rm -rf "$d"
mkdir -p "$d"
pass=0
fail=0
ok() { # $1 = what, $2 = log
    if [ "$(tail -n 1 "$2")" = "consumer ok" ]; then pass=$((pass + 1)); echo "consumer $1: ok"
    else fail=$((fail + 1)); echo "consumer $1: FAILED"; tail -n 20 "$2"; fi
}
build_run() { # $1 = what, $2 = build dir, then cmake arguments
    what=$1 b=$2
    shift 2
    { cmake -S "$root/tests/consumer" -B "$b" "$@" && cmake --build "$b" && "$b/consumer"; } >"$b.log" 2>&1
    ok "$what" "$b.log"
}
stage=$d/stage
make -s -C "$root" install DESTDIR="$stage" PREFIX=/usr/local >"$d/install.log" 2>&1
build_run "find_package (make install)" "$d/find" -DWALKMECH_HOW=find -DCMAKE_PREFIX_PATH="$stage/usr/local"
{ cmake -S "$root" -B "$d/lib" -DCMAKE_INSTALL_PREFIX="$d/cmstage" && cmake --install "$d/lib"; } >"$d/cminstall.log" 2>&1
build_run "find_package (cmake --install)" "$d/find2" -DWALKMECH_HOW=find -DCMAKE_PREFIX_PATH="$d/cmstage"
build_run "add_subdirectory" "$d/subdir" -DWALKMECH_HOW=subdir -DWALKMECH_SOURCE="$root"
build_run "FetchContent" "$d/fetch" -DWALKMECH_HOW=fetch -DWALKMECH_GIT="$root"
# pkg-config on the DESTDIR copy: its prefix is where it would be installed
{ flags=$(PKG_CONFIG_PATH="$stage/usr/local/share/pkgconfig" \
          pkg-config --define-variable=prefix="$stage/usr/local" --cflags --libs walkmech) &&
  ${CC:-cc} -std=c99 "$root/tests/consumer/main.c" $flags -o "$d/pc_consumer" && "$d/pc_consumer"; } >"$d/pc.log" 2>&1
ok "pkg-config" "$d/pc.log"
# both installs hold the same files; uninstall removes every one
(cd "$stage/usr/local" && find . -type f | sort) >"$d/make_files.txt"
(cd "$d/cmstage" && find . -type f | sort) >"$d/cmake_files.txt"
if cmp -s "$d/make_files.txt" "$d/cmake_files.txt"; then pass=$((pass + 1)); echo "consumer install layouts: same files"
else fail=$((fail + 1)); echo "consumer install layouts differ:"; diff "$d/make_files.txt" "$d/cmake_files.txt"; fi
make -s -C "$root" uninstall DESTDIR="$stage" PREFIX=/usr/local >>"$d/install.log" 2>&1
if [ -z "$(find "$stage" -type f)" ]; then pass=$((pass + 1)); echo "consumer uninstall: nothing left"
else fail=$((fail + 1)); echo "consumer uninstall left:"; find "$stage" -type f; fi
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
