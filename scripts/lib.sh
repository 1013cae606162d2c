# Shared helpers for the scripts in this folder (sourced, not run).

gc_log() { printf '[granular-collapse] %s\n' "$*" >&2; }
gc_die() { printf '[granular-collapse] error: %s\n' "$*" >&2; exit 1; }

gc_cache_dir() { echo "${GC_CACHE_DIR:-${XDG_CACHE_HOME:-${HOME:-/root}/.cache}/granular-collapse}"; }

# Root of the extracted OpenFOAM tree (holds src/ and wmake/).
gc_openfoam_tree() { echo "$(gc_cache_dir)/openfoam-v1912"; }

# The src/ folder to compile against: $FOAM_SRC of a full installation, or ours.
gc_openfoam_src() {
    if [ -n "${FOAM_SRC:-}" ] && [ -d "$FOAM_SRC/OpenFOAM/lnInclude" ]; then
        echo "$FOAM_SRC"
    else
        echo "$(gc_openfoam_tree)/src"
    fi
}

# OpenFOAM programs need this one variable on Debian (see docs/openfoam-on-debian.md).
export WM_PROJECT_DIR="${WM_PROJECT_DIR:-/usr/share/openfoam}"

# Build folder: $GC_BUILD_DIR, or build/ in the checkout given as $1.
gc_build_dir() { echo "${GC_BUILD_DIR:-$1/build}"; }
