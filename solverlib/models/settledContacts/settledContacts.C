#include "settledContacts.H"
#include "granularProperties.H"
#include "zeroGradientFvPatchFields.H"
#include "closures/Settling.hpp"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

const Foam::dictionary& optionDict(const Foam::dictionary& dict)
{
    static const Foam::dictionary off;
    return dict.found("settledContacts") ? dict.subDict("settledContacts") : off;
}

gc::closures::SettledContactParameters readCoeffs(const Foam::dictionary& dict)
{
    gc::closures::SettledContactParameters coeffs;
    coeffs.cSettled = dict.lookupOrDefault<Foam::scalar>("c_settled", coeffs.cSettled);
    coeffs.dilationStrain =
        dict.lookupOrDefault<Foam::scalar>("dilation_strain", coeffs.dilationStrain);
    coeffs.restShearFactor =
        dict.lookupOrDefault<Foam::scalar>("rest_shear_factor", coeffs.restShearFactor);
    coeffs.restBySpeed = dict.lookupOrDefault<bool>("rest_speed", coeffs.restBySpeed);
    coeffs.stiffOnset = dict.lookupOrDefault<bool>("stiff_onset", coeffs.stiffOnset);
    coeffs.restLateralRatio =
        dict.lookupOrDefault<Foam::scalar>("rest_lateral_ratio", coeffs.restLateralRatio);
    coeffs.peakFriction =
        dict.lookupOrDefault<Foam::scalar>("peak_friction", coeffs.peakFriction);
    coeffs.peakStrain = dict.lookupOrDefault<Foam::scalar>("peak_strain", coeffs.peakStrain);
    return coeffs;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::settledContacts::settledContacts
(
    const fvMesh& mesh,
    const dictionary& dict,
    const gc::closures::Material& material,
    const gc::closures::ModelParameters& params
)
:
    params_(params),
    active_(optionDict(dict).lookupOrDefault<bool>("active", false)),
    coeffs_(readCoeffs(optionDict(dict))),
    ws_(gc::closures::terminalVelocity(material)),
    n_(gc::closures::richardsonZakiExponent(gc::closures::settlingReynolds(material))),
    d_(material.d),
    onset_(history(mesh, "cContactOnset", active_, dimensionedScalar("c_o", dimless, params.c0))),
    lateralRatio_(history(mesh, "lateralRatio", anisotropic(), dimensionedScalar("one", dimless, 1))),
    peakShare_(history(mesh, "peakShare", peakSoftening(), dimensionedScalar("one", dimless, 1)))
{
    // A prepared packing starts from its geostatic ratio; the ratio is
    // decayed from the step's start, so its old time is kept
    if (anisotropic())
    {
        if (!lateralRatio_.headerOk())
        {
            forAll(lateralRatio_, i)
            {
                if (onset_[i] > params_.c0)
                {
                    lateralRatio_[i] = coeffs_.restLateralRatio;
                }
            }
            lateralRatio_.correctBoundaryConditions();
        }
        lateralRatio_.oldTime();
    }
    // So is the peak's share
    if (peakSoftening())
    {
        peakShare_.oldTime();
    }

    if (active_)
    {
        granularProperties::validateIn(optionDict(dict), coeffs_, params_);
        Info<< "Settled contacts: on, c_settled " << coeffs_.cSettled
            << ", dilation_strain " << coeffs_.dilationStrain
            << ", rest_shear_factor " << coeffs_.restShearFactor
            << ", rest_speed " << coeffs_.restBySpeed
            << ", stiff_onset " << coeffs_.stiffOnset
            << ", rest_lateral_ratio " << coeffs_.restLateralRatio
            << ", peak_friction " << coeffs_.peakFriction
            << ", peak_strain " << coeffs_.peakStrain << endl;
    }
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::volScalarField Foam::settledContacts::history
(
    const fvMesh& mesh,
    const word& name,
    const bool used,
    const dimensionedScalar& initial
) const
{
    return volScalarField
    (
        IOobject
        (
            name,
            mesh.time().timeName(),
            mesh,
            used ? IOobject::READ_IF_PRESENT : IOobject::NO_READ,
            used ? IOobject::AUTO_WRITE : IOobject::NO_WRITE
        ),
        mesh,
        initial,
        zeroGradientFvPatchScalarField::typeName
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::settledContacts::correct
(
    const volScalarField& c,
    const scalarField& D,
    const volVectorField& Us
)
{
    if (!active_)
    {
        return;
    }
    // A prepared packing's onset decays with the strain of the step, so it
    // is taken from the step's start: every outer iteration gives the same
    const bool dilation = coeffs_.dilationStrain > 0;
    const scalarField& start =
        dilation ? onset_.oldTime().primitiveField() : onset_.primitiveField();
    const scalar dt = onset_.mesh().time().deltaTValue();
    // So is the lateral ratio, which decays with the same strain
    const bool lateral = anisotropic();
    const scalarField& lateralStart =
        lateral ? lateralRatio_.oldTime().primitiveField() : lateralRatio_.primitiveField();
    // And the peak's share
    const bool softening = peakSoftening();
    const scalarField& peakStart =
        softening ? peakShare_.oldTime().primitiveField() : peakShare_.primitiveField();
    forAll(onset_, i)
    {
        const scalar ci = max(c[i], scalar(0));
        if (dilation && start[i] > params_.c0)
        {
            onset_[i] =
                gc::closures::shearedOnset(start[i], ci, D[i]*dt, coeffs_, params_);
            if (lateral)
            {
                lateralRatio_[i] =
                    gc::closures::shearedLateralRatio(lateralStart[i], D[i]*dt, coeffs_);
            }
            if (softening)
            {
                peakShare_[i] = gc::closures::shearedPeakShare(peakStart[i], D[i]*dt, coeffs_);
            }
            continue;
        }
        if (lateral)
        {
            lateralRatio_[i] = 1;
        }
        const scalar Drest = gc::closures::restShearRate(ws_, n_, ci, d_);
        const scalar motion = gc::closures::restMotionRate(D[i], mag(Us[i]), d_, coeffs_);
        onset_[i] = gc::closures::contactOnset(onset_[i], ci, motion, Drest, coeffs_, params_);
    }
    onset_.correctBoundaryConditions();
    if (lateral)
    {
        lateralRatio_.correctBoundaryConditions();
    }
    if (softening)
    {
        peakShare_.correctBoundaryConditions();
    }
}


// ************************************************************************* //
