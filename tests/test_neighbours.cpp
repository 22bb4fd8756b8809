// The production neighbour machinery against brute force (after SWIFT's
// test27cells), and the reorder's promise that every state field follows its particle.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "kernel_cubic.hpp"
#include "test_support.hpp"
#include "world.hpp"

using namespace wisp;

namespace {
// 2,000 fluid particles at uniformly random places in the tank, walls as built.
World random_box() {
    World w(test::load("hydrostatic.toml", {"domain.tank=[0.4, 0.4]", "domain.fluid=[[0.0, 0.0, 0.4, 0.2]]",
                                            "domain.dr0=0.004"}));
    REQUIRE(w.fluid_count == 5000);
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> ux(0.0, 0.4), uz(0.0, 0.4);
    std::size_t kept = 0;
    for (std::size_t i = 0; i < w.ps.size(); ++i)
        if (w.ps.kind[i] == fluid) {
            w.ps.x[i] = ux(rng);
            w.ps.z[i] = uz(rng);
            w.ps.ux[i] = ux(rng) - 0.2;
            if (++kept > 2000) w.ps.kind[i] = dummy;   // only 2,000 stay fluid; the rest do nothing
        }
    return w;
}
}  // namespace

TEST_CASE("neighbour-list sums equal an all-pairs loop on 2,000 random particles (relative 1e-12)") {
    World w = random_box();
    w.sort();
    w.find_neighbours(w.max_skin());
    const ParticleStore& ps = w.ps;
    const CubicSpline k(w.settings.h());
    std::size_t checked = 0;
    double max_rel = 0.0;
    for_each_particle(w.grid, fluid, wall, [&](std::uint32_t i) {
        double rho_list = ps.mass[i] * k.W(0.0), gx_list = 0, div_list = 0;   // i's own term: the list leaves i out
        for (std::uint32_t e = w.neighbours.begin(i); e < w.neighbours.end(i); ++e) {
            const std::uint32_t j = w.neighbours.data()[e];
            const double dx = ps.x[i] - ps.x[j], dz = ps.z[i] - ps.z[j], r = std::hypot(dx, dz);
            rho_list += ps.mass[j] * k.W(r);
            gx_list += ps.mass[j] * k.F(r) * dx;
            div_list += ps.mass[j] * k.F(r) * (ps.ux[i] - ps.ux[j]) * dx;
        }
        double rho_all = 0, gx_all = 0, div_all = 0;
        for (std::size_t j = 0; j < ps.size(); ++j) {
            const double dx = ps.x[i] - ps.x[j], dz = ps.z[i] - ps.z[j], r = std::hypot(dx, dz);
            rho_all += ps.mass[j] * k.W(r);
            gx_all += ps.mass[j] * k.F(r) * dx;
            div_all += ps.mass[j] * k.F(r) * (ps.ux[i] - ps.ux[j]) * dx;
        }
        const double scale_g = std::fabs(gx_all) + 1e-6 * std::fabs(rho_all) / w.settings.h();
        max_rel = std::max({max_rel, std::fabs(rho_list - rho_all) / rho_all, std::fabs(gx_list - gx_all) / scale_g,
                            std::fabs(div_list - div_all) / (std::fabs(div_all) + 1e-300)});
#pragma omp atomic
        ++checked;
    });
    const auto walls = std::count(ps.kind.begin(), ps.kind.end(), wall);
    CHECK(checked == 2000 + static_cast<std::size_t>(walls));
    CHECK(max_rel < 1e-12);
}

TEST_CASE("the list holds exactly the other particles within its radius, over rebuilds that outgrow and leave room in its regions") {
    // Each block of cells writes into a region sized by its last build; squeezing the
    // particles makes blocks outgrow theirs (the build then runs again), spreading them
    // leaves room. Every build must hold, for each particle, exactly the other particles
    // within its radius, in index order (itself left out).
    World w = random_box();
    ParticleStore& ps = w.ps;
    const double radius = 2.0 * w.settings.h() + w.max_skin();
    for (const double squeeze : {1.0, 0.6, 0.6, 1.0 / 0.6, 1.0}) {
        CAPTURE(squeeze);
        for (std::size_t i = 0; i < ps.size(); ++i)
            if (ps.kind[i] == fluid || ps.kind[i] == dummy) ps.x[i] = 0.05 + squeeze * (ps.x[i] - 0.05);
        w.sort();
        w.find_neighbours(w.max_skin());
        std::size_t wrong = 0, lists = 0, last_end = 0;
        for (std::size_t i = 0; i < ps.size(); ++i) {
            last_end = std::max<std::size_t>(last_end, w.neighbours.end(i));
            if (ps.kind[i] != fluid && ps.kind[i] != wall) {
                wrong += w.neighbours.begin(i) != w.neighbours.end(i);   // no list
                continue;
            }
            std::vector<std::uint32_t> expected;
            for (std::uint32_t j = 0; j < ps.size(); ++j) {
                const double dx = ps.x[i] - ps.x[j], dz = ps.z[i] - ps.z[j];
                if (j != i && dx * dx + dz * dz < radius * radius) expected.push_back(j);
            }
            const std::vector<std::uint32_t> listed(w.neighbours.data() + w.neighbours.begin(i), w.neighbours.data() + w.neighbours.end(i));
            wrong += listed != expected;
            ++lists;
        }
        CHECK(lists > 2000);
        CHECK(wrong == 0);
        // The force pass reads a whole vector of entries from any particle's first.
        CHECK(last_end + pair_lanes <= w.neighbours.pair_count());
    }
}

