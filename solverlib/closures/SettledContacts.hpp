// Settled contacts: the contact pressure of grains that have come to rest
// below c_o (docs/physics.md, "Settled contacts"). Not part of the paper's
// model; off unless a case asks for it.
//
// Eq. (13) gives grains no contact pressure below c_o, so a deposit that
// settles at c < c_o (the toe built by the grains a dense column sheds, a
// loose current's sheet) has no Coulomb friction: its pore fluid carries
// its weight and it spreads as a viscous fluid until it has settled past
// c_o. Grains at rest on one another touch at whatever concentration they
// settled at. The option keeps, per cell, the concentration c* at which its
// grains came to rest and gives them the contact law of Eq. (13) from
// there: p_se(c + c_o - c*). Grains are at rest when the shear moves
// neighbours by less than a grain in the time they take to settle by one,
// D < w(c) / d with w the hindered settling velocity of Eq. (19); a shear
// faster than that breaks the contacts (c* back to c_o).
#pragma once

#include "Parameters.hpp"

namespace gc::closures {

struct SettledContactParameters {
    double cSettled = 0.5;  // the loosest c at which grains at rest form contacts
};

// Throws ParameterError unless 0 < cSettled < c_o.
void validate(const SettledContactParameters& s, const ModelParameters& p);

// The shear rate below which grains at c are at rest: w_s (1 - c)^n / d
// (Eq. (19)) [1/s].
double restShearRate(double ws, double n, double c, double d);

// The onset c* of a cell's contacts after one update, from its previous
// onset, its concentration c and its shear rate D against the rest shear
// rate Drest: c_o while sheared or looser than cSettled; at rest, the
// lower of the previous onset and c (grains keep the contacts they
// settled with and gain pressure as they compact).
double contactOnset(double previous, double c, double D, double Drest,
                    const SettledContactParameters& s, const ModelParameters& p);

// Eq. (13) with its onset at c* <= c_o: p_se(c + c_o - c*) [Pa], and its
// derivative in c. With c* = c_o, Eq. (13) itself.
double settledElasticPressure(double c, double onset, const ModelParameters& p);
double settledElasticPressureDerivative(double c, double onset, const ModelParameters& p);

}  // namespace gc::closures
