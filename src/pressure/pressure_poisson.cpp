#include "pressure_poisson.hpp"

#include <omp.h>

#include <algorithm>
#include <limits>
#include <tuple>
#include <unordered_map>
#include <utility>

#include "kernel_correction.hpp"
#include "rank_team.hpp"

namespace wisp {

namespace {

// a_ij of Eq. 18 as a row of A (docs: pressure_poisson.hpp), > 0: 8 m_j / (2 rho0)^2
// (-r_ij . grad W) / (r^2 + eta^2), with coefficient = 8 / (2 rho0)^2 and F r2 = r_ij . grad W.
inline double laplacian_weight(double coefficient, double m_j, double F, double r2, double eta2) {
    return -coefficient * m_j * F * r2 / (r2 + eta2);
}

// Below this determinant of the moment matrix (1 in a full lattice support) a row keeps
// Brookshaw's form. At the kernel correction's 0.1, a thin jet up a mirror wall (test_walls,
// 60 particles) diverged at step 196 with DV or DI: the correction, fitted to a few
// neighbours, turned coefficients negative enough to break the solve; 0.2-0.5 ran it, and
// the still tank is the same at 0.3 (its rows all lie above).
constexpr double consistent_rows_min_det = 0.3;

// isph.surface_laplacian = "consistent", for row i: q_i = L_i^T b_i with b_i = sum_j a_ij r_ij,
// where i has a fluid free-surface neighbour (else 0). The row's operator sum_j a_ij (P_i - P_j)
// gives b_i . grad P on a linear field where the support is cut off (zero where it is full);
// taking b_i . (L_i sum_j V_j (P_j - P_i) grad W_ij), the corrected gradient (Eq. 19), away
// turns each a_ij into a_ij + V_j F_ij q_i . r_ij, with the same columns.
std::pair<double, double> surface_consistency(const World& w, const PairFactors& pair_F, std::uint32_t i,
                                              double coefficient, double rho0, double eta2) {
    const ParticleStore& ps = w.ps;
    const std::uint32_t* nbr = w.neighbours.data();
    const std::uint32_t begin = w.neighbours.begin(i), end = w.neighbours.end(i);
    bool near_surface = false;
    for (std::uint32_t k = begin; k < end && !near_surface; ++k)
        near_surface = ps.surface[nbr[k]] && ps.kind[nbr[k]] == fluid;
    if (!near_surface) return {0.0, 0.0};   // most rows: one pass that stops at a surface neighbour
    double bx = 0.0, bz = 0.0;
    for (std::uint32_t k = begin; k < end; ++k) {
        const std::uint32_t j = nbr[k];
        if (ps.kind[j] == spilled) continue;
        const double dx = ps.x[i] - ps.x[j], dz = ps.z[i] - ps.z[j], r2 = dx * dx + dz * dz;
        const double a = laplacian_weight(coefficient, ps.mass[j], pair_F[k], r2, eta2);
        bx += a * dx, bz += a * dz;
    }
    Moments m = moment_matrix(w, i, pair_F, [&](std::uint32_t j) { return ps.mass[j] / rho0; });
    if (m.det() < consistent_rows_min_det) return {0.0, 0.0};   // a splash or a thin jet: Brookshaw's row
    std::swap(m.xz, m.zx);   // the transpose: L_i^T b = (M^T)^-1 b
    return m.corrected(bx, bz);
}

}  // namespace

// stable_row[row_of_[i]] = the rank of particle i's id among the rows' ids.
void PressurePoisson::number_rows_by_id(const ParticleStore& ps, int rows, std::vector<int>& stable_row) {
    const std::size_t n = ps.size();
    row_of_id_.assign(n, -1);   // ids run over 0 .. n-1 (particle_store.hpp)
    for (std::size_t i = 0; i < n; ++i)
        if (row_of_[i] >= 0) row_of_id_[ps.id[i]] = 0;   // marked as a row, numbered next
    int next = 0;
    for (int& r : row_of_id_)   // in id order, each visited once
        if (r == 0) r = next++;
    stable_row.resize(rows);
    for (std::size_t i = 0; i < n; ++i)
        if (row_of_[i] >= 0) stable_row[row_of_[i]] = row_of_id_[ps.id[i]];
}

template <bool kernel_corrected, bool consistent>
void PressurePoisson::assemble(const World& w, const PairFactors& pair_F, double rho0, double eta2,
                               double dt, const std::vector<double>* density_source, LinearSystem& system) {
    const ParticleStore& ps = w.ps;
    const std::size_t n = ps.size();
    row_of_.resize(n);
    // Rows are numbered over every particle in the cell sort's order, so that each rank's
    // rows, those of its blocks' particles, are one range: [first_row, first_row + rows)
    // of global_rows (rank_team.hpp; all of them on one rank). The CSR arrays hold this
    // rank's rows, their columns in the global numbering.
    const int first_block = w.grid.first_block(), end_block = w.grid.end_block();
    const auto [own_begin, own_end] = w.grid.rank_particles(w.team.rank());
    int global_rows = 0, first_row = 0, end_row = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (i == own_begin) first_row = global_rows;
        if (i == own_end) end_row = global_rows;
        row_of_[i] = ps.kind[i] == fluid || ps.kind[i] == wall ? global_rows++ : -1;
    }
    if (own_end == n) end_row = global_rows;
    if (own_begin == n) first_row = global_rows;
    const int rows = end_row - first_row;
    system.first_row = first_row;
    system.global_rows = global_rows;
    system.team = &w.team;
    if (system.number_rows_by_id && !w.team.many()) number_rows_by_id(ps, rows, system.stable_row);   // one rank
    else system.stable_row.clear();
    system.global_row_id.clear();
    if (system.number_rows_by_id && w.team.many()) {
        system.global_row_id.resize(global_rows);
        for (std::size_t i = 0; i < n; ++i)
            if (row_of_[i] >= 0) system.global_row_id[row_of_[i]] = static_cast<int>(ps.id[i]);
    }
    system.row_start.resize(rows + 1);
    anchored_.assign(rows, 0);
    system.rhs.resize(rows);
    system.solution.resize(rows);
    system.row_start[0] = 0;
    const int blocks = w.grid.blocks();
    block_entries_.resize(blocks);
    block_offset_.assign(blocks + 1, 0);
    block_count_.assign(blocks, 0);
    const double coefficient = 8.0 / (4.0 * rho0 * rho0);
    const std::uint32_t* nbr = w.neighbours.data();

