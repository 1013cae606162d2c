#include "casegen/TwoPhaseEulerFoamCase.hpp"

#include "casegen/CaseWriter.hpp"

#include <fmt/format.h>

namespace gc {

namespace {

std::string controlDict(const CaseSpec& s) {
    return foamHeader(s, "dictionary", "controlDict") + fmt::format(
        "application     twoPhaseEulerFoam;\nstartFrom       startTime;\nstartTime       0;\n"
        "stopAt          endTime;\nendTime         {:.10g};\ndeltaT          1e-5;\n"
        "writeControl    adjustable;\nwriteInterval   {:.10g};\npurgeWrite      0;\n"
        "writeFormat     binary;\nwritePrecision  8;\nwriteCompression off;\n"
        "timeFormat      general;\ntimePrecision   8;\nrunTimeModifiable no;\n"
        "adjustTimeStep  yes;\nmaxCo           {:.10g};\nmaxDeltaT       {:.10g};\n",
        s.time.end, s.time.end, s.time.maxCo, s.time.maxDeltaT);
}

std::string phaseProperties(const CaseSpec& s) {
    return foamHeader(s, "dictionary", "phaseProperties") + fmt::format(
        "phases (particles water);\n\n"
        "particles\n{{\n    diameterModel constant;\n    constantCoeffs {{ d {:.10g}; }}\n"
        "    alphaMax {:.10g};\n    residualAlpha 1e-6;\n}}\n\n"
        "water\n{{\n    diameterModel constant;\n    constantCoeffs {{ d 1; }}\n    residualAlpha 0;\n}}\n\n"
        "blending {{ default {{ type none; continuousPhase water; }} }}\n\n"
        "sigma ( (particles and water) 0 );\naspectRatio ( );\n\n"
        "drag\n(\n    (particles in water)\n    {{\n        type GidaspowErgunWenYu;\n"
        "        residualRe 1e-3;\n        swarmCorrection {{ type none; }}\n    }}\n);\n\n"
        "virtualMass ( (particles in water) {{ type constantCoefficient; Cvm 0.5; }} );\n"
        "heatTransfer ( (particles in water) {{ type RanzMarshall; residualAlpha 1e-3; }} );\n"
        "lift ( );\nwallLubrication ( );\nturbulentDispersion ( );\n\npMin 10000;\n",
        s.material.d, s.model.crcp);
}

std::string thermo(const CaseSpec& s, const char* phase, double rho, double mu, double cp) {
    return foamHeader(s, "dictionary", fmt::format("thermophysicalProperties.{}", phase).c_str()) +
           fmt::format(
               "thermoType\n{{\n    type heRhoThermo;\n    mixture pureMixture;\n    transport const;\n"
               "    thermo hConst;\n    equationOfState rhoConst;\n    specie specie;\n"
               "    energy sensibleInternalEnergy;\n}}\n\n"
               "mixture\n{{\n    specie {{ molWeight 100; }}\n    equationOfState {{ rho {:.10g}; }}\n"
               "    thermodynamics {{ Cp {:.10g}; Hf 0; }}\n    transport {{ mu {:.10g}; Pr 1; }}\n}}\n",
               rho, cp, mu);
}

std::string particleStress(const CaseSpec& s) {
    return foamHeader(s, "dictionary", "turbulenceProperties.particles") + fmt::format(
        "simulationType RAS;\n\nRAS\n{{\n    RASModel kineticTheory;\n    turbulence on;\n"
        "    printCoeffs on;\n    kineticTheoryCoeffs\n    {{\n        equilibrium off;\n"
        "        e 0.8;\n        alphaMax {0:.10g};\n        alphaMinFriction 0.5;\n"
        "        residualAlpha 1e-4;\n        viscosityModel Gidaspow;\n"
        "        conductivityModel Gidaspow;\n        granularPressureModel Lun;\n"
        "        frictionalStressModel JohnsonJacksonSchaeffer;\n        radialModel SinclairJackson;\n"
        "        JohnsonJacksonSchaefferCoeffs {{ Fr 0.05; eta 2; p 5; phi 28.5; alphaDeltaMin 0.05; }}\n"
        "    }}\n}}\n",
        s.model.crcp);
}

std::string fvSchemes(const CaseSpec& s) {
    return foamHeader(s, "dictionary", "fvSchemes") +
           "ddtSchemes { default Euler; }\ngradSchemes { default Gauss linear; }\n"
           "divSchemes\n{\n    default none;\n"
           "    \"div\\(phi,alpha.*\\)\" Gauss vanLeer;\n    \"div\\(phir,alpha.*\\)\" Gauss vanLeer;\n"
           "    \"div\\(alphaRhoPhi.*,U.*\\)\" Gauss limitedLinearV 1;\n"
           "    \"div\\(phi.*,U.*\\)\" Gauss limitedLinearV 1;\n"
           "    \"div\\(alphaRhoPhi.*,(h|e).*\\)\" Gauss limitedLinear 1;\n"
           "    \"div\\(alphaRhoPhi.*,K.*\\)\" Gauss limitedLinear 1;\n"
           "    \"div\\(alphaPhi.*,p\\)\" Gauss limitedLinear 1;\n"
           "    div(alphaRhoPhi.particles,Theta.particles) Gauss limitedLinear 1;\n"
           "    div((((alpha.water*thermo:rho.water)*nuEff.water)*dev2(T(grad(U.water))))) Gauss linear;\n"
           "    div((((thermo:rho.particles*nut.particles)*dev2(T(grad(U.particles))))+"
           "(((thermo:rho.particles*lambda.particles)*div(phi.particles))*I))) Gauss linear;\n}\n"
           "laplacianSchemes { default Gauss linear uncorrected; bounded Gauss linear uncorrected; }\n"
           "interpolationSchemes { default linear; }\n"
           "snGradSchemes { default uncorrected; bounded uncorrected; }\n";
}

// The tutorial's solvers, but for two changes without which the run is not
// usable here: GAMG on p_rgh diverges in this closed tank (PCG does not), and
// the smoothSolver on e.particles takes its 1,000 sweeps every iteration in
// the grain-free water (the problem is isothermal, but twoPhaseEulerFoam
// always solves energy).
std::string fvSolution(const CaseSpec& s) {
    return foamHeader(s, "dictionary", "fvSolution") + fmt::format(
        "solvers\n{{\n"
        "    \"alpha.*\" {{ nAlphaCorr 1; nAlphaSubCycles 2; smoothLimiter 0.1; implicitPhasePressure yes;\n"
        "        solver smoothSolver; smoother symGaussSeidel; tolerance 1e-9; relTol 0; minIter 1; }}\n"
        "    p_rgh {{ solver PCG; preconditioner DIC; tolerance 1e-8; relTol 0; }}\n"
        "    p_rghFinal {{ $p_rgh; relTol 0; }}\n"
        "    \"(U|Theta).*\" {{ solver smoothSolver; smoother symGaussSeidel; tolerance 1e-6;\n"
        "        relTol 0; minIter 1; }}\n"
        "    \"(h|e).*\" {{ solver PBiCGStab; preconditioner DILU; tolerance 1e-6; relTol 0.01; }}\n}}\n\n"
        "PIMPLE\n{{\n    nOuterCorrectors {};\n    nCorrectors 1;\n    nNonOrthogonalCorrectors 0;\n"
        "    pRefPoint {};\n    pRefValue 1e5;\n}}\n\n"
        "relaxationFactors {{ equations {{ \".*\" 1; }} }}\n",
        s.time.outerCorrectors, pressureReferencePoint(s));
}

std::string setFieldsDict(const CaseSpec& s) {
    return columnSetFieldsDict(
        s, "volScalarFieldValue alpha.particles 0 volScalarFieldValue alpha.water 1",
        fmt::format("volScalarFieldValue alpha.particles {:.10g} volScalarFieldValue alpha.water {:.10g}",
                    s.geometry.ci, 1 - s.geometry.ci));
}

}  // namespace

std::map<std::string, std::string> twoPhaseEulerCaseFiles(const CaseSpec& s) {
    const char* zeroGradient = "    \".*\" { type zeroGradient; }\n";
    const char* calculated = "    \".*\" { type calculated; value $internalField; }\n";
    const auto& m = s.material;
    return {
        {"system/controlDict", controlDict(s)},
        {"system/blockMeshDict", blockMeshDict(s)},
        {"system/setFieldsDict", setFieldsDict(s)},
        {"system/fvSchemes", fvSchemes(s)},
        {"system/fvSolution", fvSolution(s)},
        {"constant/g", gravityField(s)},
        {"constant/phaseProperties", phaseProperties(s)},
        {"constant/thermophysicalProperties.water", thermo(s, "water", m.rhoF, m.rhoF * m.nuF, 4195)},
        {"constant/thermophysicalProperties.particles", thermo(s, "particles", m.rhoS, 0, 6000)},
        {"constant/turbulenceProperties.water",
         foamHeader(s, "dictionary", "turbulenceProperties.water") + "simulationType laminar;\n"},
        {"constant/turbulenceProperties.particles", particleStress(s)},
        {"0/alpha.particles", foamField(s, "volScalarField", "alpha.particles", "[0 0 0 0 0 0 0]", "0", zeroGradient)},
        {"0/alpha.water", foamField(s, "volScalarField", "alpha.water", "[0 0 0 0 0 0 0]", "1", zeroGradient)},
        {"0/T.particles", foamField(s, "volScalarField", "T.particles", "[0 0 0 1 0 0 0]", "300", zeroGradient)},
        {"0/T.water", foamField(s, "volScalarField", "T.water", "[0 0 0 1 0 0 0]", "300", zeroGradient)},
        {"0/Theta.particles", foamField(s, "volScalarField", "Theta.particles", "[0 2 -2 0 0 0 0]", "1e-6", zeroGradient)},
        {"0/nut.particles", foamField(s, "volScalarField", "nut.particles", "[0 2 -1 0 0 0 0]", "0", calculated)},
        {"0/alphat.particles", foamField(s, "volScalarField", "alphat.particles", "[1 -1 -1 0 0 0 0]", "0", calculated)},
        {"0/p", foamField(s, "volScalarField", "p", "[1 -1 -2 0 0 0 0]", "1e5", calculated)},
        {"0/p_rgh", foamField(s, "volScalarField", "p_rgh", "[1 -1 -2 0 0 0 0]", "1e5",
                              "    \".*\" { type fixedFluxPressure; value $internalField; }\n")},
        // As for granularTwoPhaseFoam (Sect. 2.4): grains stick to the bed and
        // slip on the walls; water sticks to bed and walls; the lid slips.
        {"0/U.particles", foamField(s, "volVectorField", "U.particles", "[0 1 -1 0 0 0 0]", "(0 0 0)",
                                    "    bottom { type noSlip; }\n"
                                    "    \"(leftWall|rightWall|top)\" { type slip; }\n")},
        {"0/U.water", foamField(s, "volVectorField", "U.water", "[0 1 -1 0 0 0 0]", "(0 0 0)",
                                "    \"(bottom|leftWall|rightWall)\" { type noSlip; }\n"
                                "    top { type slip; }\n")},
    };
}

}  // namespace gc
