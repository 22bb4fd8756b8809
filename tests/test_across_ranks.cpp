// A case run across MPI ranks gives the particles of the same case on one process
// (src/ranks/rank_team.hpp): bit for bit by WCSPH, and by ISPH to what hypre's sums by rank
// leave of a solve to 1e-12. Run by ctest under `mpirun -np 2` and `-np 3`; every rank runs
// every case twice, alone (MPI_COMM_SELF) and with the others (MPI_COMM_WORLD), and compares.
// Only CHECKs here, never REQUIRE: a rank that left a test case early would leave the
// others waiting in a collective call.
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>
#include <mpi.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "case_file.hpp"
#include "documented_figures.hpp"
#include "errors.hpp"
#include "key_walk.hpp"
#include "probes.hpp"
#include "pressure_poisson.hpp"
#include "simulation.hpp"
#include "test_support.hpp"

using namespace wisp;

namespace {

RankTeam all_ranks() { return RankTeam::of(MPI_COMM_WORLD); }

// The largest difference between two fingerprints' numbers, each over the largest magnitude
// of its column (positions, velocities, densities, pressures apart); 0 where they are equal
// as text, infinite where they differ in shape or one failed.
double fingerprint_difference(const std::string& a, const std::string& b) {
    if (a == b) return 0.0;
    if (a.rfind("failed", 0) == 0 || b.rfind("failed", 0) == 0) return INFINITY;
    std::istringstream sa(a), sb(b);
    std::vector<std::vector<double>> ca(8), cb(8);
    std::string la, lb;
    while (std::getline(sa, la)) {
        if (!std::getline(sb, lb)) return INFINITY;
        std::istringstream ra(la), rb(lb);
        double va = 0, vb = 0;
        for (std::size_t c = 0; ra >> va; ++c) {
            if (!(rb >> vb) || c >= ca.size()) return INFINITY;
            ca[c].push_back(va), cb[c].push_back(vb);
        }
    }
    double worst = 0.0;
    for (std::size_t c = 0; c < ca.size(); ++c) {
        if (ca[c].size() != cb[c].size()) return INFINITY;
        double scale = 0.0, diff = 0.0;
        for (std::size_t k = 0; k < ca[c].size(); ++k)
            scale = std::max(scale, std::fabs(ca[c][k])), diff = std::max(diff, std::fabs(ca[c][k] - cb[c][k]));
        if (diff > 0) worst = std::max(worst, scale > 0 ? diff / scale : INFINITY);
    }
    return worst;
}

// The settings of a walk run, or none where the reader refuses them.
bool load_walk(const char* base, const std::vector<std::string>& overrides, Settings& s) {
    try {
        s = load_case_text(base, "walk.toml", overrides);
        return true;
    } catch (const InputError&) {
        return false;
    }
}

}  // namespace

TEST_CASE("every key in every context: the same particles on P ranks as on one (ISPH within 1e-9 of a solve to 1e-12)") {
    int ranks = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &ranks);
    int compared = 0, identical = 0;
    double worst_isph = 0.0;
    for (const char* base : {walk::tank_case, walk::open_case}) {
        std::vector<std::vector<std::string>> runs = walk::contexts;
        for (const walk::KeyValue& k : walk::walked_keys())
            for (const std::vector<std::string>& scheme : {std::vector<std::string>{}, {"method.scheme=isph"}}) {
                std::vector<std::string> run = scheme;
                run.insert(run.end(), k.needs.begin(), k.needs.end());
                run.insert(run.end(), k.with.begin(), k.with.end());
                run.push_back(k.key + "=" + k.value);
                runs.push_back(run);
            }
        for (std::vector<std::string> run : runs) {
            Settings s;
            if (!load_walk(base, run, s)) continue;
            if (s.method.scheme == SchemeKind::isph) {
                if (s.isph.solver == PpeBackendKind::eigen_bicgstab) {   // one process only: refused on several
                    CHECK_THROWS_AS(Simulation(s, all_ranks()), InputError);
                    continue;
                }
                const bool own_tolerance = std::any_of(run.begin(), run.end(), [](const std::string& o) {
                    return o.rfind("isph.tol", 0) == 0 || o.rfind("isph.max_iter", 0) == 0;
                });
                if (!own_tolerance) run.push_back("isph.tol=1e-12");
                if (!load_walk(base, run, s)) continue;
            }
            std::ostringstream name;
            for (const std::string& o : run) name << o << "; ";
            CAPTURE(name.str());
            const std::string alone = walk::run_fingerprint(s), together = walk::run_fingerprint(s, all_ranks());
            ++compared;
            if (s.method.scheme == SchemeKind::wcsph) {
                CHECK(alone == together);
            } else if (alone.rfind("failed", 0) == 0) {
                CHECK(together.rfind("failed", 0) == 0);   // the failure found on every rank
            } else {
                // To the solve's tolerance: 1e-12 unless the run sets its own (1e-6: within
                // 1e-5); a solve cut short by isph.max_iter is not converged, and not compared.
                const double d = fingerprint_difference(alone, together);
                const bool cut_short = s.isph.max_iter < 10;
                if (!cut_short) CHECK(d <= std::max(1e-9, 10.0 * s.isph.tol));
                if (!cut_short && s.isph.tol <= 1e-12) worst_isph = std::max(worst_isph, d);
            }
            identical += alone == together;
        }
    }
    MESSAGE(ranks << " ranks: " << compared << " runs compared, " << identical << " identical; ISPH's largest difference "
                  << worst_isph << " (solves to 1e-12)");
    CHECK(compared > 200);
    test::figure("across_ranks.walk_isph", worst_isph);
}

