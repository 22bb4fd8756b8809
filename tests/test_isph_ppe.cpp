// ISPH's pressure Poisson equation (docs/method.md section 5) through the production
// assembly (CSR, one row per fluid and wall particle) and hypre BiCGSTAB:
// - the assembled Eq. 18 Laplacian of x^2 + z^2 is 4 inside a lattice;
// - a manufactured Poisson problem, P = sin(pi x') sin(pi z') with Dirichlet walls, is
//   solved with an error that falls with resolution;
// - on still water from rest the projection gives the hydrostatic pressure, since
//   div(u*) / dt with u* = g dt is what the walls hold back. The first projection is
//   4.4 % low (the velocity field it starts from is not yet discretely consistent);
//   after the third the pressure is within docs/tests.md's figure (row `ppe.projection`).
//   (The whole ISPH run over 1 s is in test_hydrostatic.cpp.)
// - hypre and Eigen agree; a solve that cannot converge is reported or fails the run.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "density_error_source.hpp"
#include "isph.hpp"
#include "ppe_solver.hpp"
#include "pressure_poisson.hpp"
#include "kernel_cubic.hpp"
#include "documented_figures.hpp"
#include "test_support.hpp"

using namespace wisp;


// The Dirichlet problem on a lattice of spacing 1 / n: fluid rows at ((i + 1/2) dr0, (k +
// 1/2) dr0), i, k < n, inside walls at x = -dr0 / 2, x = 1 + dr0 / 2 and z = -dr0 / 2. The
// rectangle [-dr0/2, 1 + dr0/2] x [-dr0/2, 1 - dr0/2] has the walls and the top fluid row
// on its edge; they are the Dirichlet rows (P = 0, where the exact solution is 0).
struct PoissonLattice {
    World world;
    PairFactors pair_F;
    std::vector<int> row_of;   // particle -> row, as the assembly numbers them (-1: dummy)
    double dr0, Sx, Sz;

    explicit PoissonLattice(int n)
        : world(test::load("hydrostatic.toml", {"method.scheme=isph", "domain.dr0=" + std::to_string(1.0 / n),
                                                "domain.tank=[1.0, 1.2]", "domain.fluid=[[0.0, 0.0, 1.0, 1.0]]"})),
          dr0(1.0 / n), Sx(1.0 + dr0), Sz(1.0) {
        ParticleStore& ps = world.ps;
        world.sort();
        world.find_neighbours(0.0);
        summation_density(world, CubicSpline(world.settings.h()), pair_F, [&](std::uint32_t i, double sum) { ps.rho[i] = sum; });
        int rows = 0;
        for (std::size_t i = 0; i < ps.size(); ++i) {
            ps.surface[i] = ps.kind[i] != fluid || ps.z[i] > 1.0 - dr0;
            ps.ux[i] = ps.uz[i] = 0.0;
            row_of.push_back(ps.kind[i] == dummy ? -1 : rows++);
        }
    }
    double exact(std::size_t i) const {
        const double pi = 3.14159265358979323846;
        return std::sin(pi * (world.ps.x[i] + 0.5 * dr0) / Sx) * std::sin(pi * (world.ps.z[i] + 0.5 * dr0) / Sz);
    }
    LinearSystem assemble() const {
        LinearSystem system;
        PressurePoisson ppe;
        const double h = world.settings.h();
        ppe.assemble(world, pair_F, world.settings.physics.rho0, 0.01 * h * h, 1.0, nullptr, system);
        return system;
    }
};

TEST_CASE("the assembled Eq. 18 Laplacian of x^2 + z^2 is 4 inside a lattice") {
    const PoissonLattice lattice(40);
    const ParticleStore& ps = lattice.world.ps;
    const LinearSystem system = lattice.assemble();
    std::vector<double> q(system.rows());
    for (std::size_t i = 0; i < ps.size(); ++i)
        if (lattice.row_of[i] >= 0) q[lattice.row_of[i]] = ps.x[i] * ps.x[i] + ps.z[i] * ps.z[i];
    const double rho0 = lattice.world.settings.physics.rho0, margin = 3.0 * lattice.dr0;
    int checked = 0;
    double worst = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] != fluid || ps.x[i] < margin || ps.x[i] > 1.0 - margin || ps.z[i] < margin || ps.z[i] > 1.0 - margin)
            continue;
        const int row = lattice.row_of[i];
        double Aq = 0;   // A = -(Eq. 18), so the Laplacian is -rho0 (A q)
        for (int k = system.row_start[row]; k < system.row_start[row + 1]; ++k) Aq += system.value[k] * q[system.col[k]];
        worst = std::max(worst, std::fabs(-rho0 * Aq - 4.0));
        ++checked;
    }
    MESSAGE("largest |Laplacian - 4| over " << checked << " rows: " << worst);
    CHECK(checked > 1000);
    test::figure("ppe.laplacian", 100 * worst / 4.0);
}

