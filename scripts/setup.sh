#!/usr/bin/env bash
# make setup: everything a fresh Debian 12 machine needs to run the toolkit.
#
#   1. Debian packages (OpenFOAM v1912, LIGGGHTS 3.8, OpenMPI, build tools), through sudo when not root;
#   2. the OpenFOAM v1912 development prefix (headers from Debian's source package, wmake, lnInclude) in
#      .foam-dev/ (git-ignored), skipped when it matches the installed libopenfoam version;
#      .foam-dev/env.sh is the environment file later steps source;
#   3. the project virtual environment .venv with the pinned Python dependencies, both packages editable;
#   4. whatever is in coupling/ (Allwmake), when there is something to build.
#
# Idempotent: a second run checks each piece and does nothing that is already done.
set -eo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
PREFIX="$ROOT/.foam-dev"
VENV="$ROOT/.venv"
PYTHON="${PYTHON:-python3}"

say()  { printf 'setup: %s\n' "$*"; }
fail() { printf 'setup: error: %s\n' "$*" >&2; exit 1; }

as_root() {
    if [ "$(id -u)" -eq 0 ]; then "$@"
    elif command -v sudo >/dev/null 2>&1; then sudo "$@"
    else fail "need root (or sudo) to run: $*"
    fi
}

# ---------------------------------------------------------------- 1. Debian packages
# the gmsh wheel's libgmsh links GLU/X11/Xft/Xcursor/Xinerama (named here, not left to openfoam's recommends);
# e2fsprogs brings chattr, with which the reliability tests make a folder unwritable even for root;
# paraview (pvbatch) renders `contraction render`'s pictures headless under Xvfb (xvfb-run needs xauth);
# SLURM and munge run the private single-node cluster of scripts/local-slurm (the tests submit to it)
PACKAGES=(openfoam libopenfoam liggghts libliggghts-dev openmpi-bin libopenmpi-dev
          g++ make flex bzip2 xz-utils dpkg-dev
          libglu1-mesa libgl1 libxcursor1 libxft2 libxinerama1 libgomp1 e2fsprogs
          paraview xvfb xauth slurmctld slurmd slurm-client munge)

missing=()
for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
    say "installing Debian packages: ${missing[*]}"
    as_root apt-get update -qq || fail "apt-get update failed (no access to the Debian archive?)"
    as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" \
        || fail "apt-get install failed for: ${missing[*]}"
else
    say "Debian packages present (${#PACKAGES[@]} checked)"
fi
for exe in simpleFoam gmshToFoam checkMesh decomposePar reconstructPar mpirun liggghts pvbatch xvfb-run \
           sbatch slurmctld slurmd munged; do
    PATH="$PATH:/usr/sbin:/sbin" command -v "$exe" >/dev/null 2>&1 \
        || fail "'$exe' not found on PATH after installing the packages"
done

# ---------------------------------------------------------------- 2. OpenFOAM development prefix
FOAM_SRC_VERSION="$(dpkg-query -W -f='${source:Version}' libopenfoam)"
[ -n "$FOAM_SRC_VERSION" ] || fail "cannot read the source version of libopenfoam"
STAMP="$PREFIX/.prepared-$FOAM_SRC_VERSION"
TREE="$PREFIX/OpenFOAM-v1912"

if [ -f "$STAMP" ] && [ -f "$PREFIX/env.sh" ]; then
    say "OpenFOAM dev prefix ready for libopenfoam $FOAM_SRC_VERSION ($PREFIX)"
