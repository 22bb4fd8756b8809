// The cut of a case into slabs along x for P ranks (src/ranks/decomposition.hpp): equal
// shares of the fluid and wall particles, no slab narrower than its halo, a clear refusal
// when P slabs do not fit; and how wisp reads the rank count a launcher gives it.
#include <doctest/doctest.h>

#include <cstdlib>
#include <numeric>
#include <string>
#include <vector>

#include "decomposition.hpp"
#include "errors.hpp"
#include "launch.hpp"
#include "test_support.hpp"

using namespace wisp;

TEST_CASE("slabs cut a uniform row of columns into equal shares, contiguous and covering it") {
    const std::vector<std::size_t> counts(12, 10);
    const Decomposition d = cut_into_slabs(counts, 3, 1, 0.0, 0.5);
    REQUIRE(d.slabs.size() == 3);
    for (int r = 0; r < 3; ++r) {
        CHECK(d.slabs[r].first_column == 4 * r);
        CHECK(d.slabs[r].end_column == 4 * r + 4);
        CHECK(d.slabs[r].particles == 40);
        CHECK(d.slabs[r].x0 == doctest::Approx(2.0 * r));
    }
    CHECK(d.imbalance() == 1.0);
}

TEST_CASE("a slab is never narrower than the halo, even where the particles crowd") {
    std::vector<std::size_t> counts(10, 0);
    counts[0] = 1000;   // all the water in the first column
    const Decomposition d = cut_into_slabs(counts, 4, 2, 0.0, 1.0);
    REQUIRE(d.slabs.size() == 4);
    int first = 0;
    for (const Slab& s : d.slabs) {
        CHECK(s.first_column == first);
        CHECK(s.end_column - s.first_column >= 2);
        first = s.end_column;
    }
    CHECK(first == 10);
    CHECK(d.slabs[0].particles == 1000);
    CHECK(d.imbalance() == doctest::Approx(4.0));
}

TEST_CASE("more ranks than the halo allows: refused, naming the rank count and the width in columns") {
    const std::vector<std::size_t> counts(7, 1);
    CHECK_THROWS_WITH_AS(cut_into_slabs(counts, 4, 2, 0.0, 1.0),
                         "4 ranks need slabs of at least 2 cell columns (the halo), and this case is 7 cell columns wide: "
                         "at most 3 ranks",
                         InputError);
    CHECK_NOTHROW(cut_into_slabs(counts, 3, 2, 0.0, 1.0));
}

TEST_CASE("case A on 1, 2 and 3 ranks: every fluid and wall particle in one slab, near-equal shares") {
    const World w(test::load("dambreak_wet.toml"));
    const std::vector<std::size_t> counts = particles_per_column(w);
    std::size_t total = 0;
    for (std::size_t i = 0; i < w.ps.size(); ++i) total += w.ps.kind[i] == fluid || w.ps.kind[i] == wall;
    CHECK(std::accumulate(counts.begin(), counts.end(), std::size_t{0}) == total);
    for (const int ranks : {1, 2, 3}) {
        CAPTURE(ranks);
        const Decomposition d = decompose(w, ranks);
        std::size_t held = 0;
        for (const Slab& s : d.slabs) held += s.particles;
        CHECK(held == total);
        CHECK(d.slabs.back().end_column == w.grid.cells_x());
        MESSAGE(ranks << " ranks: imbalance " << d.imbalance());
        // A column holds at most about 1 / 70 of case A's particles: the cut's rounding.
        CHECK(d.imbalance() < 1.07);
        CHECK(describe(d).find("# Decomposition over " + std::to_string(ranks) + " ranks") == 0);
    }
}

TEST_CASE("the rank count comes from the launcher's environment, 1 without one") {
    for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE", "OMPI_COMM_WORLD_RANK", "PMI_RANK", "PMIX_RANK"})
        unsetenv(name);
    CHECK(launched_ranks() == 1);
    CHECK(launched_rank() == 0);
    setenv("OMPI_COMM_WORLD_SIZE", "3", 1);
    setenv("OMPI_COMM_WORLD_RANK", "2", 1);
    CHECK(launched_ranks() == 3);
    CHECK(launched_rank() == 2);
    unsetenv("OMPI_COMM_WORLD_SIZE");
    unsetenv("OMPI_COMM_WORLD_RANK");
    setenv("PMI_SIZE", "2", 1);
    CHECK(launched_ranks() == 2);
    unsetenv("PMI_SIZE");
    CHECK(ranks_refusal(2).find("mpirun -np 2") != std::string::npos);
}