// ISPH's runs on P ranks part from the one-rank run: hypre sums its inner products rank by
// rank, which moves each solve by round-off (about 1e-13 of the pressure), and the flow
// grows such a difference step by step (measured at dr0 = 0.01: 1e-13 after 20 steps,
// 4e-9 to 6e-8 after 50, 1e-7 to 2e-6 after 100, docs/guide.md, "Runs across ranks").
TEST_CASE("case A on P ranks: WCSPH's probes bit for bit over 200 steps, ISPH's (BoomerAMG, Jacobi to 1e-12) within 1e-9 over 20") {
    for (const std::string scheme : {"wcsph", "isph-boomeramg", "isph-jacobi"}) {
        CAPTURE(scheme);
        const bool isph = scheme != "wcsph";
        for (const int steps : {20, 50, 100, 200}) {
            std::vector<std::string> overrides = {"time.max_steps=" + std::to_string(steps), "domain.dr0=0.01"};
            if (isph)
                overrides.insert(overrides.end(), {"method.scheme=isph", "isph.tol=1e-12",
                                                   "isph.preconditioner=" + std::string(scheme == "isph-jacobi" ? "jacobi" : "boomeramg")});
            const Settings s = test::load("dambreak_wet.toml", overrides);
            std::vector<double> probes[2];
            double t[2] = {0, 0};
            for (int together = 0; together < 2; ++together) {
                Simulation sim(s, together ? all_ranks() : RankTeam::single());
                sim.run(nullptr, false);
                evaluate_probes(sim.world(), probes[together]);
                t[together] = sim.world().t;
            }
            CHECK(probes[0].size() == probes[1].size());
            double worst = std::fabs(t[0] - t[1]) / t[0];
            for (std::size_t k = 0; k < std::min(probes[0].size(), probes[1].size()); ++k)
                worst = std::max(worst, std::fabs(probes[0][k] - probes[1][k]) / std::max(std::fabs(probes[0][k]), 1e-300));
            MESSAGE(scheme << ", " << steps << " steps: probes' and clock's largest relative difference " << worst);
            if (!isph) CHECK(worst == 0.0);
            else if (steps == 20) test::figure("across_ranks.case_a_isph_20_steps", worst);
        }
    }
}