else
    say "preparing the OpenFOAM dev prefix for libopenfoam $FOAM_SRC_VERSION in $PREFIX"
    rm -rf "$PREFIX"
    mkdir -p "$PREFIX/download"
    if ! ls /etc/apt/sources.list.d/*src* >/dev/null 2>&1 && ! grep -rqs '^Types:.*deb-src' /etc/apt/sources.list.d/; then
        say "adding a deb-src entry for bookworm main"
        as_root tee /etc/apt/sources.list.d/erosion-toolkit-src.sources >/dev/null <<'EOF'
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: bookworm bookworm-updates
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
EOF
        as_root apt-get update -qq || fail "apt-get update failed after adding deb-src"
    fi
    (cd "$PREFIX/download" && apt-get source --download-only -qq -o APT::Sandbox::User=root "openfoam=$FOAM_SRC_VERSION") \
        || fail "apt-get source openfoam=$FOAM_SRC_VERSION failed"
    orig="$(ls "$PREFIX"/download/openfoam_*.orig.tar.* 2>/dev/null | head -1)"
    [ -n "$orig" ] || fail "no openfoam .orig tarball in $PREFIX/download"
    mkdir -p "$TREE"
    # top directory name inside the tarball varies: strip it, keep only what a build needs
    top="$( { tar -tf "$orig" 2>/dev/null || true; } | head -1 | cut -d/ -f1)"
    [ -n "$top" ] || fail "cannot list $orig"
    tar -xf "$orig" -C "$TREE" --strip-components=1 \
        "$top/wmake" "$top/src" "$top/etc" "$top/bin" "$top/META-INFO" \
        "$top/applications/solvers/incompressible/pimpleFoam" \
        || fail "extracting $orig failed"
    rm -rf "$PREFIX/download"
    cat > "$PREFIX/env.sh" <<EOF
# Environment of the OpenFOAM v1912 development prefix (written by scripts/setup.sh). Source it with bash.
export USER="\${USER:-\$(id -un)}"
_tk_nounset=\$(set +o | grep nounset); set +u
. "$TREE/etc/bashrc" WM_LABEL_SIZE=32 WM_PRECISION_OPTION=DP WM_COMPILER=Gcc WM_COMPILE_OPTION=Opt \
    WM_MPLIB=SYSTEMOPENMPI WM_PROJECT_USER_DIR="$PREFIX/user"
eval "\$_tk_nounset"; unset _tk_nounset
export FOAM_USER_APPBIN FOAM_USER_LIBBIN
export PATH="\$FOAM_USER_APPBIN:\$PATH"
export LD_LIBRARY_PATH="\$FOAM_USER_LIBBIN:\${LD_LIBRARY_PATH}"
EOF
    # shellcheck disable=SC1091
    ( . "$PREFIX/env.sh" && "$WM_DIR/src/Allmake" >"$PREFIX/log.wmake" 2>&1 ) \
        || fail "building wmake tools failed, see $PREFIX/log.wmake"
    ( . "$PREFIX/env.sh" && cd "$WM_PROJECT_DIR/src" && wmakeLnIncludeAll -j2 . >"$PREFIX/log.lnInclude" 2>&1 ) \
        || fail "wmakeLnIncludeAll failed, see $PREFIX/log.lnInclude"
    [ -f "$TREE/src/finiteVolume/lnInclude/fvCFD.H" ] || fail "lnInclude headers missing after wmakeLnIncludeAll"
    touch "$STAMP"
    say "OpenFOAM dev prefix prepared"
fi

# ---------------------------------------------------------------- 3. Python environment
reqfiles=("$ROOT/pyproject.toml")
[ -f "$ROOT/erosion-post/pyproject.toml" ] && reqfiles+=("$ROOT/erosion-post/pyproject.toml")
reqhash="$(cat "${reqfiles[@]}" | sha256sum | cut -c1-16)"
if [ -x "$VENV/bin/python" ] && [ -f "$VENV/.installed-$reqhash" ]; then
    say "Python environment ready ($VENV)"
else
    say "creating the Python environment $VENV"
    command -v "$PYTHON" >/dev/null 2>&1 || fail "no '$PYTHON' interpreter (set PYTHON=/path/to/python3.11)"
    [ -x "$VENV/bin/python" ] || "$PYTHON" -m venv "$VENV" || fail "python -m venv failed (install python3-venv)"
    "$VENV/bin/python" -m pip install -q --upgrade pip >/dev/null || fail "pip upgrade failed"
    pkgs=(-e "$ROOT[test]")
    [ -f "$ROOT/erosion-post/pyproject.toml" ] && pkgs+=(-e "$ROOT/erosion-post")
    "$VENV/bin/python" -m pip install "${pkgs[@]}" >"$VENV/pip.log" 2>&1 \
        || fail "pip install of the project packages failed, see $VENV/pip.log"
    rm -f "$VENV"/.installed-*
    touch "$VENV/.installed-$reqhash"
    say "Python environment created"
fi
PY_MODULES="gmsh meshio numpy pandas scipy matplotlib foamlib tomli_w markdown jinja2 jsonschema pyarrow pysand contraction erosion_post"
"$VENV/bin/python" -c "import ${PY_MODULES// /, }" \
    || fail "the Python environment cannot import a dependency (${PY_MODULES// /, })"

# ---------------------------------------------------------------- 4. coupling/
if [ -x "$ROOT/coupling/Allwmake" ]; then
    say "building coupling/ (log: $ROOT/coupling/log.Allwmake)"
    ( . "$PREFIX/env.sh" && cd "$ROOT/coupling" && ./Allwmake >log.Allwmake 2>&1 ) \
        || fail "building coupling/ failed, see coupling/log.Allwmake"
else
    say "coupling/: nothing to build yet"
fi
say "done"
