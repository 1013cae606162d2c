/*---------------------------------------------------------------------------*\
  granular-collapse: two-phase granular flow for OpenFOAM v1912
\*---------------------------------------------------------------------------*/

#include "componentSolve.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// The source with the boundary conditions' contribution: coupled patches
// add their coefficient times the neighbour's value (updated for the implicit
// part in each component's solve), the others their boundary coefficient
Foam::vectorField sourceWithBoundaries(const Foam::fvVectorMatrix& eqn)
{
    using namespace Foam;

    vectorField source(eqn.source());
    const volVectorField& psi = eqn.psi();
    forAll(psi.boundaryField(), patchi)
    {
        const fvPatchVectorField& patchField = psi.boundaryField()[patchi];
        const vectorField& coeffs = eqn.boundaryCoeffs()[patchi];
        const labelUList& cells = eqn.lduAddr().patchAddr(patchi);
        if (patchField.coupled())
        {
            const vectorField neighbour(patchField.patchNeighbourField());
            forAll(cells, facei)
            {
                source[cells[facei]] += cmptMultiply(coeffs[facei], neighbour[facei]);
            }
        }
        else
        {
            forAll(cells, facei)
            {
                source[cells[facei]] += coeffs[facei];
            }
        }
    }
    return source;
}

// The diagonal with the boundary conditions' implicit part of one component
Foam::scalarField diagWithBoundaries
(
    const Foam::fvVectorMatrix& eqn,
    const Foam::direction cmpt
)
{
    using namespace Foam;

    scalarField diag(eqn.diag());
    forAll(eqn.internalCoeffs(), patchi)
    {
        const scalarField coeffs(eqn.internalCoeffs()[patchi].component(cmpt));
        const labelUList& cells = eqn.lduAddr().patchAddr(patchi);
        forAll(cells, facei)
        {
            diag[cells[facei]] += coeffs[facei];
        }
    }
    return diag;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::solveComponents(fvVectorMatrix& eqn, const labelList& components)
{
    volVectorField& psi = const_cast<volVectorField&>(eqn.psi());
    const dictionary& controls = eqn.solverDict();
    const vectorField source(sourceWithBoundaries(eqn));
    const scalarField bareDiag(eqn.diag());
    const Vector<label> valid(psi.mesh().validComponents<vector>());

    for (const label component : components)
    {
        const direction cmpt = component;
        if (valid[cmpt] == -1)
        {
            continue;
        }

        scalarField psiCmpt(psi.primitiveField().component(cmpt));
        scalarField sourceCmpt(source.component(cmpt));
        eqn.diag() = diagWithBoundaries(eqn, cmpt);
        const FieldField<Field, scalar> boundaryCoeffs
        (
            eqn.boundaryCoeffs().component(cmpt)
        );
        const FieldField<Field, scalar> internalCoeffs
        (
            eqn.internalCoeffs().component(cmpt)
        );
        const lduInterfaceFieldPtrsList interfaces
        (
            psi.boundaryField().scalarInterfaces()
        );

        // The explicit part of the coupled boundaries, as fvMatrix does
        eqn.initMatrixInterfaces
        (
            true, boundaryCoeffs, interfaces, psiCmpt, sourceCmpt, cmpt
        );
        eqn.updateMatrixInterfaces
        (
            true, boundaryCoeffs, interfaces, psiCmpt, sourceCmpt, cmpt
        );

        const solverPerformance performance
        (
            lduMatrix::solver::New
            (
                psi.name() + vector::componentNames[cmpt],
                eqn,
                boundaryCoeffs,
                internalCoeffs,
                interfaces,
                controls
            )->solve(psiCmpt, sourceCmpt, cmpt)
        );
        if (SolverPerformance<vector>::debug)
        {
            performance.print(Info.masterStream(psi.mesh().comm()));
        }

        psi.primitiveFieldRef().replace(cmpt, psiCmpt);
        eqn.diag() = bareDiag;
    }

    psi.correctBoundaryConditions();
}


Foam::label Foam::gravityAxis(const vector& gHat)
{
    for (direction cmpt = 0; cmpt < vector::nComponents; ++cmpt)
    {
        if (mag(gHat[cmpt]) > 1 - SMALL)
        {
            return cmpt;
        }
    }
    return -1;
}


// ************************************************************************* //
