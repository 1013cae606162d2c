// The regularisation of the closures where they are singular (docs/numerics.md,
// "Regularisation"): not the paper's model parameters, the numerical limits
// that keep Eqs. (14)-(17) finite, with their defaults. Shared by the case
// specs and the solver, so a default is written once and checked once.
#pragma once

#include "Parameters.hpp"

namespace gc::closures {

struct Regularisation {
    double DSmall = 1e-6;             // shear-rate floor in Eqs. (14)-(17) [1/s]
    double nuMax = 10.0;              // cap of nu_s, Eq. (17) [m2/s]
    double cGap = 1e-3;               // p_sr of Eq. (16) is taken at c <= c_c - c_gap
    double cResidual = 1e-6;          // floor of c and 1 - c where they divide
    double packingCompression = 0.0;  // face-zone compression coefficient; 0: off
    int packingCompressionCells = 4;  // its reach beyond a packed cell [cells]
};

// Throws ParameterError (named by the keyword of the spec and the solver's
// dictionary: D_small, nu_max, ...) for the first value out of range.
void validate(const Regularisation& r, const ModelParameters& p);

}  // namespace gc::closures
