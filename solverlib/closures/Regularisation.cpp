#include "Regularisation.hpp"

#include <fmt/format.h>

namespace gc::closures {

void validate(const Regularisation& r, const ModelParameters& p) {
    if (!(r.DSmall > 0)) throw ParameterError("D_small", r.DSmall, "> 0");
    if (!(r.nuMax > 0)) throw ParameterError("nu_max", r.nuMax, "> 0");
    if (!(r.cGap > 0 && r.cGap < p.cc)) {
        throw ParameterError("c_gap", r.cGap, fmt::format("0 < c_gap < c_c ({:g})", p.cc));
    }
    if (!(r.cResidual > 0 && r.cResidual < 1e-2)) {
        throw ParameterError("c_residual", r.cResidual, "0 < c_residual < 0.01");
    }
    if (!(r.packingCompression >= 0)) {
        throw ParameterError("packing_compression", r.packingCompression, ">= 0");
    }
    if (!(r.packingCompressionCells >= 1)) {
        throw ParameterError("packing_compression_cells", r.packingCompressionCells, "a whole number >= 1");
    }
}

}  // namespace gc::closures
