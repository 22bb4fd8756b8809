#include "neighbour_list.hpp"

#include <omp.h>

#include <algorithm>

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace wisp {

namespace {
// Entries a row scan may write past its last candidate: the vector scan stores whole
// vectors of indices, so a region keeps this much room beyond a row's candidates.
constexpr std::size_t row_overhang = 8;

#if defined(__AVX512F__) && defined(__AVX512VL__)
// One row of candidate cells, [begin, end): writes from out[next] on every candidate
// other than self within sqrt(r2) of (px, pz), and its squared distance rounded to float
// into out_d2[next] where out_d2 is given; returns the new next. Eight candidates at a time:
// their distances in one vector, the indices of those inside packed to the front of a
// vector (compress in a register, then one plain store of all eight) and next advanced by
// their count. The row's positions are contiguous, so they load without a gather. The
// same test in the same arithmetic as the scalar scan below.
[[gnu::noinline]] std::size_t scan_row(const double* x, const double* z, double px, double pz, double r2,
                                       std::uint32_t self, std::uint32_t begin, std::uint32_t end, std::uint32_t* out,
                                       float* out_d2, std::size_t next) {
    const __m256i vself = _mm256_set1_epi32(static_cast<int>(self));
    const __m512d vpx = _mm512_set1_pd(px), vpz = _mm512_set1_pd(pz), vr2 = _mm512_set1_pd(r2);
    const __m256i step = _mm256_set1_epi32(8);
    __m256i index = _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(begin)), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
    for (std::uint32_t j = begin; j < end; j += 8) {
        const __mmask8 valid = end - j >= 8 ? __mmask8(0xff) : __mmask8((1u << (end - j)) - 1);
        const __m512d dx = _mm512_sub_pd(vpx, _mm512_maskz_loadu_pd(valid, x + j));
        const __m512d dz = _mm512_sub_pd(vpz, _mm512_maskz_loadu_pd(valid, z + j));
        const __m512d d2 = _mm512_fmadd_pd(dx, dx, _mm512_mul_pd(dz, dz));
        const __mmask8 inside = _mm512_mask_cmp_pd_mask(valid, d2, vr2, _CMP_LT_OQ) & _mm256_cmpneq_epi32_mask(index, vself);
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + next), _mm256_maskz_compress_epi32(inside, index));
        if (out_d2) _mm256_storeu_ps(out_d2 + next, _mm256_maskz_compress_ps(inside, _mm512_maskz_cvtpd_ps(inside, d2)));
        next += static_cast<std::size_t>(__builtin_popcount(inside));
        index = _mm256_add_epi32(index, step);
    }
    return next;
}
#else
// One row of candidate cells, [begin, end): writes from out[next] on every candidate
// other than self within sqrt(r2) of (px, pz), and its squared distance rounded to float
// into out_d2[next] where out_d2 is given; returns the new next. The compaction is branch-free
// (write always, advance when inside), as whether a candidate is inside is close to a
// coin toss for the branch predictor. Kept out of line: inlined into the block loop, its
// pointers were spilled to the stack and reloaded on every candidate (list build +25 %).
[[gnu::noinline]] std::size_t scan_row(const double* x, const double* z, double px, double pz, double r2,
                                       std::uint32_t self, std::uint32_t begin, std::uint32_t end, std::uint32_t* out,
                                       float* out_d2, std::size_t next) {
    for (std::uint32_t j = begin; j < end; ++j) {
        const double dx = px - x[j], dz = pz - z[j];
        const double d2 = dx * dx + dz * dz;
        out[next] = j;
        if (out_d2) out_d2[next] = static_cast<float>(d2);
        next += (d2 < r2) & (j != self);
    }
    return next;
}
#endif

// The same, counting only (a region that is full).
[[gnu::noinline]] std::size_t count_row(const double* x, const double* z, double px, double pz, double r2,
                                        std::uint32_t self, std::uint32_t begin, std::uint32_t end, std::size_t next) {
    for (std::uint32_t j = begin; j < end; ++j) {
        const double dx = px - x[j], dz = pz - z[j];
        next += (dx * dx + dz * dz < r2) & (j != self);
    }
    return next;
}