TEST_CASE("a manufactured Poisson problem is solved through the PPE assembly and hypre, with the error falling with resolution") {
    // Laplacian of the exact solution: -pi^2 (1/Sx^2 + 1/Sz^2) P; the row reads A P = -Laplacian / rho0.
    // The total error falls towards a floor of about 1 %: at a fixed h / dr0 the lattice
    // sums of Eq. 18 miss the Laplacian by a constant factor (the 2 % of the test above),
    // which scales the whole solution. The shape error, what is left after the best scale,
    // falls at first order or better.
    std::vector<double> errors, shape;
    for (int n : {20, 40, 80}) {
        const PoissonLattice lattice(n);
        const ParticleStore& ps = lattice.world.ps;
        LinearSystem system = lattice.assemble();
        const double pi = 3.14159265358979323846, rho0 = lattice.world.settings.physics.rho0;
        const double k2 = pi * pi * (1.0 / (lattice.Sx * lattice.Sx) + 1.0 / (lattice.Sz * lattice.Sz));
        for (std::size_t i = 0; i < ps.size(); ++i) {
            const int row = lattice.row_of[i];
            if (row < 0) continue;
            system.rhs[row] = ps.surface[i] ? 0.0 : k2 * lattice.exact(i) / rho0;
            system.solution[row] = 0.0;
        }
        const SolveReport r = make_ppe_solver(PpeBackendKind::hypre_bicgstab, Preconditioner::boomeramg, 1e-10, 500)->solve(system);
        CHECK(r.converged);
        double sum2 = 0, pe = 0, ee = 0;
        int count = 0;
        for (std::size_t i = 0; i < ps.size(); ++i) {
            if (ps.kind[i] != fluid || ps.surface[i]) continue;
            const double P = system.solution[lattice.row_of[i]], E = lattice.exact(i);
            sum2 += (P - E) * (P - E), pe += P * E, ee += E * E, ++count;
        }
        // The shape error: what is left after the best scale c P_exact, c = (P . E) / (E . E).
        const double c = pe / ee, shape2 = sum2 - (1.0 - c) * (1.0 - c) * ee;
        errors.push_back(std::sqrt(sum2 / count));   // max |P| is 1
        shape.push_back(std::sqrt(std::max(0.0, shape2) / count));
        MESSAGE("dr0 = 1/" << n << ": RMS error " << errors.back() << ", best scale " << c << ", shape error " << shape.back()
                           << " (" << r.iterations << " BoomerAMG iterations)");
    }
    CHECK(errors[0] < 0.02);
    CHECK(errors[1] < errors[0]);
    CHECK(errors[2] < errors[1]);
    CHECK(shape[1] < 0.6 * shape[0]);
    CHECK(shape[2] < 0.6 * shape[1]);
}

TEST_CASE_TEMPLATE("ISPH projections of still water give the hydrostatic pressure (Jacobi and BoomerAMG)", P, std::integral_constant<int, 0>,
                   std::integral_constant<int, 1>) {
    const bool amg = P::value == 1;
    const Settings s = test::load("hydrostatic.toml", {"method.scheme=isph", "method.density=summation",
                                                       "domain.initial_pressure=zero", "viscosity.model=laminar",
                                                       // the step it was written for: Eq. 23's one C_t on the force bound
                                                       "time.courant_force=0.1",
                                                       "isph.tol=1e-8", amg ? "isph.preconditioner=boomeramg" : "isph.preconditioner=jacobi"});
    World w(s);
    Isph<CubicSpline, ViscosityModel::laminar> isph(s);
    for (int step = 0; step < 3; ++step) {
        isph.prepare(w);
        CHECK(isph.advance(w, 1.0) > 0.0);
    }
    const SolveReport r = isph.last_solve();
    MESSAGE((amg ? std::string("boomeramg") : std::string("jacobi")) << ": " << r.iterations << " iterations, ||r||/||b|| = " << r.residual);
    CHECK(r.converged);
    CHECK(r.residual <= 1e-8);
    CHECK(r.iterations > 0);
    const test::Profile p = test::hydrostatic_profile(w.ps, s);
    CHECK(p.count > 1000);
    test::figure("ppe.projection", 100 * p.rms);
    // Surface particles hold P = 0 exactly; dummies hold their wall particle's pressure.
    for (std::size_t i = 0; i < w.ps.size(); ++i) {
        if (w.ps.surface[i] && w.ps.kind[i] != dummy) CHECK(w.ps.p[i] == 0.0);
        if (w.ps.kind[i] == dummy) CHECK(w.ps.p[i] == w.ps.p[w.ps.index_of_id[w.ps.anchor[i]]]);
    }
}

