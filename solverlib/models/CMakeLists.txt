# OpenFOAM runtime-selectable wrappers around the closures, as one shared
# library that the solver links and controlDict can load.
add_library(granularCollapseModels SHARED
    fluidTurbulence/fluidTurbulence/fluidTurbulence.C
    fluidTurbulence/fluidTurbulence/fluidTurbulenceNew.C
    fluidTurbulence/laminar/laminar.C
    fluidTurbulence/LaunderSharma/LaunderSharma.C
    granularProperties/granularProperties.C
    grainFilm/grainFilm.C
    settledContacts/settledContacts.C
    granularRheology/granularRheology.C
    granularRheology/granularRheologyFilmFriction.C
    granularRheology/granularRheologyLateral.C
    particleResponseTime/particleResponseTime/particleResponseTime.C
    particleResponseTime/particleResponseTime/particleResponseTimeNew.C
    particleResponseTime/RichardsonZaki/RichardsonZaki.C
    particleResponseTime/Engelund/Engelund.C
    particleResponseTime/LeeHuang/LeeHuang.C
    particleResponseTime/LeeHuangPiecewise/LeeHuangPiecewise.C)
target_include_directories(granularCollapseModels PUBLIC
    ${CMAKE_CURRENT_SOURCE_DIR}/fluidTurbulence/fluidTurbulence
    ${CMAKE_CURRENT_SOURCE_DIR}/granularProperties
    ${CMAKE_CURRENT_SOURCE_DIR}/granularRheology
    ${CMAKE_CURRENT_SOURCE_DIR}/grainFilm
    ${CMAKE_CURRENT_SOURCE_DIR}/settledContacts
    ${CMAKE_CURRENT_SOURCE_DIR}/particleResponseTime/particleResponseTime
    ${CMAKE_CURRENT_SOURCE_DIR}/particleResponseTime/LeeHuang)
target_link_libraries(granularCollapseModels
    PUBLIC gc_closures OpenFOAM::finiteVolume OpenFOAM::meshTools OpenFOAM::OpenFOAM)
