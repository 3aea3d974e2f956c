#include "CellList.H"

#include "error/error.H"

#include <climits>
#include <string>

namespace sphFoam
{
void CellList::build(const std::vector<dvec>& x, const CellGrid& grid)
{
    if (x.size() > std::size_t(INT_MAX) - 1)
    {
        throw FatalError("CellList: " + std::to_string(x.size())
                         + " particles in one set: more than the 2^31 the int indices hold");
    }
    grid_ = grid;
    const int n = int(x.size());
    const int nC = grid.nCells();

    cellOf_.resize(n);
    sorted_.resize(n);
    cellStart_.assign(std::size_t(nC) + 1, 0);

    const dvec* px = x.data();
    int* cell = cellOf_.data();
#pragma omp parallel for schedule(static) if (n > 200000)
    for (int i = 0; i < n; ++i)
    {
        cell[i] = grid.cellIndex(px[i]);
    }

    // Counting sort: histogram (shifted by one), prefix sum, stable scatter.
    int* start = cellStart_.data();
    for (int i = 0; i < n; ++i)
    {
        ++start[cell[i] + 1];
    }
    for (int c = 0; c < nC; ++c)
    {
        start[c + 1] += start[c];
    }
    cursor_.assign(cellStart_.begin(), cellStart_.end() - 1);
    int* cur = cursor_.data();
    int* s = sorted_.data();
    bool identity = true;
    for (int i = 0; i < n; ++i)
    {
        const int k = cur[cell[i]]++;
        s[k] = i;
        identity = identity && k == i;
    }
    inCellOrder_ = identity;
}

void CellList::afterApplyPermutation()
{
    const int n = size();
    cursor_.resize(n);
    for (int k = 0; k < n; ++k)
    {
        cursor_[k] = cellOf_[sorted_[k]];
    }
    cellOf_.swap(cursor_);
    for (int k = 0; k < n; ++k)
    {
        sorted_[k] = k;
    }
    inCellOrder_ = true;
}

std::size_t CellList::countPairs(const std::vector<dvec>& query, const std::vector<dvec>& x,
                                 double radius, bool excludeSelf) const
{
    if (x.size() != sorted_.size())
    {
        throw FatalError("CellList::countPairs: the list was built over " + std::to_string(sorted_.size())
                         + " positions, given " + std::to_string(x.size()));
    }
    const double r2 = radius*radius;
    const long nq = long(query.size());
    long count = 0;
#pragma omp parallel for schedule(static) reduction(+ : count)
    for (long i = 0; i < nq; ++i)
    {
        const dvec xi = query[i];
        long c = 0;
        forEachNeighbour(xi, [&](int j, const dvec& shift)
        {
            const dvec d = xi - (x[j] + shift);
            c += (magSqr(d) < r2 && !(excludeSelf && j == i)) ? 1 : 0;
        });
        count += c;
    }
    return std::size_t(count);
}

std::size_t CellList::countCandidates(const std::vector<dvec>& query) const
{
    const long nq = long(query.size());
    long count = 0;
#pragma omp parallel for schedule(static) reduction(+ : count)
    for (long i = 0; i < nq; ++i)
    {
        long c = 0;
        forEachNeighbourRange(query[i], [&](int begin, int end, const dvec&) { c += end - begin; });
        count += c;
    }
    return std::size_t(count);
}
} // namespace sphFoam