TEST_CASE("a PPE solve that cannot converge within isph.max_iter is reported, and fails the run when asked") {
    const Settings s = test::load("hydrostatic.toml", {"method.scheme=isph", "method.density=summation",
                                                       "domain.initial_pressure=zero", "viscosity.model=laminar",
                                                       "isph.tol=1e-12", "isph.max_iter=2", "isph.on_no_converge=fail"});
    World w(s);
    Isph<CubicSpline, ViscosityModel::laminar> isph(s);
    isph.prepare(w);
    CHECK_THROWS_AS(isph.advance(w, 1.0), RunFailure);
    CHECK_FALSE(isph.last_solve().converged);
    CHECK(isph.last_solve().iterations == 2);
}

TEST_CASE("hypre and Eigen BiCGSTAB give the same pressure on the same PPE system") {
    const Settings s = test::load("hydrostatic.toml", {"method.scheme=isph", "method.density=summation",
                                                       "domain.initial_pressure=zero", "viscosity.model=laminar"});
    World w(s);
    PairFactors pair_F;
    test::perturb_and_prepare(w, pair_F);   // irregular positions: a system with some structure
    const double dt = 1e-3;
    for (std::size_t i = 0; i < w.ps.size(); ++i)
        if (w.ps.kind[i] == fluid) w.ps.uz[i] = -9.81 * dt;   // u* after one prediction from rest
    PressurePoisson ppe;
    LinearSystem a, b;
    ppe.assemble(w, pair_F, s.physics.rho0, 0.01 * s.h() * s.h(), dt, nullptr, a);
    b = a;
    const SolveReport ra = make_ppe_solver(PpeBackendKind::hypre_bicgstab, Preconditioner::jacobi, 1e-10, 5000)->solve(a);
    const SolveReport rb = make_ppe_solver(PpeBackendKind::eigen_bicgstab, Preconditioner::jacobi, 1e-10, 5000)->solve(b);
    MESSAGE("hypre " << ra.iterations << " iterations (" << ra.residual << "), Eigen " << rb.iterations << " ("
                     << rb.residual << ")");
    CHECK(ra.converged);
    CHECK(rb.converged);
    double diff2 = 0, norm2 = 0;
    for (int k = 0; k < a.rows(); ++k) {
        diff2 += (a.solution[k] - b.solution[k]) * (a.solution[k] - b.solution[k]);
        norm2 += a.solution[k] * a.solution[k];
    }
    CHECK(norm2 > 0);
    CHECK(std::sqrt(diff2 / norm2) < 1e-6);
}

// Rows follow the cell sort; stable_row numbers them by particle id, whatever the order.
std::vector<std::pair<std::uint32_t, int>> ids_and_stable_rows(const World& w, const LinearSystem& system) {
    std::vector<std::pair<std::uint32_t, int>> out;
    int row = 0;
    for (std::size_t i = 0; i < w.ps.size(); ++i)
        if (w.ps.kind[i] == fluid || w.ps.kind[i] == wall) out.emplace_back(w.ps.id[i], system.stable_row[row++]);
    std::sort(out.begin(), out.end());
    return out;
}

