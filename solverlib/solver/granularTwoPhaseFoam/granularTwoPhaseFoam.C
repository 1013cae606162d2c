/*---------------------------------------------------------------------------*\
  granular-collapse: two-phase granular flow for OpenFOAM v1912
-------------------------------------------------------------------------------
Application
    granularTwoPhaseFoam

Description
    Two-phase (fluid + grains) solver for dense submerged granular flows:
    the rheology-based model of Lee & Huang, Eqs. (1)-(4) with the solid
    pressure of Eqs. (8), (13), (16), the solid stress of Eqs. (9), (10),
    (14), (17), and the particle response time of Eqs. (23), (24), (27) or
    (C.1), runtime-selectable, and the fluid turbulence of Eqs. (5)-(7),
    (11), (12): laminar or the Launder-Sharma k-epsilon, runtime-selectable.

    Per time step, iterated PIMPLE-style (docs/numerics.md):
      1. solid mass (Eq. (3)) with the elastic pressure implicit in c,
      2. closures at the new state,
      3. momentum matrices of both phases without drag and face forces,
         and the mixture predictor (viscous operator implicit),
      4. drag eliminated on faces, pore-pressure equation from the
         divergence-free mixture flux (SIMPLEC), face fluxes, cell
         velocities,
      5. k and epsilon of the fluid (when turbulent).

    Fields: c, Us, Uf, p_rgh (= p - rho_f g.x, the dynamic pore pressure
    p_f^d of Sect. 4.4), and p written for output.

Usage
    granularTwoPhaseFoam [-parallel]
    with constant/granularProperties (see granularProperties.H,
    particleResponseTime.H, granularRheology.H, fluidTurbulence.H) and, in controlDict,
    maxCo, maxCoDense (c > c_o), maxDeltaT, minDeltaT, and in fvSolution's
    PIMPLE the outer correctors of a step and of a quiet one
    (packingPimpleControl.H). The steps of the
    loop are timed with "profiling { active true; }" in controlDict
    (written to <time>/uniform/profiling; docs/performance.md).

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "packingPimpleControl.H"
#include "constrainHbyA.H"
#include "zeroGradientFvPatchFields.H"
#include "upwind.H"
#include "granularProperties.H"
#include "granularRheology.H"
#include "particleResponseTime.H"
#include "fluidTurbulence.H"
#include "faceReconstruction.H"
#include "timeStepLanding.H"
#include "componentSolve.H"
#include "fluxMemory.H"
#include "packingCompression.H"
#include "packingChange.H"

#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Two-phase solver for submerged granular flows (Lee & Huang model)"
    );

    #include "postProcess.H"

    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"

    packingPimpleControl pimple(mesh);

    #include "createFields.H"
    #include "createPhaseTimeControls.H"
    #include "phaseCourantNo.H"
    #include "setInitialDeltaT.H"
    scalar wantedDeltaT = runTime.deltaTValue();  // before landing (setPhaseDeltaT.H)

    #include "updateClosures.H"

    const scalar startTime = runTime.value();
    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "readPhaseTimeControls.H"
        #include "phaseCourantNo.H"
        #include "denseConcentrationChange.H"
        #include "setPhaseDeltaT.H"
        pimple.setDenseChange(denseDeltaC);

        ++runTime;
        Info<< "Time = " << runTime.timeName() << nl << endl;

        while (pimple.loop())
        {
            // 1. Solid mass, Eq. (3)
            addProfiling(solidMass, "granularTwoPhaseFoam::solidMass");
            #include "solidMassEqn.H"
            #include "checkConcentration.H"
            endProfiling(solidMass);

            // 2. Drag and solid stress at the new concentration
            addProfiling(closures, "granularTwoPhaseFoam::closures");
            #include "updateClosures.H"
            endProfiling(closures);

            // 3. Momentum, Eqs. (2) and (4), without drag and face forces;
            //    mixture predictor
            addProfiling(momentum, "granularTwoPhaseFoam::momentum");
            #include "momentumEqns.H"
            #include "faceCoefficients.H"
            #include "faceMomentum.H"
            if (pimple.momentumPredictor())
            {
                #include "mixturePredictor.H"
            }
            endProfiling(momentum);

            // 4. Pore pressure and fluxes, drag implicit for both phases
            addProfiling(pressure, "granularTwoPhaseFoam::pressure");
            while (pimple.correct())
            {
                #include "pEqn.H"
            }
            endProfiling(pressure);

            // 5. Fluid turbulence, Eqs. (5)-(6)
            if (pimple.turbCorr())
            {
                turbulence->correct(tauP);
            }
        }

        #include "checkRun.H"

        runTime.write();

        const scalar done = runTime.value() - startTime;
        const scalar eta = done > 0
            ? runTime.elapsedClockTime()*(runTime.endTime().value() - runTime.value())/done
            : 0;
        Info<< "ExecutionTime = " << runTime.elapsedCpuTime() << " s"
            << "  ClockTime = " << runTime.elapsedClockTime() << " s"
            << "  ETA = " << label(eta + 0.5) << " s" << nl << endl;
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
