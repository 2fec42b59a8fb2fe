#!/usr/bin/env bash
# What `cmake --install` gives, used as a user would (CTest install.*; docs/extending.md):
#   tree       the headers, libraries, command, models, worlds, CMake package, pkg-config file;
#   command    the installed pfnav runs a mission from another folder, on its own data, and still
#              does once the whole tree is moved elsewhere;
#   example    examples/custom-activity builds with find_package(pfnav) and its mission, with its
#              own activities and robot, succeeds;
#   pkgconfig  a program compiled and linked with `pkg-config --cflags --libs --static pfnav` runs.
# Usage: install_test.sh BUILD_DIR SOURCE_DIR CASE
set -euo pipefail
build=$1 source=$2 case=$3
work=$(mktemp -d "${TMPDIR:-/tmp}/pfnav-install.XXXXXX")
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" >"$work/install.log"
fail() { echo "install.$case: $*" >&2; exit 1; }
unset PFNAV_DATA_DIR
case $case in
  tree)
    for f in bin/pfnav include/pfnav/supervisor/activity_registry.hpp include/pfnav_link.h \
             lib/libpfnav_supervisor.a lib/libpfnav_link_c.a share/pfnav/models/mission-robust.yaml \
             share/pfnav/worlds/config1.yaml lib/cmake/pfnav/pfnavConfig.cmake \
             lib/cmake/pfnav/pfnavConfigVersion.cmake lib/pkgconfig/pfnav.pc; do
      [ -e "$prefix/$f" ] || fail "the install tree lacks $f"
    done
    # Nothing of the source or build tree is named in what was installed for users to read.
    if grep -rl -- "$source" "$prefix/lib/cmake" "$prefix/lib/pkgconfig" "$prefix/share"; then
      fail "an installed file names the source tree $source"
    fi
    ;;
  command)
    cd "$work"
    "$prefix/bin/pfnav" run --world config1 --seed 3 --json >run.json || true
    grep -q '"outcome"' run.json || fail "the installed pfnav ran no mission: $(cat run.json)"
    mv "$prefix" "$work/moved"
    "$work/moved/bin/pfnav" run --world u-trap --mission robust --seed 4 --json >moved.json || true
    grep -q '"outcome"' moved.json || fail "a moved install tree ran no mission"
    "$work/moved/bin/pfnav" mission activities | grep -q '^walk_to_goal' ||
      fail "pfnav mission activities lists no walk_to_goal"
    # With the data folder gone the error says where it looked, and the exit code is 2.
    mv "$work/moved/share/pfnav" "$work/data-elsewhere"
    set +e
    "$work/moved/bin/pfnav" run --world config1 >out.txt 2>err.txt
    code=$?
    set -e
    [ "$code" -eq 2 ] || fail "without its data pfnav exited $code, not 2"
    grep -q "PFNAV_DATA_DIR" err.txt || fail "the error does not say how to point at the data"
    PFNAV_DATA_DIR=$work/data-elsewhere "$work/moved/bin/pfnav" run --world config1 --json \
      >env.json || true
    grep -q '"outcome"' env.json || fail "PFNAV_DATA_DIR did not lead pfnav to its data"
    ;;
  example)
    cmake -S "$source/examples/custom-activity" -B "$work/example" -DCMAKE_PREFIX_PATH="$prefix" \
      -DCMAKE_BUILD_TYPE=Release >"$work/configure.log" || { cat "$work/configure.log"; fail "configure"; }
    cmake --build "$work/example" -j 2 >"$work/build.log" || { cat "$work/build.log"; fail "build"; }
    "$work/example/custom-activity" | tee "$work/example.out"
    grep -q "^beep$" "$work/example.out" || fail "the custom activity did not run"
    grep -q "^target_knocked_down" "$work/example.out" || fail "the mission did not end in done"
    ;;
  pkgconfig)
    mv "$prefix" "$work/moved"
    cat >"$work/main.cpp" <<'CPP'
#include <cstdio>
#include <pfnav/supervisor/activity_registry.hpp>
int main() {
  const auto& r = pfnav::supervisor::shipped_activities();
  std::printf("%zu activities\n", r.entries().size());
  return r.find("search") ? 0 : 1;
}
CPP
    export PKG_CONFIG_PATH=$work/moved/lib/pkgconfig
    # shellcheck disable=SC2046
    c++ -o "$work/pc-program" "$work/main.cpp" $(pkg-config --cflags --libs --static pfnav) ||
      fail "a program did not build with pkg-config's flags"
    "$work/pc-program" | grep -q "activities" || fail "the pkg-config program did not run"
    ;;
  *) fail "unknown case" ;;
esac
echo "install.$case: ok"
