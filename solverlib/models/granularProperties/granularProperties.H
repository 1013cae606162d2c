/*---------------------------------------------------------------------------*\
  granular-collapse: two-phase granular flow for OpenFOAM v1912
-------------------------------------------------------------------------------
Description
    Reads the material properties (Table 2 of Lee & Huang) and the solid
    pressure and rheology parameters (Table 1) from a dictionary into the
    plain closure structs, validating them: a value out of range stops with
    a FatalIOError naming the file, the keyword and the allowed range.

Usage
    In constant/granularProperties:
    \verbatim
    rho_f   1010;       // fluid density [kg/m3]
    nu_f    1.2e-5;     // fluid kinematic viscosity [m2/s]
    rho_s   2500;       // grain density [kg/m3]
    d       225e-6;     // grain diameter [m]

    // Table 1 defaults; every entry optional
    a 0.11; b 2; I_o 0.1; eta_1 0.43; eta_2 0.82;
    c_o 0.55; c_c 0.585; c_rcp 0.64; K 1e8; chi 1.5; C_e3 1; sigma_c 1;
    // the regularisation (docs/numerics.md); every entry optional
    D_small 1e-6; nu_max 10; c_gap 1e-3; c_residual 1e-6;
    packing_compression 0; packing_compression_cells 4;
    \endverbatim
    Keywords are the paper's symbols, as in the CLI and the case specs.
    Entries may carry dimensions ("K [1 -1 -2 0 0 0 0] 1e8;"); they are checked.

SourceFiles
    granularProperties.C

\*---------------------------------------------------------------------------*/

#ifndef granularProperties_H
#define granularProperties_H

#include "dictionary.H"
#include "error.H"
#include "closures/Parameters.hpp"
#include "closures/Regularisation.hpp"

namespace Foam
{
namespace granularProperties
{

//- Fluid and grain properties; gMag is |g| from constant/g
gc::closures::Material readMaterial(const dictionary& dict, scalar gMag);

//- Table 1 parameters (the tau_p coefficients are read by the tau_p model)
gc::closures::ModelParameters readModelParameters(const dictionary& dict);

//- The regularisation of the closures (closures/Regularisation.hpp), each
//- keyword optional with the closures' default: D_small, nu_max, c_gap,
//- c_residual, packing_compression, packing_compression_cells; the names
//- of earlier cases (DSmall, nuMax, cGap, cResidual, packingCompression,
//- packingCompressionCells) are read too, with a warning
gc::closures::Regularisation readRegularisation
(
    const dictionary& dict,
    const gc::closures::ModelParameters& params
);

//- Validates closure parameters read from dict; a value out of range stops
//- with a FatalIOError pointing at dict (file and keyword)
template<class... Params>
void validateIn(const dictionary& dict, const Params&... params)
{
    try
    {
        // Unqualified, so that argument-dependent lookup finds the
        // validate() of every closures header, whatever the include order
        using gc::closures::validate;
        validate(params...);
    }
    catch (const gc::closures::ParameterError& e)
    {
        FatalIOErrorInFunction(dict)
            << e.what() << " (keyword '" << e.name().c_str() << "' in "
            << dict.name() << ")" << exit(FatalIOError);
    }
}

} // End namespace granularProperties
} // End namespace Foam

#endif

// ************************************************************************* //
