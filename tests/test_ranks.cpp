// How P ranks share a case's cells (src/ranks/decomposition.hpp): contiguous ranges that
// cover the grid with equal shares of the particles; and how wisp reads the rank count a
// launcher gives it. test_across_ranks runs cases on several ranks.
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

TEST_CASE("case A on 1, 2 and 3 ranks: contiguous ranges of cells that cover the grid, near-equal shares") {
    const Settings s = test::load("dambreak_wet.toml");
    const World w(s);
    for (const int ranks : {1, 2, 3}) {
        CAPTURE(ranks);
        const Decomposition d = decompose(s, ranks);
        CHECK(d.shares.size() == static_cast<std::size_t>(ranks));
        std::size_t held = 0, fluid_held = 0;
        int next_cell = 0;
        for (const RankShare& share : d.shares) {
            CHECK(share.first_cell == next_cell);
            next_cell = share.end_cell;
            held += share.particles, fluid_held += share.fluid;
        }
        CHECK(next_cell == d.cells_x * d.cells_z);
        CHECK(held == w.ps.size());
        CHECK(fluid_held == w.fluid_count);
        MESSAGE(ranks << " ranks: imbalance " << d.imbalance());
        // The cut is off the mean by at most one cell's particles (about 1 / 200 of case A's).
        CHECK(d.imbalance() < 1.01);
        CHECK(describe(d).find("# Over " + std::to_string(ranks) + " ranks") == 0);
    }
    CHECK_THROWS_AS(decompose(s, 0), InputError);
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