    // Each block writes its rows straight into system.col and .value, from an offset that
    // leaves room for its longest possible rows (at most one entry per neighbour, plus the
    // diagonal); the blocks are then moved down in order to close the gaps. One copy of the
    // matrix, not a copy per block joined into a second one.
    for_each_block_index(w.grid, [&](int b) {   // block b's room, summed into offsets below
        std::size_t room = 0;
        for (std::uint32_t i = w.grid.block_first_particle(b), e = w.grid.block_first_particle(b + 1); i < e; ++i)
            if (row_of_[i] >= 0) room += w.neighbours.end(i) - w.neighbours.begin(i) + 1;
        block_offset_[b + 1] = room;
    });
    block_offset_[first_block] = 0;
    for (int b = first_block; b < end_block; ++b) block_offset_[b + 1] += block_offset_[b];
    system.col.resize(block_offset_[end_block]);
    system.value.resize(block_offset_[end_block]);

    for_each_block_index(w.grid, [&](int b) {
        int* cols = system.col.data() + block_offset_[b];
        double* values = system.value.data() + block_offset_[b];
        int count = 0;   // entries written by this block
        // Thread-local while in use (swapped out of and back into the member), so that no
        // two threads write vector headers that share a cache line.
        std::vector<std::pair<int, double>> entries;
        entries.swap(block_entries_[b]);
        const std::uint32_t first = w.grid.block_first_particle(b), last = w.grid.block_first_particle(b + 1);
        for (std::uint32_t i = first; i < last; ++i) {
            const int row = row_of_[i];
            if (row < 0) continue;
            const int local = row - first_row;
            system.solution[local] = ps.p[i];
            if (ps.surface[i]) {
                anchored_[local] = 1;
                cols[count] = row, values[count] = 1.0, ++count;
                system.rhs[local] = 0.0;
                system.row_start[local + 1] = count;
                continue;
            }
            entries.clear();
            double diagonal = 0.0, divergence = 0.0;
            double qx = 0.0, qz = 0.0;
            if constexpr (consistent) std::tie(qx, qz) = surface_consistency(w, pair_F, i, coefficient, rho0, eta2);
            const double uxi = ps.ux[i], uzi = ps.uz[i];   // a wall's: 0, or a moving wall's velocity
            for (std::uint32_t k = w.neighbours.begin(i), e = w.neighbours.end(i); k < e; ++k) {
                std::uint32_t j = nbr[k];
                if (ps.kind[j] == spilled) continue;
                const double dx = ps.x[i] - ps.x[j], dz = ps.z[i] - ps.z[j], r2 = dx * dx + dz * dz;
                const double F = pair_F[k];
                // Eq. 16: V_j (u*_j - u*_i) . grad W; wall and dummy particles hold u = 0 (a
                // moving wall's velocity), mirror images their fluid particle's mirrored u*.
                const double uxj = ps.ux[j], uzj = ps.uz[j];
                if constexpr (kernel_corrected) {   // grad W = F L_i r_ij
                    const double gx = ps.L_xx[i] * dx + ps.L_xz[i] * dz, gz = ps.L_zx[i] * dx + ps.L_zz[i] * dz;
                    divergence += ps.mass[j] / rho0 * F * ((uxj - uxi) * gx + (uzj - uzi) * gz);
                } else {
                    divergence += ps.mass[j] / rho0 * F * ((uxj - uxi) * dx + (uzj - uzi) * dz);
                }
                double a = laplacian_weight(coefficient, ps.mass[j], F, r2, eta2);
                if constexpr (consistent) a += ps.mass[j] / rho0 * F * (qx * dx + qz * dz);   // either sign
                if (ps.kind[j] == dummy) j = ps.index_of_id[ps.anchor[j]];
                if (j == i) continue;        // own dummies: P_j = P_i
                diagonal += a;
                if (!ps.surface[j]) entries.emplace_back(row_of_[j], -a);
                else anchored_[local] = 1;   // a Dirichlet neighbour (P = 0 known)
            }
            entries.emplace_back(row, diagonal);
            // One entry per column: several dummies can stand for one wall particle.
            std::sort(entries.begin(), entries.end());
            for (std::size_t e = 0; e < entries.size(); ++e) {
                if (e > 0 && entries[e].first == entries[e - 1].first) {
                    values[count - 1] += entries[e].second;
                } else {
                    cols[count] = entries[e].first, values[count] = entries[e].second, ++count;
                }
            }
            double source = divergence / dt;
            if (density_source) source += (*density_source)[i] / (dt * dt);
            system.rhs[local] = -source;
            system.row_start[local + 1] = count;
        }
        block_count_[b] = count;
        entries.swap(block_entries_[b]);
    });
    // Close the gaps, block after block: each moves down (or stays), never onto a block
    // not yet moved. Then its rows' starts count from the packed position.
    std::size_t packed = 0;
    for (int b = first_block; b < end_block; ++b) {
        const std::size_t from = block_offset_[b], count = block_count_[b];
        if (from != packed) {
            std::copy(system.col.begin() + from, system.col.begin() + from + count, system.col.begin() + packed);
            std::copy(system.value.begin() + from, system.value.begin() + from + count, system.value.begin() + packed);
        }
        block_offset_[b] = packed;
        packed += count;
    }
    system.col.resize(packed);
    system.value.resize(packed);
    for_each_block_index(w.grid, [&](int b) {
        const int base = static_cast<int>(block_offset_[b]);
        for (std::uint32_t i = w.grid.block_first_particle(b), e = w.grid.block_first_particle(b + 1); i < e; ++i)
            if (row_of_[i] >= 0) system.row_start[row_of_[i] - first_row + 1] += base;
    });
    pin_islands(system);
}

