// Courant numbers of both phases, and of the solid where it is dense
// (c > c_o), the second limit of the paper's two-level CFL (Sect. 4).

scalar CoNum = 0;
scalar denseCoNum = 0;
{
    const scalarField solidCo
    (
        0.5*fvc::surfaceSum(mag(phis))().primitiveField()/mesh.V().field()
       *runTime.deltaTValue()
    );
    const scalarField fluidCo
    (
        0.5*fvc::surfaceSum(mag(phif))().primitiveField()/mesh.V().field()
       *runTime.deltaTValue()
    );
    CoNum = max(gMax(solidCo), gMax(fluidCo));
    denseCoNum = gMax(pos(c.primitiveField() - c0)*solidCo);
}

Info<< "Courant Number max: " << CoNum
    << " dense solid: " << denseCoNum << endl;