TEST_CASE("the PPE's rows are numbered by particle id, so the numbering survives the cell sort") {
    const Settings s = test::load("hydrostatic.toml", {"method.scheme=isph", "method.density=summation"});
    World w(s);
    PairFactors pair_F;
    PressurePoisson ppe;
    LinearSystem first, second;
    test::perturb_and_prepare(w, pair_F);
    ppe.assemble(w, pair_F, s.physics.rho0, 0.01 * s.h() * s.h(), 1e-3, nullptr, first);
    const auto numbered = ids_and_stable_rows(w, first);
    for (std::size_t k = 0; k < numbered.size(); ++k) REQUIRE(numbered[k].second == static_cast<int>(k));
    std::vector<std::uint32_t> order_before(w.ps.id.begin(), w.ps.id.end());
    test::perturb_and_prepare(w, pair_F);   // moved and sorted again: another particle order
    CHECK(std::vector<std::uint32_t>(w.ps.id.begin(), w.ps.id.end()) != order_before);
    ppe.assemble(w, pair_F, s.physics.rho0, 0.01 * s.h() * s.h(), 1e-3, nullptr, second);
    CHECK(ids_and_stable_rows(w, second) == numbered);
}

TEST_CASE("each PPE row holds its diagonal and one entry per column, and a hypre solve leaves the rows as they were") {
    // hypre is given exact row sizes and no copy of its own (ppe_solver_hypre.cpp): it merges
    // no repeated columns, and the rows are put in its layout in place and back after.
    const Settings s = test::load("hydrostatic.toml", {"method.scheme=isph", "method.density=summation"});
    World w(s);
    PairFactors pair_F;
    PressurePoisson ppe;
    LinearSystem system;
    test::perturb_and_prepare(w, pair_F);
    ppe.assemble(w, pair_F, s.physics.rho0, 0.01 * s.h() * s.h(), 1e-3, nullptr, system);
    int without_diagonal = 0, repeated = 0;
    for (int row = 0; row < system.rows(); ++row) {
        std::vector<int> cols(system.col.begin() + system.row_start[row], system.col.begin() + system.row_start[row + 1]);
        std::sort(cols.begin(), cols.end());
        without_diagonal += !std::binary_search(cols.begin(), cols.end(), row);
        repeated += std::adjacent_find(cols.begin(), cols.end()) != cols.end();
    }
    CHECK(system.rows() > 1000);
    CHECK(without_diagonal == 0);
    CHECK(repeated == 0);
    const std::vector<int> cols_before = system.col;
    const std::vector<double> values_before = system.value;
    for (const Preconditioner preconditioner : {Preconditioner::jacobi, Preconditioner::boomeramg}) {
        const auto solver = make_ppe_solver(PpeBackendKind::hypre_bicgstab, preconditioner, 1e-6, 500, 1);
        CHECK(solver->solve(system).iterations > 0);
        CHECK(system.col == cols_before);
        CHECK(system.value == values_before);
    }
}

// PressurePoisson's pin_islands: rows whose set reaches no free-surface particle (a blob
// the surface test did not flag) would make the system singular; they become P = 0 rows.
// The still tank with its flags: nothing pinned. With every flag cleared the whole tank is
// such a set: every row becomes the identity with rhs 0. With one surface particle: none.
TEST_CASE("PPE rows cut off from the free surface are set to P = 0, and only those") {
    const Settings s = test::load("hydrostatic.toml", {"method.scheme=isph", "method.density=summation"});
    World w(s);
    PairFactors pair_F;
    test::perturb_and_prepare(w, pair_F);
    auto assemble = [&](PressurePoisson& ppe, LinearSystem& system) {
        ppe.assemble(w, pair_F, s.physics.rho0, 0.01 * s.h() * s.h(), 1e-3, nullptr, system);
    };
    auto identity_rows = [](const LinearSystem& system) {
        int identity = 0;
        for (int row = 0; row < system.rows(); ++row) {
            bool is_identity = system.rhs[row] == 0.0;
            for (int e = system.row_start[row]; e < system.row_start[row + 1]; ++e)
                is_identity = is_identity && system.value[e] == (system.col[e] == row ? 1.0 : 0.0);
            identity += is_identity;
        }
        return identity;
    };
    PressurePoisson flagged, none, one;
    LinearSystem system;
    assemble(flagged, system);
    CHECK(flagged.pinned_rows() == 0);
    std::vector<std::uint8_t> flags(w.ps.surface.begin(), w.ps.surface.end());
    std::fill(w.ps.surface.begin(), w.ps.surface.end(), 0);
    assemble(none, system);
    CHECK(none.pinned_rows() == system.rows());
    CHECK(identity_rows(system) == system.rows());
    std::size_t top = 0;   // the highest fluid particle: a surface particle again
    while (w.ps.kind[top] != fluid) ++top;
    for (std::size_t i = top; i < w.ps.size(); ++i)
        if (w.ps.kind[i] == fluid && w.ps.z[i] > w.ps.z[top]) top = i;
    w.ps.surface[top] = 1;
    assemble(one, system);
    CHECK(one.pinned_rows() == 0);
    CHECK(identity_rows(system) == 1);
    std::copy(flags.begin(), flags.end(), w.ps.surface.begin());
}

