#include "cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace wisp {

void CellGrid::configure(double xmin, double zmin, double xmax, double zmax, double cell_size, int reach) {
    reach_ = reach;
    xmin_ = xmin;
    zmin_ = zmin;
    inv_cell_ = 1.0 / cell_size;
    ncx_ = std::max(1, static_cast<int>(std::ceil((xmax - xmin) * inv_cell_)));
    ncz_ = std::max(1, static_cast<int>(std::ceil((zmax - zmin) * inv_cell_)));
    bin_start_.assign(static_cast<std::size_t>(kind_count) * cell_count() + 1, 0);
}

int CellGrid::cell_of(double x, double z) const {
    // Clamping keeps columns adjacent, so neighbours are still found for a particle
    // that has left the grid (a splash above the tank); only the search gets slower.
    const int cx = std::clamp(static_cast<int>(std::floor((x - xmin_) * inv_cell_)), 0, ncx_ - 1);
    const int cz = std::clamp(static_cast<int>(std::floor((z - zmin_) * inv_cell_)), 0, ncz_ - 1);
    return cz * ncx_ + cx;
}

IndexRange CellGrid::row(int cx, int cz) const {
    const int first = cz * ncx_ + std::max(cx - reach_, 0);
    const int last = cz * ncx_ + std::min(cx + reach_, ncx_ - 1);
    return {bin_start_[kind_count * first], bin_start_[kind_count * (last + 1)]};
}

namespace {
// a[b] becomes a[0] + ... + a[b], for b < count: each thread sums its share, then scans it
// from the total of the shares before it (the same sums in any split: they are integers).
void inclusive_scan_on_team(std::uint32_t* a, std::size_t count) {
    std::vector<std::uint32_t> share_total(static_cast<std::size_t>(std::max(1, omp_get_max_threads())) + 1, 0);
#pragma omp parallel
    {
        const std::size_t threads = static_cast<std::size_t>(omp_get_num_threads());
        const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
        const std::size_t begin = count * t / threads, end = count * (t + 1) / threads;
        std::uint32_t total = 0;
        for (std::size_t b = begin; b < end; ++b) total += a[b];
        share_total[t + 1] = total;
#pragma omp barrier
        std::uint32_t running = 0;
        for (std::size_t s = 0; s <= t; ++s) running += share_total[s];
        for (std::size_t b = begin; b < end; ++b) a[b] = running += a[b];
    }
}
}  // namespace

void CellGrid::sort(const ParticleStore& ps, std::vector<std::uint32_t>& order, std::vector<std::uint32_t>& bin_of) {
    const std::size_t n = ps.size();
    const std::size_t bins = bin_start_.size() - 1;
    bin_of.resize(n);
    order.resize(n);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
        bin_of[i] = static_cast<std::uint32_t>(kind_count * cell_of(ps.x[i], ps.z[i]) + ps.kind[i]);
    // Count, scan, place: stable, so the order within a bin is the old order and the
    // result does not depend on the thread count. The bins (kind_count per cell, most of
    // them empty) outnumber the particles, so the passes over the bins run on the team:
    // bin_start_[b] counts bin b, becomes its end by the scan, and its start as the
    // particles are placed from the last one back.
    std::uint32_t* start = bin_start_.data();
#pragma omp parallel for schedule(static)
    for (std::size_t b = 0; b < bins; ++b) start[b] = 0;
    for (std::size_t i = 0; i < n; ++i) ++start[bin_of[i]];
    inclusive_scan_on_team(start, bins);
    start[bins] = static_cast<std::uint32_t>(n);
    for (std::size_t i = n; i-- > 0;) order[--start[bin_of[i]]] = static_cast<std::uint32_t>(i);

    // Blocks of cells with about n / blocks particles each, threads of them a rank (the
    // ranks agree on the thread count: main.cpp).
    const int blocks = ranks_ * std::max(1, omp_get_max_threads());
    block_cell_.assign(blocks + 1, cell_count());
    block_cell_[0] = 0;
    int c = 0;
    for (int b = 1; b < blocks; ++b) {   // the first cell that starts at or after n b / blocks
        const std::size_t goal = n * b / blocks;
        int past = cell_count();
        while (c < past) {
            const int mid = c + (past - c) / 2;
            if (bin_start_[kind_count * mid] < goal) c = mid + 1;
            else past = mid;
        }
        block_cell_[b] = c;
    }
}

namespace {
template <class T>
void permute(std::vector<T>& field, const std::vector<std::uint32_t>& order, std::vector<T>& scratch) {
    const std::size_t n = field.size();
    scratch.resize(n);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) scratch[i] = field[order[i]];
    field.swap(scratch);
}
}  // namespace

void reorder(ParticleStore& ps, const std::vector<std::uint32_t>& order, std::vector<std::uint8_t>& bytes) {
    ps.for_each_state_field([&](auto& field) {
        using T = typename std::decay_t<decltype(field)>::value_type;
        if constexpr (std::is_same_v<T, double>) permute(field, order, ps.ux_n);   // scratch (ax may be state)
        else if constexpr (std::is_same_v<T, std::uint8_t>) permute(field, order, bytes);
        else permute(field, order, ps.index_of_id);
    });
    ps.rebuild_index_of_id();
}

}  // namespace wisp
