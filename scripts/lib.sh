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

# gc_sets_layout [arguments]: whether the arguments, or those written in an
# @FILE among them (one or more a line, # comment lines), choose how runs are
# laid out on the machine (--ranks, --jobs or -j, --engine)
gc_sets_layout() {
    local arg line words
    for arg in "$@"; do
        if [[ $arg == @* && -f ${arg#@} ]]; then
            while IFS= read -r line; do
                [[ $line =~ ^[[:space:]]*# ]] && continue
                read -ra words <<<"$line"
                gc_sets_layout "${words[@]}" && return 0
            done < "${arg#@}"
            continue
        fi
        case $arg in --ranks* | --jobs* | -j* | --engine*) return 0 ;; esac
    done
    return 1
}