TEST_CASE("the reorder keeps every state field of every particle, checked by id") {
    World w = random_box();
    ParticleStore& ps = w.ps;
    // Give every field of every particle a value of its own, then remember it by id.
    int field_index = 0;
    std::vector<std::vector<double>> by_id;
    ps.for_each_state_field([&](auto& field) {
        ++field_index;
        if (static_cast<void*>(&field) != static_cast<void*>(&ps.id) && static_cast<void*>(&field) != static_cast<void*>(&ps.kind) &&
            static_cast<void*>(&field) != static_cast<void*>(&ps.x) && static_cast<void*>(&field) != static_cast<void*>(&ps.z))
            for (std::size_t i = 0; i < field.size(); ++i)
                field[i] = static_cast<typename std::decay_t<decltype(field)>::value_type>((ps.id[i] * 7 + field_index) % 251);
    });
    ps.for_each_state_field([&](auto& field) {
        std::vector<double> copy(field.size());
        for (std::size_t i = 0; i < field.size(); ++i) copy[ps.id[i]] = static_cast<double>(field[i]);
        by_id.push_back(copy);
    });
    w.sort();
    std::size_t k = 0, mismatches = 0;
    ps.for_each_state_field([&](auto& field) {
        for (std::size_t i = 0; i < field.size(); ++i) mismatches += static_cast<double>(field[i]) != by_id[k][ps.id[i]];
        ++k;
    });
    CHECK(k == by_id.size());
    CHECK(mismatches == 0);
    // The order really changed, and index_of_id is its inverse.
    bool moved = false;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        moved |= ps.id[i] != i;
        CHECK(ps.index_of_id[ps.id[i]] == i);
    }
    CHECK(moved);
    // Sorted by (cell, kind): cells never decrease along the arrays.
    for (std::size_t i = 1; i < ps.size(); ++i)
        CHECK(w.grid.cell_of(ps.x[i - 1], ps.z[i - 1]) * 3 + ps.kind[i - 1] <= w.grid.cell_of(ps.x[i], ps.z[i]) * 3 + ps.kind[i]);
}

// The density pass takes one mass for all as a constant (World::common_mass) and gathers
// m_j otherwise, and reads the squared distances the list build wrote where it wrote them:
// each way must give the sum over the list (to round-off: the compiler may fuse this
// loop's multiply and add, which the pass keeps apart).
TEST_CASE("the summation density with one common mass and with masses that differ equals the list's sum (relative 1e-14)") {
    World w = random_box();
    const CubicSpline k(w.settings.h());
    const auto check_against_list = [&](double expected_common_mass, bool distances_from_list) {
        w.sort();
        PairFactors pair_F;
        w.find_neighbours(w.max_skin(), distances_from_list ? &pair_F : nullptr);
        CHECK(w.neighbours.holds_distances(pair_F) == distances_from_list);
        CHECK(w.common_mass() == expected_common_mass);
        const ParticleStore& ps = w.ps;
        std::vector<double> rho_pass(ps.size(), -1.0);
        summation_density(w, k, pair_F, [&](std::uint32_t i, double sum) { rho_pass[i] = sum; });
        CHECK(!w.neighbours.holds_distances(pair_F));   // taken: the next pass gathers positions
        std::size_t checked = 0;
        for (std::uint32_t i = 0; i < ps.size(); ++i) {
            if (ps.kind[i] != fluid && ps.kind[i] != wall) continue;
            double sum = ps.mass[i] * k.W_and_F(0.0f).W;   // i's own term: the list leaves i out
            for (std::uint32_t e = w.neighbours.begin(i); e < w.neighbours.end(i); ++e) {
                const std::uint32_t j = w.neighbours.data()[e];
                const double dx = ps.x[i] - ps.x[j], dz = ps.z[i] - ps.z[j];
                sum += ps.mass[j] * k.W_and_F(std::sqrt(static_cast<float>(dx * dx + dz * dz))).W;
            }
            const bool same = std::abs(rho_pass[i] - sum) <= 1e-14 * sum;
            checked += same;
            if (!same) CHECK(rho_pass[i] == doctest::Approx(sum).epsilon(1e-14));
        }
        CHECK(checked > 2000);
    };
    const double m = w.ps.mass[0];
    check_against_list(m, false);
    check_against_list(m, true);
    // One fluid particle of another mass: every mass is then gathered.
    for (std::size_t i = 0; i < w.ps.size(); ++i)
        if (w.ps.kind[i] == fluid) {
            w.ps.mass[i] = 3.0 * m;
            break;
        }
    check_against_list(0.0, false);
    check_against_list(0.0, true);
}
