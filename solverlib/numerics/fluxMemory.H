/*---------------------------------------------------------------------------*\
  granular-collapse: two-phase granular flow for OpenFOAM v1912
-------------------------------------------------------------------------------
Class
    Foam::fluxMemory

Description
    The old face flux in the time derivative of a phase's face momentum
    (the ddtCorr term of pEqn.H): the H operator carries the interpolated
    old cell velocity, and this adds back a share k of its difference from
    the old face flux,

        k rDeltaT (phi0 - S_f . u0_f)

    with the share k per face one of
      - relative (fvc::ddtCorr of v1912): k = 1 - |phi0 - S_f . u0_f|/|phi0|.
        Where the two differ by as much as the flux (a surface, a front,
        a film), k is 0 and the face forgets its flux at every step,
        whatever the step's length: the loss grows with the number of
        steps, and the run does not converge as the step is refined
        (docs/numerics.md, "Convergence in the step").
      - courant: k = 1 - |phi0 - S_f . u0_f| dt/(dx |S_f|), the Courant
        number of the difference (v1912's experimental coefficient, which
        it applies to density-weighted fluxes only). The loss per step is
        proportional to the step, so it converges.
    Euler time derivatives only.

Usage
    In system/fvSolution, PIMPLE:
    \verbatim
    fluxMemory  courant;    // relative (default) | courant
    \endverbatim
    and in the solver
    \verbatim
    fluxMemory memory(mesh, pimple.dict());
    R += rho_f*memory.ddtCorr(U, phi);
    \endverbatim

SourceFiles
    fluxMemory.C

\*---------------------------------------------------------------------------*/

#ifndef fluxMemory_H
#define fluxMemory_H

#include "volFields.H"
#include "surfaceFields.H"

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class fluxMemory Declaration
\*---------------------------------------------------------------------------*/

class fluxMemory
{
public:

    //- The share of the old face flux a step keeps
    enum class coupling { relative, courant };


private:

    const fvMesh& mesh_;
    const coupling coupling_;


public:

    // Constructors

        //- From the fluxMemory keyword of dict (relative when absent)
        fluxMemory(const fvMesh& mesh, const dictionary& dict);


    // Member Functions

        coupling type() const
        {
            return coupling_;
        }

        //- The share k of each face (courant) for phiCorr = phi0 - S_f . u0_f
        tmp<surfaceScalarField> courantShare
        (
            const surfaceScalarField& phiCorr
        ) const;

        //- k rDeltaT (phi0 - S_f . u0_f) [m3/s2]
        tmp<surfaceScalarField> ddtCorr
        (
            const volVectorField& U,
            const surfaceScalarField& phi
        ) const;
};


} // End namespace Foam

#endif

// ************************************************************************* //
