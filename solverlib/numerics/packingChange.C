#include "packingChange.H"

Foam::scalar Foam::packingChange
(
    const volScalarField& c,
    const volScalarField& onset,
    const scalar c0
)
{
    const scalarField& cNew = c.primitiveField();
    const scalarField& cOld = c.oldTime().primitiveField();
    const scalarField touching(min(onset.primitiveField(), c0));
    return gMax(pos(min(cNew, cOld) - touching)*mag(cNew - cOld));
}


// ************************************************************************* //