// Solves systems of particles moved by `jitter` dr0 each (new sparsity and cell order each
// time) by a solver that sets BoomerAMG up every solve and one that reuses it, and
// checks that both converge to the same pressure. The last system has one row fewer.
// Returns the reusing solver's set-ups.
int compare_reuse(double jitter, int systems) {
    const Settings s = test::load("hydrostatic.toml", {"method.scheme=isph", "method.density=summation"});
    World w(s);
    PairFactors pair_F;
    PressurePoisson ppe;
    const auto fresh = make_ppe_solver(PpeBackendKind::hypre_bicgstab, Preconditioner::boomeramg, 1e-10, 500, 1);
    const auto reusing = make_ppe_solver(PpeBackendKind::hypre_bicgstab, Preconditioner::boomeramg, 1e-10, 500, 50);
    const double dt = 1e-3;
    int setups = 0, fresh_iterations = 0, reused_iterations = 0;
    test::perturb_and_prepare(w, pair_F);
    for (int n = 0; n < systems; ++n) {
        test::perturb_and_prepare(w, pair_F, jitter);
        for (std::size_t i = 0; i < w.ps.size(); ++i)
            if (w.ps.kind[i] == fluid) w.ps.uz[i] = -9.81 * dt;
        if (n == systems - 1) w.ps.kind[w.ps.index_of_id[0]] = spilled;
        LinearSystem a;
        ppe.assemble(w, pair_F, s.physics.rho0, 0.01 * s.h() * s.h(), dt, nullptr, a);
        LinearSystem b = a;
        const SolveReport ra = fresh->solve(a), rb = reusing->solve(b);
        CHECK(ra.converged);
        CHECK(rb.converged);
        CHECK(ra.set_up);
        if (n == 0 || n == systems - 1) CHECK(rb.set_up);   // the first, and a new row count
        setups += rb.set_up;
        fresh_iterations += ra.iterations, reused_iterations += rb.iterations;
        double diff2 = 0, norm2 = 0;
        for (int k = 0; k < a.rows(); ++k)
            diff2 += (a.solution[k] - b.solution[k]) * (a.solution[k] - b.solution[k]), norm2 += a.solution[k] * a.solution[k];
        CHECK(std::sqrt(diff2 / norm2) < 1e-7);
    }
    MESSAGE("moves of " << jitter << " dr0: " << systems << " systems, " << setups << " BoomerAMG set-ups with reuse, "
                        << reused_iterations << " iterations against " << fresh_iterations << " with a set-up every solve");
    return setups;
}

TEST_CASE("a BoomerAMG set-up reused over changing systems gives the fresh set-up's solution") {
    // Moves of a step's size: the hierarchy is kept for several solves.
    CHECK(compare_reuse(0.01, 10) < 10);
    // Moves of a fifth of dr0 each time: the kept hierarchy fails its bounded try, and the
    // set-up is redone and the solve repeated.
    compare_reuse(0.2, 6);
}