// Writes from slot[k] on every particle j != i within `radius` of particle i, in index order,
// while the region (up to slot[limit]) has room for a cell row's candidates; returns the
// new k. Once out of room (full is then set) it only counts, for the rest of the block
// too, so k is still the size the region needed.
std::size_t gather_neighbours(const ParticleStore& ps, const CellGrid& grid, std::uint32_t i, double radius2,
                              std::uint32_t* slot, float* slot_d2, std::size_t k, std::size_t limit, bool& full,
                              std::size_t& widest_row) {
    const double xi = ps.x[i], zi = ps.z[i];
    const double* x = ps.x.data();
    const double* z = ps.z.data();
    grid.for_each_candidate(xi, zi, [&](std::uint32_t begin, std::uint32_t end) {
        widest_row = std::max<std::size_t>(widest_row, end - begin);
        full = full || k + (end - begin) + row_overhang > limit;
        k = full ? count_row(x, z, xi, zi, radius2, i, begin, end, k)
                 : scan_row(x, z, xi, zi, radius2, i, begin, end, slot, slot_d2, k);
    });
    return k;
}
}  // namespace

void NeighbourList::build(const ParticleStore& ps, const CellGrid& grid, double radius, PairFactors* distances) {
    radius_ = radius;
    distances_ = distances;
    const double radius2 = radius * radius;
    const std::size_t n = ps.size();
    const int blocks = grid.blocks();
    begin_.resize(n), end_.resize(n);
    block_needed_.resize(blocks, 0);
    block_widest_row_.resize(blocks, 0);
    region_.resize(blocks + 1);
    block_fits_.assign(blocks, 1);   // another rank's blocks are built there (rank_team.hpp)
    // Each block fills a region of its own of the one list; the regions follow the blocks,
    // which are contiguous in index, so the list is the same for any thread count. A
    // region is what the block needed last time, a fiftieth more, and its widest row of
    // candidate cells (a row is written whole before it is compacted) with the vector
    // scan's overhang. A block that outgrows its region counts what it needs, and the build
    // is done again with regions of that size, which then fit (so the first build runs
    // twice). A fiftieth is ample: the list changes little in a step, and case A, the dry
    // dam break and Buchner's by either scheme ran with no second build after the first (a
    // thousandth: a second build in one ISPH step in 8 and one WCSPH step in 55 of case A);
    // a tenth held 13 B a particle more at 350 k.
    for (bool fits = false; !fits;) {
        region_[0] = 0;
        for (int b = 0; b < blocks; ++b)
            region_[b + 1] = region_[b] + block_needed_[b] + block_needed_[b] / 50 + block_widest_row_[b] + row_overhang;
        nbr_.resize(region_[blocks] + pair_lanes);
        std::uint32_t* slot = nbr_.data();
        if (distances) distances->resize(nbr_.size());
        float* slot_d2 = distances ? distances->data() : nullptr;
        for_each_block_index(grid, [&](int b) {
            const std::size_t limit = region_[b + 1];
            std::size_t k = region_[b];
            bool full = false;
            std::size_t widest_row = 0;
            const std::uint32_t first = grid.block_first_particle(b), last = grid.block_first_particle(b + 1);
            for (std::uint32_t i = first; i < last; ++i) {
                begin_[i] = static_cast<std::uint32_t>(std::min(k, limit));
                if (ps.kind[i] == fluid || ps.kind[i] == wall) k = gather_neighbours(ps, grid, i, radius2, slot, slot_d2, k, limit, full, widest_row);
                end_[i] = static_cast<std::uint32_t>(std::min(k, limit));
            }
            block_fits_[b] = !full;
            block_needed_[b] = k - region_[b];
            block_widest_row_[b] = widest_row;
        });
        fits = std::all_of(block_fits_.begin(), block_fits_.begin() + blocks, [](char f) { return f != 0; });
    }
}

}  // namespace wisp
