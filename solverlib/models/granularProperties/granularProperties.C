#include "granularProperties.H"
#include "dimensionedScalar.H"
#include "error.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

Foam::scalar readDimensioned
(
    const Foam::dictionary& dict,
    const Foam::word& key,
    const Foam::dimensionSet& dims
)
{
    return Foam::dimensionedScalar(key, dims, dict).value();
}

Foam::scalar readDimensionedOrDefault
(
    const Foam::dictionary& dict,
    const Foam::word& key,
    const Foam::dimensionSet& dims,
    Foam::scalar deflt
)
{
    return Foam::dimensionedScalar::getOrDefault(key, dict, dims, deflt).value();
}

//- A keyword of the regularisation, or its name in earlier cases
template<class Type>
Type readOrDefault
(
    const Foam::dictionary& dict,
    const Foam::word& key,
    const char* earlierKey,
    const Type deflt
)
{
    return dict.getOrDefaultCompat<Type>(key, {{earlierKey, 1912}}, deflt);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Functions  * * * * * * * * * * * * * * * //

gc::closures::Material Foam::granularProperties::readMaterial
(
    const dictionary& dict,
    scalar gMag
)
{
    gc::closures::Material m;
    m.rhoF = readDimensioned(dict, "rho_f", dimDensity);
    m.nuF = readDimensioned(dict, "nu_f", dimViscosity);
    m.rhoS = readDimensioned(dict, "rho_s", dimDensity);
    m.d = readDimensioned(dict, "d", dimLength);
    m.g = gMag;
    validateIn(dict, m);
    return m;
}


gc::closures::ModelParameters Foam::granularProperties::readModelParameters
(
    const dictionary& dict
)
{
    gc::closures::ModelParameters p;
    p.a = readDimensionedOrDefault(dict, "a", dimless, p.a);
    p.b = readDimensionedOrDefault(dict, "b", dimless, p.b);
    p.I0 = readDimensionedOrDefault(dict, "I_o", dimless, p.I0);
    p.eta1 = readDimensionedOrDefault(dict, "eta_1", dimless, p.eta1);
    p.eta2 = readDimensionedOrDefault(dict, "eta_2", dimless, p.eta2);
    p.c0 = readDimensionedOrDefault(dict, "c_o", dimless, p.c0);
    p.cc = readDimensionedOrDefault(dict, "c_c", dimless, p.cc);
    p.crcp = readDimensionedOrDefault(dict, "c_rcp", dimless, p.crcp);
    p.K = readDimensionedOrDefault(dict, "K", dimPressure, p.K);
    p.chi = readDimensionedOrDefault(dict, "chi", dimless, p.chi);
    p.Ce3 = readDimensionedOrDefault(dict, "C_e3", dimless, p.Ce3);
    p.sigmaC = readDimensionedOrDefault(dict, "sigma_c", dimless, p.sigmaC);
    validateIn(dict, p);
    return p;
}


gc::closures::Regularisation Foam::granularProperties::readRegularisation
(
    const dictionary& dict,
    const gc::closures::ModelParameters& params
)
{
    gc::closures::Regularisation r;
    r.DSmall = readOrDefault<scalar>(dict, "D_small", "DSmall", r.DSmall);
    r.nuMax = readOrDefault<scalar>(dict, "nu_max", "nuMax", r.nuMax);
    r.cGap = readOrDefault<scalar>(dict, "c_gap", "cGap", r.cGap);
    r.cResidual = readOrDefault<scalar>(dict, "c_residual", "cResidual", r.cResidual);
    r.packingCompression =
        readOrDefault<scalar>(dict, "packing_compression", "packingCompression", r.packingCompression);
    r.packingCompressionCells = readOrDefault<label>
    (
        dict, "packing_compression_cells", "packingCompressionCells", r.packingCompressionCells
    );
    validateIn(dict, r, params);
    return r;
}


// ************************************************************************* //