// DI's density-error source (src/schemes/density_error_source.hpp) on the still tank's lattice.
// Exact answers: Shepard's average of a uniform error is that error; of an error that
// alternates from particle to particle (the particle-scale noise the smoothing is for) it
// is the kernel's own ratio kappa = sum_o W(|o|) (-1)^(o_x + o_z) / sum_o W(|o|) over the
// lattice offsets o within 2h, per pass, where the support holds only rows that carry it;
// and the share of a step dt shorter than C_t sqrt(h / g) is dt over that step.
TEST_CASE("DI's source: a uniform error passes the smoothing, a particle-scale one is damped by the kernel's ratio") {
    const Settings s = test::load("hydrostatic.toml", {"method.scheme=isph", "isph.variant=di"});
    World w(s);
    ParticleStore& ps = w.ps;
    w.sort();
    w.find_neighbours(0.0);
    const CubicSpline kernel(s.h());
    PairFactors pair_F, pair_W;
    const FreeSurfaceTest surface(s);
    summation_density(w, kernel, pair_F, [&](std::uint32_t i, double sum) { ps.surface[i] = surface(ps, i, sum); }, &pair_W);
    const double dr0 = s.domain.dr0, h = s.h(), rho_rest = 1000.0, relaxation = s.isph.di_relaxation;
    DensityErrorSource source(s, rho_rest);
    REQUIRE(source.needs_pair_W());   // the default: one pass

    SUBCASE("a uniform error, in every row that carries it") {
        const double error = 0.01;
        for (std::size_t i = 0; i < ps.size(); ++i) ps.rho[i] = rho_rest * (1.0 - error);
        source.compute(w, pair_W, self_W(kernel));
        const std::vector<double> smoothed = source.for_step(w, 1.0);   // a long step: the whole share
        int carrying = 0;
        for (std::size_t i = 0; i < ps.size(); ++i) {
            if (smoothed[i] == 0.0) continue;   // near the surface, or a dummy
            ++carrying;
            CHECK(std::abs(smoothed[i] / (relaxation * error) - 1.0) < 1e-13);
        }
        CHECK(carrying > 900);   // of 1,200 fluid rows and the walls' beside them
        // A step a quarter of C_t sqrt(h / g) undoes a quarter of the share.
        const double reference = DensityErrorSource::reference_step(s);
        CHECK(reference == doctest::Approx(s.time.courant * std::sqrt(h / 9.81)).epsilon(1e-12));
        source.compute(w, pair_W, self_W(kernel));
        const std::vector<double>& quarter = source.for_step(w, 0.25 * reference);
        for (std::size_t i = 0; i < ps.size(); ++i)
            if (smoothed[i] != 0.0) CHECK(std::abs(quarter[i] / (0.25 * smoothed[i]) - 1.0) < 1e-13);
    }

    SUBCASE("beside the surface only a compression beyond the band, and what lies beyond it") {
        // Rows with a surface neighbour (truncated supports) carry no expansion, and of a
        // compression only its part beyond DensityErrorSource::compressed_near_surface, and
        // that only beside a wall particle (the side walls' top rows and the fluid beside
        // them); the rows inside carry all of it, smoothed (uniform: unchanged).
        const double band = DensityErrorSource::compressed_near_surface - 1.0;
        for (const double compression : {0.05, 0.5 * band, -0.05}) {
            CAPTURE(compression);
            for (std::size_t i = 0; i < ps.size(); ++i) ps.rho[i] = rho_rest * (1.0 + compression);
            source.compute(w, pair_W, self_W(kernel));
            const std::vector<double>& row_source = source.for_step(w, 1.0);
            int beside_wall = 0, away = 0;
            for (std::uint32_t i = 0; i < ps.size(); ++i) {
                if ((ps.kind[i] != fluid && ps.kind[i] != wall) || ps.surface[i]) continue;
                bool near_surface = false, near_wall = false;
                for (std::uint32_t k = w.neighbours.begin(i); k < w.neighbours.end(i); ++k) {
                    const std::uint32_t j = w.neighbours.data()[k];
                    near_surface = near_surface || (ps.surface[j] && ps.kind[j] != dummy);
                    near_wall = near_wall || ps.kind[j] == wall;
                }
                if (!near_surface) continue;
                ++(near_wall ? beside_wall : away);
                const double expected = near_wall ? -relaxation * std::max(compression - band, 0.0) : 0.0;
                CHECK(row_source[i] == doctest::Approx(expected).epsilon(1e-12));
            }
            MESSAGE("rows beside the surface: " << beside_wall << " beside a wall, " << away << " away from one");
            CHECK(beside_wall >= 12);   // the side walls' rows below the top and the fluid beside them (14)
            CHECK(away >= 60);          // the fluid's rows below the top one (72)
        }
    }

    SUBCASE("an error alternating from particle to particle") {
        // Small, so that the volumes m_j / rho_j stay uniform: they vary by the error, which
        // over a sum kappa times smaller leaves about 2e-5 of it.
        const double error = 1e-7;
        auto sign = [&](std::size_t i) {
            const long ix = std::lround(ps.x[i] / dr0 - 0.5), iz = std::lround(ps.z[i] / dr0 - 0.5);
            return (ix + iz) % 2 == 0 ? 1.0 : -1.0;
        };
        for (std::size_t i = 0; i < ps.size(); ++i) ps.rho[i] = rho_rest * (1.0 + error * sign(i));
        double num = 0.0, den = 0.0;
        for (int a = -3; a <= 3; ++a)
            for (int b = -3; b <= 3; ++b) {
                const double r = std::hypot(a, b) * dr0;
                if (r >= 2.0 * h) continue;
                num += kernel.W(r) * ((a + b) % 2 == 0 ? 1.0 : -1.0), den += kernel.W(r);
            }
        const double kappa = num / den;
        MESSAGE("kappa of the cubic spline at h = 1.2 dr0: " << kappa);
        source.compute(w, pair_W, self_W(kernel));
        const std::vector<double>& smoothed = source.for_step(w, 1.0);
        int interior = 0;
        for (std::size_t i = 0; i < ps.size(); ++i) {
            // Rows whose support carries the error throughout: 4h from the walls and the surface.
            if (ps.kind[i] != fluid || ps.x[i] < 4 * h || ps.x[i] > 0.4 - 4 * h || ps.z[i] < 4 * h || ps.z[i] > 0.3 - 5 * h) continue;
            ++interior;
            CHECK(std::abs(smoothed[i] / (-relaxation * error * sign(i) * kappa) - 1.0) < 1e-4);
        }
        CHECK(interior > 100);
        CHECK(std::abs(kappa) < 0.011);   // measured 0.0053: what the smoothing is for: particle-scale noise mostly goes
    }
}

