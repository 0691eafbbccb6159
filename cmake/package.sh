#!/bin/sh
# SPDX-License-Identifier: BSD-3-Clause
# Builds the Debian packages perch-companion, perch-tools and libperch-fw-dev
# into build-package/ (packaging/CMakeLists.txt says what each holds) and
# runs lintian on them when it is installed.
#
#   sh cmake/package.sh            build, cpack, lintian
#
# The package preset compiles with Debian's build flags (dpkg-buildflags:
# -O2, stack protector, _FORTIFY_SOURCE, relro/now) and PIE, and compiles
# the default data folder in as /usr/share/perch/companion. Not part of
# ./perch-dev test (a second full build of the programs); the install tree
# and the units are tested there by cmake/test-packaging.sh instead.
set -eu
cd "$(dirname "$0")/.."
if command -v dpkg-buildflags >/dev/null 2>&1; then
  CFLAGS="$(dpkg-buildflags --get CFLAGS | sed "s/^-g //") $(dpkg-buildflags --get CPPFLAGS)"
  CXXFLAGS="$(dpkg-buildflags --get CXXFLAGS | sed "s/^-g //") $(dpkg-buildflags --get CPPFLAGS)"
  LDFLAGS="$(dpkg-buildflags --get LDFLAGS) -Wl,-z,now"
  export CFLAGS CXXFLAGS LDFLAGS
fi
cmake --preset package >/dev/null
cmake --build --preset package -j "${PERCH_JOBS:-$(nproc)}"
(cd build-package && cpack -G DEB >/dev/null)
ls -1 build-package/*.deb
if command -v lintian >/dev/null 2>&1; then
  # Informational: the remaining tags are listed in packaging/README.md.
  lintian --no-tag-display-limit build-package/*.deb || true
fi
