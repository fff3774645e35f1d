#!/usr/bin/env bash
# Build LIGGGHTS-PUBLIC 3.8.0 from Debian's source package, with MPI and the
# superquadric option, plus curvdem's contact model (`normal_model curvdem`).
#
# Idempotent and cached: everything lives under $CURVDEM_LIGGGHTS_CACHE
# (default: <repo>/target/liggghts-src, outside git). A second run only
# re-copies the glue header and re-runs `make` (which is a no-op if nothing
# changed). No LIGGGHTS source is ever copied into the repository.
#
# Steps:
#  1. deb-src entry for the running Debian suite (added if missing),
#  2. `apt-get source --download-only liggghts` -> liggghts_3.8.0+repack1.orig.tar.xz
#     (the Debian diff may 404; it is not needed), unpacked into the cache,
#  3. build deps from Debian: libopenmpi-dev, libboost-dev (superquadrics need
#     a beta function: std::beta from C++17 is detected first, boost otherwise),
#  4. curvdem's C ABI static library (cargo build -p curvdem-capi --release),
#  5. fixes to the cached sources for GNU make >= 4.3, GCC >= 11 and VTK off
#     (see there), src/MAKE/Makefile.user with USE_MPI=ON, USE_SUPERQUADRICS=ON
#     (which defines SUPERQUADRIC_ACTIVE_FLAG and NONSPHERICAL_ACTIVE_FLAG), VTK off,
#  6. copies capi/examples/liggghts_curvdem/normal_model_curvdem.h into src/ and
#     writes a contact-model whitelist (only the combinations used),
#  7. `make -k auto` -> src/lmp_auto, prints the wall-clock build time,
#  8. smoke test: the upstream superquadric tutorial on 1 and 2 MPI ranks.
#
# Measured: ~44 min for a clean build on a loaded 2-core machine (make -j2,
# nice -n 19); see reference/liggghts-source/README.md. Not part of .ci/run.
#
# Env: CURVDEM_LIGGGHTS_CACHE (cache dir), JOBS (make -j, default 2),
#      NICE (nice level for the compile, default 19), CURVDEM_NO_GLUE=1 to build
#      stock LIGGGHTS without curvdem's model, CURVDEM_FULL_MODELS=1 for the stock
#      contact-model list, CURVDEM_NO_SMOKE=1 to skip the smoke test.
set -euo pipefail

REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
CACHE="${CURVDEM_LIGGGHTS_CACHE:-$REPO/target/liggghts-src}"
JOBS="${JOBS:-2}"
NICE="${NICE:-19}"
VERSION="3.8.0+repack1"
TARBALL="liggghts_${VERSION}.orig.tar.xz"
SRCDIR="$CACHE/LIGGGHTS-PUBLIC-3.8.0"
GLUE_DIR="$REPO/capi/examples/liggghts_curvdem"

log() { printf '[liggghts_from_source] %s\n' "$*" >&2; }
die() { log "error: $*"; exit 1; }

SUDO=""
if [ "$(id -u)" != 0 ]; then SUDO="sudo"; fi

mkdir -p "$CACHE"

# 1. deb-src entry -----------------------------------------------------------
SUITE="$(. /etc/os-release && echo "${VERSION_CODENAME:-}")"
[ -n "$SUITE" ] || die "cannot read VERSION_CODENAME from /etc/os-release (Debian required)"
if ! grep -rqs '^Types:.*deb-src' /etc/apt/sources.list.d/ \
   && ! grep -qs '^deb-src' /etc/apt/sources.list; then
    log "adding deb-src entry for $SUITE"
    $SUDO tee /etc/apt/sources.list.d/debian-src.sources >/dev/null <<EOF
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: $SUITE
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
EOF
    $SUDO apt-get update
fi

# 2. upstream tarball ---------------------------------------------------------
if [ ! -f "$CACHE/$TARBALL" ]; then
    log "downloading $TARBALL (apt-get source --download-only)"
    # The Debian diff may 404 on the mirror; only the orig tarball is needed.
    (cd "$CACHE" && apt-get source --download-only "liggghts=3.8.0+repack1-9" || true)
    [ -f "$CACHE/$TARBALL" ] || die "$TARBALL was not downloaded into $CACHE"
fi
if [ ! -d "$SRCDIR/src" ]; then
    log "unpacking $TARBALL"
    tar -C "$CACHE" -xJf "$CACHE/$TARBALL"
    [ -d "$SRCDIR/src" ] || die "unexpected tarball layout: $SRCDIR/src missing"
fi