TEST_CASE("DI's share per step: C_t sqrt(h / g) with isph.di_timescale = \"gravity\", every step alike otherwise") {
    CHECK(DensityErrorSource::reference_step(test::load("hydrostatic.toml", {"method.scheme=isph"})) > 0.0);
    CHECK(DensityErrorSource::reference_step(
              test::load("hydrostatic.toml", {"method.scheme=isph", "isph.di_timescale=step"})) == 0.0);
    CHECK(DensityErrorSource::reference_step(test::load("elliptical_drop.toml", {"method.scheme=isph"})) == 0.0);   // no gravity
}

// isph.negative_pressure: the solved pressures written back with the fluid's and the wall
// particles' tension each kept or set to 0 ("keep", "walls": only the walls', "zero": both),
// P = 0 on the free surface, every dummy its wall particle's.
TEST_CASE("the PPE's solution written back: negative pressures kept or set to 0 by kind") {
    World w(test::load("hydrostatic.toml", {"method.scheme=isph", "domain.initial_pressure=zero"}));
    ParticleStore& ps = w.ps;
    w.sort();
    PairFactors pair_F;
    w.find_neighbours(0.0);
    summation_density(w, CubicSpline(w.settings.h()), pair_F, [&](std::uint32_t i, double sum) {
        ps.rho[i] = sum;
        ps.surface[i] = sum < 0.9 * w.settings.physics.rho0;
    });
    PressurePoisson ppe;
    LinearSystem system;
    const double h = w.settings.h();
    ppe.assemble(w, pair_F, w.settings.physics.rho0, 0.01 * h * h, 1e-3, nullptr, system);
    for (const auto& [fluid_zero, walls_zero] : {std::pair{false, false}, std::pair{false, true}, std::pair{true, true}}) {
        const bool fluid_clamped = fluid_zero, walls_clamped = walls_zero;
        CAPTURE(fluid_clamped);
        CAPTURE(walls_clamped);
        system.solution.assign(system.rows(), -5.0);   // tension everywhere
        ppe.scatter(w, system, fluid_zero, walls_zero);
        std::size_t fluid_rows = 0, wall_rows = 0;
        for (std::uint32_t i = 0; i < ps.size(); ++i) {
            if (ps.kind[i] == dummy) {
                CHECK(ps.p[i] == ps.p[ps.index_of_id[ps.anchor[i]]]);
                continue;
            }
            if (ps.surface[i]) {
                CHECK(ps.p[i] == 0.0);
                continue;
            }
            const bool zero = ps.kind[i] == wall ? walls_zero : fluid_zero;
            CHECK(ps.p[i] == (zero ? 0.0 : -5.0));
            (ps.kind[i] == wall ? wall_rows : fluid_rows) += 1;
        }
        CHECK(fluid_rows > 900);
        CHECK(wall_rows > 50);
    }
}