// BoomerAMG's hierarchy serves later steps on P ranks as on one (isph.amg_reuse_steps): the
// rows go to the layout frozen at the set-up and their pressure comes back
// (src/pressure/frozen_row_layout.hpp). Run step by step, so that each solve's report is
// seen: set-ups as rare as on one rank, and the same pressures to what the tolerance allows.
TEST_CASE("ISPH with BoomerAMG on P ranks reuses its hierarchy across steps, and solves the same systems") {
    const int steps = 40;
    const Settings s = test::load("dambreak_wet.toml", {"domain.dr0=0.01", "method.scheme=isph", "isph.preconditioner=boomeramg",
                                                        "isph.tol=1e-8"});
    int setups[2] = {0, 0}, reused_iterations[2] = {0, 0};
    std::vector<double> probes[2];
    for (int together = 0; together < 2; ++together) {
        Simulation sim(s, together ? all_ranks() : RankTeam::single());
        for (int k = 1; k <= steps; ++k) {
            sim.world().settings.time.max_steps = k;
            sim.run(nullptr, false);
            const SolveReport r = sim.scheme().last_solve();
            CHECK(r.converged);
            setups[together] += r.set_up;
            if (!r.set_up) reused_iterations[together] += r.iterations;
        }
        evaluate_probes(sim.world(), probes[together]);
    }
    MESSAGE("BoomerAMG set-ups in " << steps << " solves: " << setups[0] << " on one rank, " << setups[1]
                                    << " on these ranks; iterations of the reused solves " << reused_iterations[0] << ", "
                                    << reused_iterations[1]);
    CHECK(setups[1] < steps / 2);   // before the frozen layout: one a solve
    CHECK(setups[1] <= 2 * setups[0] + 1);
    CHECK(reused_iterations[1] <= 2 * reused_iterations[0] + steps);   // the reused hierarchy still fits its rows
    double worst = 0.0;
    CHECK(probes[0].size() == probes[1].size());
    for (std::size_t k = 0; k < std::min(probes[0].size(), probes[1].size()); ++k)
        worst = std::max(worst, std::fabs(probes[0][k] - probes[1][k]) / std::max(std::fabs(probes[0][k]), 1.0));
    MESSAGE("probes' largest relative difference " << worst);
    CHECK(worst < 1e-5);   // solves to 1e-8; a row put in the wrong place would move them by O(1)
}

// PPE rows that reach no free-surface row are set to P = 0 (PressurePoisson::pin_islands);
// a set that spans ranks must be found whole, as on one rank. The still tank with every
// surface flag taken away is one such set, across every rank; one surface particle at its
// top anchors all of it, through the other ranks' rows.
TEST_CASE("PPE rows cut off from the free surface: the same rows set to P = 0 on P ranks as on one") {
    const Settings s = test::load("hydrostatic.toml", {"method.scheme=isph", "method.density=summation"});
    for (int together = 0; together < 2; ++together) {
        CAPTURE(together);
        World w(s, together ? all_ranks() : RankTeam::single());
        PairFactors pair_F;
        test::perturb_and_prepare(w, pair_F);
        std::fill(w.ps.surface.begin(), w.ps.surface.end(), 0);
        LinearSystem system;
        PressurePoisson none, one;
        none.assemble(w, pair_F, s.physics.rho0, 0.01 * s.h() * s.h(), 1e-3, nullptr, system);
        CHECK(w.team.sum(static_cast<std::size_t>(none.pinned_rows())) == static_cast<std::size_t>(system.global_rows));
        std::size_t top = 0;   // the highest fluid particle (every rank holds every particle)
        while (w.ps.kind[top] != fluid) ++top;
        for (std::size_t i = top; i < w.ps.size(); ++i)
            if (w.ps.kind[i] == fluid && w.ps.z[i] > w.ps.z[top]) top = i;
        w.ps.surface[top] = 1;
        one.assemble(w, pair_F, s.physics.rho0, 0.01 * s.h() * s.h(), 1e-3, nullptr, system);
        CHECK(w.team.sum(static_cast<std::size_t>(one.pinned_rows())) == 0);
    }
}

TEST_CASE("a run that diverges on P ranks stops on every rank with the one-rank message") {
    // The column thrown at the floor far faster than the sound speed allows.
    const Settings s = test::load("dambreak_wet.toml", {"domain.dr0=0.02", "domain.initial_velocity_gradient=[[0.0, 0.0], [0.0, -400.0]]"});
    std::string message[2];
    for (int together = 0; together < 2; ++together) {
        Simulation sim(s, together ? all_ranks() : RankTeam::single());
        try {
            sim.run(nullptr, false);
        } catch (const RunFailure& e) {
            message[together] = e.what();
        }
    }
    CHECK(message[0].find("run diverged at step") == 0);
    CHECK(message[0] == message[1]);
}

int main(int argc, char** argv) {
    int provided = 0;
    MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    omp_set_num_threads(1);   // 2 and 3 ranks on the 2-core machine
    doctest::Context context(argc, argv);
    if (rank != 0) context.setOption("out", "/dev/null");   // one report; every rank's failures count
    const int failed = context.run();
    int any = failed != 0, anywhere = 0;
    MPI_Allreduce(&any, &anywhere, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    MPI_Finalize();
    return anywhere;
}
