#!/usr/bin/env bash
# tools/catch2_3_glm_1.sh: the reference build and every test against Catch2 3.7.1 and
# GLM 1.0.1, built from Debian's own source packages (the README promises both; Debian 12
# ships Catch2 2.13 and GLM 0.9.9). Run as root (apt-get reads its scratch lists as root).
#
#  1. A scratch apt configuration under build/upstream/apt with deb-src lines for Debian 13
#     "trixie" (Catch2 3.7.1) and "sid" (GLM 1.0.1), on the mirror this machine's own apt
#     sources name; apt-get source --download-only fetches the two source packages (their
#     checksums are verified against the signed Release files).
#  2. Both are built and installed into build/upstream/prefix (Catch2 without its tests,
#     GLM headers only); a stamp file skips this step when the prefix is already there.
#  3. The catch2-3 preset (build/catch2-3: reference solutions, -Werror, no typical-mistake
#     programs) is configured against that prefix, built and tested: cmake --workflow.
# Nothing is cached outside build/, and nothing of Catch2 or GLM enters the repository.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
up="$root/build/upstream"
prefix="$up/prefix"
catch2_version=3.7.1
glm_version=1.0.1
stamp="$prefix/.intersect-catch2-$catch2_version-glm-$glm_version"

fail() { echo "catch2_3_glm_1: $*" >&2; exit 1; }

# The Debian mirror of this machine's apt sources: deb822 files (URIs:) or sources.list lines.
debian_mirror() {
  local uri
  uri=$(grep -hs '^URIs:' /etc/apt/sources.list.d/*.sources | awk '{print $2}' | grep -v security | head -n 1 || true)
  if [ -z "$uri" ]; then
    uri=$(grep -hs '^deb ' /etc/apt/sources.list /etc/apt/sources.list.d/*.list |
          awk '{for (i = 2; i <= NF; i++) if ($i ~ /^[a-z]+:\/\//) {print $i; exit}}' | grep -v security | head -n 1 || true)
  fi
  [ -n "$uri" ] || fail "no Debian mirror in /etc/apt/sources.list or /etc/apt/sources.list.d; expected a 'deb' source"
  echo "$uri"
}

if [ ! -f "$stamp" ]; then
  command -v apt-get >/dev/null || fail "apt-get not found; expected a Debian or Ubuntu machine (or build Catch2 3 and GLM 1.0 yourself, README 'Contributing')"
  mirror=$(debian_mirror)
  apt="$up/apt"
  rm -rf "$up"
  mkdir -p "$apt/lists/partial" "$apt/cache/archives/partial" "$apt/sources.list.d" "$up/src"
  printf 'deb-src %s trixie main\ndeb-src %s sid main\n' "$mirror" "$mirror" >"$apt/sources.list"
  options=(-o "Dir::Etc::SourceList=$apt/sources.list" -o "Dir::Etc::SourceParts=$apt/sources.list.d"
           -o "Dir::State::Lists=$apt/lists" -o "Dir::Cache=$apt/cache" -o "APT::Sandbox::User=root"
           -o "Debug::NoLocking=1")
  echo "catch2_3_glm_1: source packages from $mirror (trixie: catch2, sid: glm)"
  apt-get -qq "${options[@]}" update
  (cd "$up/src" && apt-get -qq "${options[@]}" source --download-only catch2/trixie glm/sid)
  catch2_tar=$(ls "$up/src"/catch2_"$catch2_version".orig.tar.* 2>/dev/null | head -n 1 || true)
  glm_tar=$(ls "$up/src"/glm_"$glm_version"*.orig.tar.* 2>/dev/null | head -n 1 || true)
  [ -n "$catch2_tar" ] || fail "Debian's catch2 source is not version $catch2_version any more: $(ls "$up/src")"
  [ -n "$glm_tar" ] || fail "Debian's glm source is not version $glm_version any more: $(ls "$up/src")"
  mkdir -p "$up/src/catch2" "$up/src/glm"
  tar -xf "$catch2_tar" -C "$up/src/catch2" --strip-components=1
  tar -xf "$glm_tar" -C "$up/src/glm" --strip-components=1

  echo "catch2_3_glm_1: building Catch2 $catch2_version and GLM $glm_version into $prefix"
  cmake -S "$up/src/catch2" -B "$up/build/catch2" -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF \
        -DCATCH_INSTALL_DOCS=OFF -DCATCH_INSTALL_EXTRAS=ON -DCMAKE_INSTALL_PREFIX="$prefix" \
        -DCATCH_CONFIG_CONSOLE_WIDTH=120 >/dev/null  # as cmake/RtTests.cmake: messages unbroken
  cmake --build "$up/build/catch2" -j 2 >/dev/null
  cmake --install "$up/build/catch2" >/dev/null
  cmake -S "$up/src/glm" -B "$up/build/glm" -DGLM_BUILD_TESTS=OFF -DGLM_BUILD_LIBRARY=OFF \
        -DGLM_BUILD_INSTALL=ON -DCMAKE_INSTALL_PREFIX="$prefix" >/dev/null
  cmake --build "$up/build/glm" -j 2 >/dev/null
  cmake --install "$up/build/glm" >/dev/null
  touch "$stamp"
fi

cd "$root"
# The configure step prints the versions find_package found; make sure they are these.
configure_log=$(cmake --preset catch2-3)
grep -q "intersect: Catch2 $catch2_version" <<<"$configure_log" ||
  fail "the catch2-3 build did not find Catch2 $catch2_version in $prefix: $(grep 'intersect:' <<<"$configure_log")"
grep -q "intersect: GLM $glm_version" <<<"$configure_log" ||
  fail "the catch2-3 build did not find GLM $glm_version in $prefix: $(grep 'intersect:' <<<"$configure_log")"
grep 'intersect:' <<<"$configure_log"
cmake --build --preset catch2-3
ctest --preset catch2-3