// Several ranks: the sets of each rank's rows (named by their root's global row) that
// entries between ranks join, found on every rank alike from two gathers: every entry between
// ranks, then each end's set and whether that set is anchored. A set joined to an anchored
// one is anchored; this rank's roots take that.
template <typename Root>
void PressurePoisson::anchor_across_ranks(const LinearSystem& system, const std::vector<std::pair<int, int>>& across, Root& root) {
    const int first_row = system.first_row, rows = system.rows();
    std::vector<int> mine;
    for (const auto& [r, g] : across) mine.push_back(first_row + r), mine.push_back(g);
    const std::vector<int> edges = system.team->gather(mine);
    std::vector<int> ends;   // (global row, its set, anchored) for this rank's rows at an entry's end
    for (const int g : edges)
        if (g >= first_row && g < first_row + rows) {
            const int set = root(g - first_row);
            ends.insert(ends.end(), {g, first_row + set, anchored_[set]});
        }
    const std::vector<int> all_ends = system.team->gather(ends);
    std::unordered_map<int, int> node_of_set, set_of_row;
    std::vector<int> parent;
    std::vector<char> anchored;
    for (std::size_t k = 0; k < all_ends.size(); k += 3) {
        set_of_row[all_ends[k]] = all_ends[k + 1];
        const auto [it, fresh] = node_of_set.try_emplace(all_ends[k + 1], static_cast<int>(parent.size()));
        if (fresh) parent.push_back(it->second), anchored.push_back(0);
        anchored[it->second] |= static_cast<char>(all_ends[k + 2]);
    }
    const auto find = [&](int v) {
        while (parent[v] != v) v = parent[v] = parent[parent[v]];
        return v;
    };
    for (std::size_t k = 0; k < edges.size(); k += 2) {
        const int a = find(node_of_set[set_of_row[edges[k]]]), b = find(node_of_set[set_of_row[edges[k + 1]]]);
        if (a != b) parent[b] = a, anchored[a] |= anchored[b];
    }
    for (const auto& [set, node] : node_of_set)
        if (set >= first_row && set < first_row + rows && anchored[find(node)]) anchored_[set - first_row] = 1;
}