# 3. build dependencies -------------------------------------------------------
need=()
dpkg -s libopenmpi-dev >/dev/null 2>&1 || need+=(libopenmpi-dev)
command -v mpirun >/dev/null || need+=(openmpi-bin)
[ -f /usr/include/boost/math/special_functions/beta.hpp ] || need+=(libboost-dev)
command -v make >/dev/null || need+=(make)
command -v g++ >/dev/null || need+=(g++)
if [ ${#need[@]} -gt 0 ]; then
    log "installing build deps: ${need[*]}"
    $SUDO apt-get install -y --no-install-recommends "${need[@]}"
fi

# 4. curvdem C ABI ------------------------------------------------------------
CAPI_LIB="$REPO/target/release/libcurvdem_c.a"
if [ "${CURVDEM_NO_GLUE:-0}" != 1 ]; then
    log "building curvdem C ABI (cargo build -p curvdem-capi --release)"
    (cd "$REPO" && nice -n "$NICE" cargo build -q -p curvdem-capi --release)
    [ -f "$CAPI_LIB" ] || die "expected $CAPI_LIB after cargo build"
fi

# 5. Makefile.auto fix for GNU make >= 4.3 and Makefile.user -----------------
# Makefile.auto writes its probe programs with $(shell echo '\#include ...').
# Since GNU make 4.3 a backslash before '#' inside a function call is kept, so
# the probes contain '\#include', the MPI probe reports "MPICH" for OpenMPI and
# the link test (with -lmpich) fails. All 28 '\#' in Makefile.auto are in
# $(shell ...) calls; the cached copy (never the repository) gets plain '#'.
# Three more fixes to the cached sources (never the repository) that Debian's own
# patch set (not downloadable) would otherwise supply:
#  - utils.h int_to_string static_casts `std::ostringstream() << a` to
#    std::ostringstream&; with libstdc++ >= 11 that expression is an rvalue
#    ostringstream and the cast is ill-formed (GCC 12: "invalid static_cast");
#  - dump_mesh_vtk.{h,cpp} use VTK without the LAMMPS_VTK guard every other
#    VTK source has; with USE_VTK=OFF they are moved to src.disabled/.
UT="$SRCDIR/src/utils.h"
if grep -q 'static_cast< std::ostringstream & >' "$UT"; then
    log "patching int_to_string in the cached utils.h (libstdc++ >= 11)"
    [ -f "$UT.orig" ] || cp "$UT" "$UT.orig"
    sed -i 's|return static_cast< std::ostringstream & >(( std::ostringstream() << std::dec << a ) ).str();|std::ostringstream s; s << std::dec << a; return s.str();|' "$UT"
fi
#  - finish.cpp compares the pointer numneigh with "> 0" (an error since GCC 11);
#    the intended test is "not NULL".
FI="$SRCDIR/src/finish.cpp"
if grep -q 'lists\[m\]->numneigh > 0' "$FI"; then
    log "patching numneigh > 0 in the cached finish.cpp (GCC >= 11)"
    [ -f "$FI.orig" ] || cp "$FI" "$FI.orig"
    sed -i 's/lists\[m\]->numneigh > 0/lists[m]->numneigh != NULL/' "$FI"
fi
mkdir -p "$SRCDIR/src.disabled"
for f in dump_mesh_vtk.h dump_mesh_vtk.cpp; do
    if [ -f "$SRCDIR/src/$f" ]; then mv "$SRCDIR/src/$f" "$SRCDIR/src.disabled/$f"; fi
done

MA="$SRCDIR/src/MAKE/Makefile.auto"
if grep -q '\\#' "$MA" && make --version | head -1 | \
   awk '{split($3, v, "."); exit !(v[1] > 4 || (v[1] == 4 && v[2] >= 3))}'; then
    log "patching \\# -> # in the cached Makefile.auto (GNU make >= 4.3)"
    [ -f "$MA.orig" ] || cp "$MA" "$MA.orig"
    sed -i 's/\\#/#/g' "$MA"
fi

MK="$SRCDIR/src/MAKE/Makefile.user"
{
    echo '# written by curvdem scripts/liggghts_from_source.sh'
    echo 'USE_MPI = "ON"'
    echo 'USE_CATALYST = "OFF"'
    echo 'USE_VTK = "OFF"'
    echo 'USE_SUPERQUADRICS = "ON"'
    echo 'USE_JPG = "OFF"'
    echo 'USE_FPIC = "ON"'
    echo 'USE_DEBUG = "OFF"'
    echo 'USE_PROFILE = "OFF"'
    echo 'USE_CONVEX = "OFF"'
    echo 'USE_GZIP = "OFF"'
    echo 'USE_XDR = "OFF"'
    echo 'USE_MFEM = "OFF"'
    echo 'BUILD_LIBRARIES = "NONE"'
    echo 'MAKEFILE_USER_VERSION = "1.4"'
    # Without any -L, Makefile.auto's rpath rule links with an empty "-Wl," argument
    # ("ld: cannot find : No such file"); name the MPI library directory.
    echo "MPI_LIB_USR = $(mpicxx --showme:libdirs 2>/dev/null | awk '{print $1}')"
    if [ "${CURVDEM_NO_GLUE:-0}" != 1 ]; then
        # Makefile.auto has no EXTRA_*_USR hooks: LMP_INC is appended to the
        # compile flags, MPI_ADDLIBS_USR to the link line after the objects.
        echo "LMP_INC = -I$REPO/capi/include -I$GLUE_DIR"
        # -l:NAME.a, not the archive's path: Makefile.auto's link probe compiles with
        # -xc++, which would read a bare .a path as C++ source.
        echo "MPI_ADDLIBS_USR = -L$(dirname "$CAPI_LIB") -l:$(basename "$CAPI_LIB") -lpthread -ldl -lm"
    fi
} > "$MK.new"
if ! cmp -s "$MK.new" "$MK"; then mv "$MK.new" "$MK"; else rm -f "$MK.new"; fi

# 6. glue and contact-model whitelist ----------------------------------------
# LIGGGHTS instantiates one C++ template per (normal, tangential, cohesion,
# rolling, surface) combination; without a whitelist Make.sh generates ~1200
# of them, which dominates the build time. src/style_contact_model.whitelist,
# when present, is used verbatim: we list only the combinations we run
# (delete it, or set CURVDEM_FULL_MODELS=1, for the stock model list).
GLUE=0
if [ "${CURVDEM_NO_GLUE:-0}" != 1 ] && [ -f "$GLUE_DIR/normal_model_curvdem.h" ]; then GLUE=1; fi
for f in "$GLUE_DIR"/*.h; do
    [ -e "$f" ] || continue
    dst="$SRCDIR/src/$(basename "$f")"
    if [ "$GLUE" = 1 ]; then
        cmp -s "$f" "$dst" || cp "$f" "$dst"
    else
        rm -f "$dst"
    fi
done
WL="$SRCDIR/src/style_contact_model.whitelist"
if [ "${CURVDEM_FULL_MODELS:-0}" = 1 ]; then
    rm -f "$WL"
else
    {
        for surf in SURFACE_DEFAULT SURFACE_SUPERQUADRIC; do
            echo "GRAN_MODEL(HERTZ, TANGENTIAL_HISTORY, COHESION_OFF, ROLLING_OFF, $surf)"
            echo "GRAN_MODEL(HOOKE, TANGENTIAL_HISTORY, COHESION_OFF, ROLLING_OFF, $surf)"
        done
        # the upstream superquadric tutorial (examples/LIGGGHTS/Tutorials_public/superquadric)
        echo "GRAN_MODEL(HERTZ, TANGENTIAL_HISTORY, COHESION_OFF, ROLLING_EPSD2, SURFACE_SUPERQUADRIC)"
        # linear frictionless walls of the packing cross-check (curvdem's `law = "linear"`)
        echo "GRAN_MODEL(HOOKE_STIFFNESS, TANGENTIAL_NO_HISTORY, COHESION_OFF, ROLLING_OFF, SURFACE_SUPERQUADRIC)"
        if [ "$GLUE" = 1 ]; then
            for surf in SURFACE_DEFAULT SURFACE_SUPERQUADRIC; do
                echo "GRAN_MODEL(CURVDEM, TANGENTIAL_HISTORY, COHESION_OFF, ROLLING_OFF, $surf)"
            done
        fi
    } > "$WL.new"
    if ! cmp -s "$WL.new" "$WL"; then mv "$WL.new" "$WL"; else rm -f "$WL.new"; fi
fi

# 7. build --------------------------------------------------------------------
log "make -k -j$JOBS auto (nice -n $NICE) in $SRCDIR/src"
t0=$(date +%s)
# -k: on a compile error, still build every other object and list all errors
(cd "$SRCDIR/src" && nice -n "$NICE" make -k -j"$JOBS" auto)
t1=$(date +%s)
BIN="$SRCDIR/src/lmp_auto"
[ -x "$BIN" ] || die "build finished without $BIN"
log "build time: $((t1 - t0)) s (make -j$JOBS, nice -n $NICE)"

# 8. smoke test: the upstream superquadric tutorial, two particles colliding,
# without its VTK dump and shortened to 2000 steps, on 1 and 2 MPI ranks.
if [ "${CURVDEM_NO_SMOKE:-0}" != 1 ]; then
    SMOKE="$CACHE/smoke"
    mkdir -p "$SMOKE"
    sed -e '/custom\/vtk/d' -e '/^shell mkdir/d' \
        -e 's|^variable nStepsRun .*|variable nStepsRun equal 2000|' \
        "$SRCDIR/examples/LIGGGHTS/Tutorials_public/superquadric/in.particle_particle" > "$SMOKE/in.smoke"
    MPIRUN=(mpirun -np)
    if [ "$(id -u)" = 0 ]; then MPIRUN=(mpirun --allow-run-as-root --oversubscribe -np); fi
    for np in 1 2; do
        (cd "$SMOKE" && "${MPIRUN[@]}" "$np" "$BIN" -in in.smoke -var blockiness1 4 -var blockiness2 4 \
            -var angle 30 -log "log.np$np" -screen none) || die "smoke test on $np rank(s) failed (see $SMOKE/log.np$np)"
        grep -q '^Loop time' "$SMOKE/log.np$np" || die "smoke test on $np rank(s) did not finish"
        log "smoke test ($np rank(s)): $(grep '^Loop time' "$SMOKE/log.np$np" | tail -1)"
    done
fi
echo "$BIN"
