# Imported targets for an OpenFOAM.com v1912 installation.
#
# Headers: OPENFOAM_SRC (a src/ tree with lnInclude folders), taken from
#   -DOPENFOAM_SRC, else $FOAM_SRC, else the cache that scripts/setup fills.
# Libraries: OPENFOAM_LIBDIR, from -DOPENFOAM_LIBDIR, else $FOAM_LIBBIN,
#   else /usr/lib (Debian).
#
# Defines OpenFOAM::OpenFOAM, OpenFOAM::finiteVolume, OpenFOAM::meshTools, ...
# and the interface target OpenFOAM::flags that every OpenFOAM translation
# unit needs (defines, includes, link options). The flags mirror wmake's
# linux64Gcc DP Int32 Opt rules (see docs/openfoam-on-debian.md).

if(DEFINED ENV{FOAM_SRC} AND EXISTS "$ENV{FOAM_SRC}/OpenFOAM/lnInclude")
    set(_gc_default_src "$ENV{FOAM_SRC}")
elseif(DEFINED ENV{GC_CACHE_DIR})
    set(_gc_default_src "$ENV{GC_CACHE_DIR}/openfoam-v1912/src")
elseif(DEFINED ENV{XDG_CACHE_HOME})
    set(_gc_default_src "$ENV{XDG_CACHE_HOME}/granular-collapse/openfoam-v1912/src")
else()
    set(_gc_default_src "$ENV{HOME}/.cache/granular-collapse/openfoam-v1912/src")
endif()
set(OPENFOAM_SRC "${_gc_default_src}" CACHE PATH "OpenFOAM src/ tree with lnInclude folders")

if(DEFINED ENV{FOAM_LIBBIN})
    set(_gc_default_lib "$ENV{FOAM_LIBBIN}")
else()
    set(_gc_default_lib "/usr/lib")
endif()
set(OPENFOAM_LIBDIR "${_gc_default_lib}" CACHE PATH "folder holding libOpenFOAM.so")

if(NOT EXISTS "${OPENFOAM_SRC}/OpenFOAM/lnInclude/fvCFD.H"
   AND NOT EXISTS "${OPENFOAM_SRC}/finiteVolume/lnInclude/fvCFD.H")
    message(FATAL_ERROR
        "OpenFOAM headers not found in OPENFOAM_SRC=${OPENFOAM_SRC}.\n"
        "Run scripts/setup (it fetches them from Debian's source package), "
        "set FOAM_SRC, or configure with -DGC_WITH_OPENFOAM=OFF.")
endif()
if(NOT EXISTS "${OPENFOAM_LIBDIR}/libOpenFOAM.so")
    message(FATAL_ERROR "libOpenFOAM.so not found in OPENFOAM_LIBDIR=${OPENFOAM_LIBDIR}.\n"
        "Install Debian's libopenfoam (scripts/setup does) or set FOAM_LIBBIN.")
endif()
message(STATUS "OpenFOAM headers: ${OPENFOAM_SRC}")
message(STATUS "OpenFOAM libraries: ${OPENFOAM_LIBDIR}")

add_library(OpenFOAM::flags INTERFACE IMPORTED)
set(_gc_of_includes)
foreach(dir OpenFOAM OSspecific/POSIX finiteVolume meshTools fileFormats surfMesh
            sampling TurbulenceModels/turbulenceModels TurbulenceModels/incompressible
            transportModels/incompressible)
    list(APPEND _gc_of_includes "${OPENFOAM_SRC}/${dir}/lnInclude")
endforeach()
target_include_directories(OpenFOAM::flags SYSTEM INTERFACE ${_gc_of_includes})
target_compile_definitions(OpenFOAM::flags INTERFACE
    OPENFOAM=1912 WM_DP WM_LABEL_SIZE=32 NoRepository)
# v1912 headers are C++11 code; they compile cleanly as C++17 but trip
# warnings we do not own, so they come in as SYSTEM includes.
target_compile_options(OpenFOAM::flags INTERFACE -ftemplate-depth-100 -pthread)
# Debian's gcc links --as-needed; OpenFOAM libraries are linked partly for
# their static registration of models, which --as-needed would drop.
target_link_options(OpenFOAM::flags INTERFACE
    -pthread LINKER:--no-as-needed LINKER:--add-needed)

function(gc_openfoam_import name)
    if(NOT EXISTS "${OPENFOAM_LIBDIR}/lib${name}.so")
        message(FATAL_ERROR "lib${name}.so not found in ${OPENFOAM_LIBDIR}")
    endif()
    add_library(OpenFOAM::${name} SHARED IMPORTED)
    # Debian's OpenFOAM libraries have no SONAME: without this the binaries
    # would record absolute build paths.
    set_target_properties(OpenFOAM::${name} PROPERTIES
        IMPORTED_LOCATION "${OPENFOAM_LIBDIR}/lib${name}.so"
        IMPORTED_NO_SONAME TRUE)
    target_link_libraries(OpenFOAM::${name} INTERFACE OpenFOAM::flags)
endfunction()

foreach(lib OpenFOAM Pstream finiteVolume meshTools fileFormats surfMesh sampling
            turbulenceModels incompressibleTurbulenceModels incompressibleTransportModels)
    gc_openfoam_import(${lib})
endforeach()
target_link_libraries(OpenFOAM::OpenFOAM INTERFACE OpenFOAM::Pstream dl m)

# Environment for running OpenFOAM programs from tests: Debian's OpenFOAM
# needs WM_PROJECT_DIR, and plugins named in controlDict libs() are found by
# dlopen through LD_LIBRARY_PATH only.
if(DEFINED ENV{WM_PROJECT_DIR})
    set(GC_WM_PROJECT_DIR "$ENV{WM_PROJECT_DIR}")
else()
    set(GC_WM_PROJECT_DIR "/usr/share/openfoam")
endif()
