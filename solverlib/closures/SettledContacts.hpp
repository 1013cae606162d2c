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
//
// Shear dilation (dilationStrain > 0): Eq. (13) with its onset at c_o gives
// a packing prepared above c_o (Case 3's column at 0.58) an elastic
// pressure far above its weight, which dilates the whole column as soon as
// the tank's water lets it. A packing at rest keeps the packing it was
// prepared with; it dilates where it is sheared. With the option the
// case starts from c* = preparedOnset (each cell's contacts carry the
// grains above it) and c* relaxes to c_o with the shear strain. With
// stiffOnset those contacts carry Eq. (13)'s increment from c*, as stiff
// as the packing, where the shifted law is a hundredth as stiff.
#pragma once

#include "Parameters.hpp"

namespace gc::closures {

struct SettledContactParameters {
    double cSettled = 0.5;  // the loosest c at which grains at rest form contacts
    // Shear strain over which a packing prepared above c_o loses the onset
    // it was prepared with (shear dilation); 0: off, Eq. (13)'s c_o throughout
    double dilationStrain = 0.0;
    // Grains sheared more slowly than this multiple of the rest shear rate
    // w(c)/d keep their contacts: 1, hindered settling over one grain; about
    // (1 - c)^-n, 25-40 at c = 0.5-0.55, a lone grain's settling over one
    double restShearFactor = 1.0;
    // Whether grains moving over the bed faster than restShearFactor w(c)
    // are not at rest either, however little they are sheared (a block
    // sliding on a sheared base); false: the shear alone decides
    bool restBySpeed = false;
    // Whether a packing above c_o carries Eq. (13)'s increment from its
    // onset, p_se(c) - p_se(c*), with the stiffness Eq. (13) has at c,
    // instead of Eq. (13) shifted to start at c* (docs/physics.md, "Stiff
    // prepared contacts"); below c_o the shifted law either way
    bool stiffOnset = false;
    // The ratio K_0 of the horizontal to the vertical contact pressure of a
    // prepared packing (the geostatic stress of a packing laid down under
    // gravity; Jaky's K_0 = 1 - sin(atan(eta_1)) = 0.60 for Table 1), lost
    // with its prepared contacts; 1: isotropic, as Eq. (13) and the
    // paper's model have it throughout
    double restLateralRatio = 1.0;
    // K_p of the peak friction K_p (c* - c_o) that a prepared packing adds
    // to eta(I) of Eq. (14) until it has dilated (Pailha and Pouliquen's
    // dilatancy angle, tan psi = K_p (c - c_eq), K_p about 4); 0: off
    double peakFriction = 0.0;
    // Shear strain gamma_p over which the peak friction is lost, its share
    // exp(-strain / gamma_p): a dense packing's peak falls within a few per
    // cent of strain, where its onset relaxes over dilationStrain; 0: the
    // peak follows the onset alone
    double peakStrain = 0.0;
};

// Throws ParameterError unless 0 < cSettled < c_o, dilationStrain >= 0,
// restShearFactor > 0, 0 < restLateralRatio <= 1 (1 unless
// dilationStrain > 0), peakFriction >= 0 (0 unless dilationStrain > 0) and
// peakStrain >= 0 (0 unless peakFriction > 0).
void validate(const SettledContactParameters& s, const ModelParameters& p);

// The shear rate below which grains at c are at rest: w_s (1 - c)^n / d
// (Eq. (19)) [1/s].
double restShearRate(double ws, double n, double c, double d);

// The rate at which grains at shear rate D and speed |U_s| move by one
// diameter d: D, or with restBySpeed the larger of D and |U_s|/d, the same
// measure for motion relative to their neighbours and to the bed [1/s].
double restMotionRate(double D, double speed, double d, const SettledContactParameters& s);

// The onset c* of a cell's contacts after one update, from its previous
// onset, its concentration c and its motion rate (restMotionRate) against
// the rest shear rate Drest times restShearFactor: c_o while moving faster
// or looser than cSettled; at rest, the lower of the previous onset and c
// (grains keep the contacts they settled with and gain pressure as they
// compact).
double contactOnset(double previous, double c, double motion, double Drest,
                    const SettledContactParameters& s, const ModelParameters& p);

// The ratio of horizontal to vertical contact pressure of a prepared
// packing after a shear strain D dt, from its previous ratio: it starts at
// restLateralRatio K_0 and relaxes to 1, the isotropic pressure of Eq. (13),
// over the strain dilationStrain, as its prepared contacts do
// (shearedOnset): 1 - (1 - previous) exp(-D dt / dilationStrain).
double shearedLateralRatio(double previous, double strain, const SettledContactParameters& s);

// The share of grad(c p_se) that a face of unit normal n carries, with
// (n . g/|g|)^2 = gravityAlignment, between cells of ratios kO, kN under
// c p_se = cpO, cpN: 1 on faces across gravity; on faces along it the
// cells' ratios weighted by their c p_se, so that a free face takes the
// packing's (1 between cells without contacts); between the two on oblique
// faces, n.(K I + (1 - K) g g).n.
double faceLateralShare(double gravityAlignment, double kO, double cpO, double kN, double cpN);

// The friction a packing whose contacts set in at c* adds to eta(I) of
// Eq. (14): K_p (c* - c_o) above c_o, the peak strength of a packing
// denser than the critical state, times the share of it the packing has
// kept (shearedPeakShare; 1 without peakStrain); it falls to 0 as the
// prepared onset relaxes to c_o with the shear strain (shearedOnset), as
// the packing dilates. 0 at and below c_o.
double peakFriction(double onset, double share, const SettledContactParameters& s,
                    const ModelParameters& p);

// The share of its peak friction a prepared packing keeps after a shear
// strain D dt, from its previous share (1 as prepared):
// previous exp(-D dt / peakStrain); previous itself without peakStrain.
double shearedPeakShare(double previous, double strain, const SettledContactParameters& s);

// Shear dilation: the onset of a packing prepared at c that carries the
// load [Pa] by its contacts, c - (c_e(load) - c_o) with c_e the inverse of
// Eq. (13). Such a packing is at rest under Eq. (13), where with the onset
// at c_o a dense one pushes its grains apart (2.6e5 Pa at Case 3's 0.58)
// and a loose one carries only part of its weight (Case 2's 0.553: 90 of
// 380 Pa at the bed); a loose one's onset is below c_o.
// With stiffOnset, c_e(p_se(c) - load): the onset from which Eq. (13)'s
// increment carries the load.
double preparedOnset(double c, double load, const SettledContactParameters& s, const ModelParameters& p);

// Whether a packing prepared at c dilates when sheared: whether it is
// denser than Eq. (13) needs to carry the load at its bed [Pa] (Case 3's
// 0.58: 2.6e5 Pa against 356). A looser one (Case 2's 0.553: 90 Pa against
// 380) contracts when sheared and has no prepared contacts to lose: it
// starts from c_o, as in the paper's model.
bool dilatantPacking(double c, double bedLoad, const ModelParameters& p);

// The onset of a packing above c_o after a shear strain D dt: it follows c
// down as the packing dilates, and relaxes towards c_o over the strain
// dilationStrain, c_o + (min(c*, c) - c_o) exp(-D dt / dilationStrain):
// a dense packing dilates where, and as far as, it is sheared.
double shearedOnset(double previous, double c, double strain,
                    const SettledContactParameters& s, const ModelParameters& p);

// Eq. (13) with its onset at c*: p_se(c + c_o - c*) [Pa], and its
// derivative in c; with stiffOnset and c* > c_o, p_se(c) - p_se(c*) for c
// above c*. With c* = c_o, Eq. (13) itself either way.
double settledElasticPressure(double c, double onset, const SettledContactParameters& s,
                              const ModelParameters& p);
double settledElasticPressureDerivative(double c, double onset, const SettledContactParameters& s,
                                        const ModelParameters& p);

}  // namespace gc::closures
