#include "ContourMetrics.hpp"

#include "Interpolation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gc::diagnostics {

namespace {

// Columns: runs of samples with the same x (within tol), each sorted by y.
std::vector<std::vector<CellSample>> splitIntoColumns(std::vector<CellSample> cells) {
    std::sort(cells.begin(), cells.end(), [](const CellSample& a, const CellSample& b) {
        return a.x < b.x || (a.x == b.x && a.y < b.y);
    });
    const double span = cells.back().x - cells.front().x;
    const double tol = 1e-6 * std::max(span, 1e-3);
    std::vector<std::vector<CellSample>> columns;
    for (const auto& cell : cells) {
        if (columns.empty() || cell.x - columns.back().front().x > tol) columns.emplace_back();
        columns.back().push_back(cell);
    }
    for (auto& col : columns) {
        std::sort(col.begin(), col.end(),
                  [](const CellSample& a, const CellSample& b) { return a.y < b.y; });
    }
    return columns;
}

// Where a linear profile from (a, ca) to (b, cb) passes `level`.
double crossing(double a, double ca, double b, double cb, double level) {
    return a + (ca - level) / (ca - cb) * (b - a);
}

double columnHeight(const std::vector<CellSample>& col, double level, double yTop) {
    for (std::size_t k = col.size(); k-- > 0;) {
        if (col[k].c < level) continue;
        if (k + 1 == col.size()) return yTop;
        return crossing(col[k].y, col[k].c, col[k + 1].y, col[k + 1].c, level);
    }
    return 0.0;
}

double columnMaximum(const std::vector<CellSample>& col) {
    double m = col.front().c;
    for (const auto& cell : col) m = std::max(m, cell.c);
    return m;
}

double runout(const std::vector<std::vector<CellSample>>& columns, double level) {
    for (std::size_t i = columns.size(); i-- > 0;) {
        const double ci = columnMaximum(columns[i]);
        if (ci < level) continue;
        if (i + 1 == columns.size()) return columns[i].front().x;
        return crossing(columns[i].front().x, ci, columns[i + 1].front().x,
                        columnMaximum(columns[i + 1]), level);
    }
    return 0.0;
}

}  // namespace

ContourMetrics contourMetrics(std::vector<CellSample> cells, double level, double yTop) {
    if (cells.empty()) throw std::invalid_argument("contourMetrics: no cells");
    const auto columns = splitIntoColumns(std::move(cells));
    ContourMetrics m;
    for (const auto& col : columns) {
        const double h = columnHeight(col, level, yTop);
        m.profile.push_back({col.front().x, h});
        m.height = std::max(m.height, h);
    }
    m.runout = runout(columns, level);
    return m;
}

double profileHeightAt(const std::vector<ProfilePoint>& profile, double x) {
    if (profile.empty() || x < profile.front().x || x > profile.back().x) return 0.0;
    return interpolateSorted(profile, x, [](const ProfilePoint& p) { return p.h; });
}

}  // namespace gc::diagnostics