// A set of rows that reach no free-surface particle through the matrix (a blob of a few
// particles cut off from the fluid, dense enough with its mirror images not to be flagged
// as surface) has only Neumann rows: the system is singular there, and BiCGSTAB diverges
// (a thin jet up a mirror wall, test_walls: 2 such rows, the solve at 1e228). Such a blob
// has free surface all round: its rows become P = 0, as surface rows are. Found by a
// union-find over this rank's rows (one pass over the entries); on several ranks the sets
// joined through other ranks' rows are then found together (anchor_across_ranks), so the
// same rows are pinned on any number of ranks. The pass runs on the
// threads, each over its own range of rows, linking the entries inside that range (so each
// touches only its range's links); the entries between ranges are linked after, by one
// thread (case A at dr0 = 0.0025, 2 threads: 0.2-0.5 ms a step, against 2.3-2.6 ms in one loop).
void PressurePoisson::pin_islands(LinearSystem& system) {
    const int rows = system.rows(), first_row = system.first_row;
    island_parent_.resize(rows);
    auto root = [&](int r) {
        while (island_parent_[r] != r) r = island_parent_[r] = island_parent_[island_parent_[r]];
        return r;
    };
    // Entries to another rank's row (column c + first_row) go with those between ranges.
    const auto link_row = [&](int r, int lo, int hi, std::vector<std::pair<int, int>>& between) {
        int a = root(r);   // kept a root: each link hangs the other set below it
        for (int e = system.row_start[r]; e < system.row_start[r + 1]; ++e) {
            const int c = system.col[e] - first_row;
            if (c < lo || c >= hi) between.emplace_back(r, c);
            else if (const int b = root(c); b != a) island_parent_[b] = a;
        }
    };
    const int ranges = std::max(1, std::min(omp_get_max_threads(), rows / 256));
    island_between_.resize(ranges);
#pragma omp parallel for schedule(static, 1) num_threads(ranges)
    for (int t = 0; t < ranges; ++t) {
        const int lo = static_cast<int>(static_cast<long>(rows) * t / ranges);
        const int hi = static_cast<int>(static_cast<long>(rows) * (t + 1) / ranges);
        island_between_[t].clear();
        for (int r = lo; r < hi; ++r) island_parent_[r] = r;
        for (int r = lo; r < hi; ++r) link_row(r, lo, hi, island_between_[t]);
    }
    std::vector<std::pair<int, int>> across;   // (local row, global row of another rank)
    for (const auto& between : island_between_)
        for (const auto& [r, c] : between) {
            if (c < 0 || c >= rows) across.emplace_back(r, c + first_row);
            else if (const int a = root(r), b = root(c); a != b) island_parent_[b] = a;
        }
    for (int r = 0; r < rows; ++r)   // a set is anchored if any of its rows is
        if (anchored_[r]) anchored_[root(r)] = 1;
    if (system.team && system.team->many()) anchor_across_ranks(system, across, root);
    for (int r = 0; r < rows; ++r) {
        if (anchored_[root(r)]) continue;
        for (int e = system.row_start[r]; e < system.row_start[r + 1]; ++e)
            system.value[e] = system.col[e] - first_row == r ? 1.0 : 0.0;
        system.rhs[r] = 0.0, system.solution[r] = 0.0;
        ++pinned_rows_;
    }
}

#define WISP_ASSEMBLE(corrected, consistent)                                                                \
    template void PressurePoisson::assemble<corrected, consistent>(const World&, const PairFactors&, double, double, \
                                                                   double, const std::vector<double>*, LinearSystem&);
WISP_ASSEMBLE(false, false)
WISP_ASSEMBLE(false, true)
WISP_ASSEMBLE(true, false)
WISP_ASSEMBLE(true, true)
#undef WISP_ASSEMBLE

void PressurePoisson::scatter(World& w, const LinearSystem& system, bool zero_negative_fluid, bool zero_negative_walls) const {
    ParticleStore& ps = w.ps;
    constexpr double none = -std::numeric_limits<double>::infinity();
    const double fluid_floor = zero_negative_fluid ? 0.0 : none, wall_floor = zero_negative_walls ? 0.0 : none;
    const int first_row = system.first_row;
    for_each_block(w.grid, [&](std::uint32_t begin, std::uint32_t end) {
        for (std::uint32_t i = begin; i < end; ++i)
            if (row_of_[i] >= 0)
                ps.p[i] = ps.surface[i] ? 0.0
                                        : std::max(system.solution[row_of_[i] - first_row], ps.kind[i] == wall ? wall_floor : fluid_floor);
    });
    w.share(ps.p);   // several ranks: every rank's rows, for the dummies and the gradient
    for_each_particle_of_all_ranks(w.grid, dummy, dummy, [&](std::uint32_t i) { ps.p[i] = ps.p[ps.index_of_id[ps.anchor[i]]]; });
}

}  // namespace wisp
