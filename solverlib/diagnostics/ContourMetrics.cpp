#include "ContourMetrics.hpp"

#include "Interpolation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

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

// The deposit: the run of adjacent columns that reach `level`, from the
// first such column (the column's wall side) to the first one that does
// not; [begin, end) of column indices, empty when no column reaches it.
std::pair<std::size_t, std::size_t> depositColumns(const std::vector<std::vector<CellSample>>& columns,
                                                   double level) {
    std::size_t begin = 0;
    while (begin < columns.size() && columnMaximum(columns[begin]) < level) ++begin;
    std::size_t end = begin;
    while (end < columns.size() && columnMaximum(columns[end]) >= level) ++end;
    return {begin, end};
}

// Where the column maximum of c falls through `level` past the deposit's
// last column; that column's centre when the deposit reaches the far wall.
double runout(const std::vector<std::vector<CellSample>>& columns, std::size_t end, double level) {
    const std::size_t last = end - 1;
    if (end == columns.size()) return columns[last].front().x;
    return crossing(columns[last].front().x, columnMaximum(columns[last]),
                    columns[end].front().x, columnMaximum(columns[end]), level);
}

}  // namespace

ContourMetrics contourMetrics(std::vector<CellSample> cells, double level, double yTop) {
    if (cells.empty()) throw std::invalid_argument("contourMetrics: no cells");
    const auto columns = splitIntoColumns(std::move(cells));
    ContourMetrics m;
    for (const auto& col : columns) {
        m.profile.push_back({col.front().x, columnHeight(col, level, yTop)});
    }
    // H and L of the deposit only: grains carried apart from it (to the far
    // wall of a closed tank, say) do not make it taller or longer
    const auto [begin, end] = depositColumns(columns, level);
    if (begin == end) return m;
    for (std::size_t i = begin; i < end; ++i) m.height = std::max(m.height, m.profile[i].h);
    m.runout = runout(columns, end, level);
    return m;
}

double profileHeightAt(const std::vector<ProfilePoint>& profile, double x) {
    if (profile.empty() || x < profile.front().x || x > profile.back().x) return 0.0;
    return interpolateSorted(profile, x, [](const ProfilePoint& p) { return p.h; });
}

}  // namespace gc::diagnostics
