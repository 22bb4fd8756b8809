#pragma once
// Cell grid and counting sort (DESIGN.md "Data"; count, scan, permute as in Cabana's
// LinkedCellList). Cells have the kernel support 2h as size. Particles are binned by
// (cell, kind), so inside each cell fluid comes first, then wall, then dummy: a pass
// over fluid targets is a range per cell, and once sorted, the three cells x-1..x+1 of
// a row are one contiguous index range.
#include <cstdint>
#include <vector>

#include "particle_store.hpp"

namespace wisp {

struct IndexRange {
    std::uint32_t begin, end;
};

class CellGrid {
public:
    // Covers [xmin, xmax] x [zmin, zmax]; particles beyond it are kept in the edge cells.
    void configure(double xmin, double zmin, double xmax, double zmax, double cell_size);

    // Counting sort by (cell, kind): order[new_index] = old_index; fills the cell offsets.
    void sort(const ParticleStore& ps, std::vector<std::uint32_t>& order);

    int cells_x() const { return ncx_; }
    int cells_z() const { return ncz_; }
    int cell_count() const { return ncx_ * ncz_; }
    int cell_of(double x, double z) const;

    // Particles of cell c with kind in [first, last].
    IndexRange range(int c, Kind first, Kind last) const {
        return {bin_start_[kind_count * c + first], bin_start_[kind_count * c + last + 1]};
    }
    // All particles of the cells (cx-1..cx+1, cz), clipped to the grid.
    IndexRange row(int cx, int cz) const;

private:
    double xmin_ = 0, zmin_ = 0, inv_cell_ = 1;
    int ncx_ = 0, ncz_ = 0;
    std::vector<std::uint32_t> bin_of_;     // per particle, scratch of sort()
    std::vector<std::uint32_t> bin_start_;  // kind_count * cells + 1 offsets
    std::vector<std::uint32_t> cursor_;     // next free slot per bin, scratch of sort()
};

// Reused buffers of reorder(), one per element type, so a warm run allocates nothing.
struct ReorderBuffers {
    std::vector<double> f64;
    std::vector<std::uint8_t> u8;
    std::vector<std::uint32_t> u32;
};

// Permutes every state field of `ps` so that new index i holds old index order[i].
void reorder(ParticleStore& ps, const std::vector<std::uint32_t>& order, ReorderBuffers& buffers);

}  // namespace wisp
