// The result file's layout (docs/design.md "Result files"), read back through the HDF5 C API.
#include <doctest/doctest.h>

#include <hdf5.h>
#include <omp.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "errors.hpp"
#include "hdf5_util.hpp"
#include "kernel_cubic.hpp"
#include "probes.hpp"
#include "simulation.hpp"
#include "test_support.hpp"

using namespace wisp;

namespace {
template <class T>
std::vector<T> read(hid_t file, const std::string& path, hid_t type) {
    const hid_t d = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
    REQUIRE(d >= 0);
    const hid_t space = H5Dget_space(d);
    hsize_t n = 0;
    H5Sget_simple_extent_dims(space, &n, nullptr);
    std::vector<T> out(n);
    if (n) H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
    H5Sclose(space);
    H5Dclose(d);
    return out;
}

double attr(hid_t obj, const char* name) {
    double v = 0;
    const hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
    REQUIRE(a >= 0);
    H5Aread(a, H5T_NATIVE_DOUBLE, &v);
    H5Aclose(a);
    return v;
}
}  // namespace

TEST_CASE("a dataset is written a piece at a time, whole and in order, at any size") {
    // Frames go to the file in pieces of 65,536 values (h5::dataset): sizes below, at and
    // across a piece boundary, and none.
    const std::string path = test::scratch_path("wisp_test_pieces.h5");
    const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    REQUIRE(file >= 0);
    const std::vector<hsize_t> sizes = {0, 1, 65535, 65536, 65537, 3 * 65536 + 17};
    for (const hsize_t n : sizes) {
        const std::string name = std::to_string(n);
        std::vector<hsize_t> firsts;
        h5::dataset<double>(file, name.c_str(), n, [&](hsize_t first, hsize_t count, double* out) {
            firsts.push_back(first);
            for (hsize_t k = 0; k < count; ++k) out[k] = 0.5 * static_cast<double>(first + k);
        });
        CHECK(firsts.size() == (n + 65535) / 65536);   // consecutive pieces, each called once
        for (std::size_t p = 0; p < firsts.size(); ++p) CHECK(firsts[p] == p * 65536);
        const std::vector<double> back = read<double>(file, name, H5T_NATIVE_DOUBLE);
        REQUIRE(back.size() == n);
        std::size_t wrong = 0;
        for (hsize_t k = 0; k < n; ++k) wrong += back[k] != 0.5 * static_cast<double>(k);
        CHECK_MESSAGE(wrong == 0, "n = " << n);
    }
    H5Fclose(file);
    std::filesystem::remove(path);
}

TEST_CASE("a short dam break writes frames, series, probes and summary as docs/design.md lays them out") {
    const std::string path = test::scratch_path("wisp_test_output.h5");
    const Settings s = test::load("dambreak_wet.toml", {"domain.dr0=0.01", "time.t_end=0.02", "output.every=0.01"});
    Simulation sim(s);
    long steps = 0;
    {
        ResultFile out(path, sim.world(), "wcsph", settings_to_toml(s));
        const RunSummary r = sim.run(&out, false);
        steps = r.steps;
        CHECK(r.status == "completed");
        CHECK(out.frames() == 3);
        CHECK(r.t == 0.02);
    }
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    REQUIRE(f >= 0);
    for (const char* a : {"wisp_version", "scheme", "case_toml", "created"}) CHECK(H5Aexists(f, a) > 0);
    // Frames hit the output times exactly, particles in id order.
    const char* frames[] = {"000000", "000001", "000002"};
    const double times[] = {0.0, 0.01, 0.02};
    for (int k = 0; k < 3; ++k) {
        const hid_t g = H5Gopen2(f, (std::string("frames/") + frames[k]).c_str(), H5P_DEFAULT);
        REQUIRE(g >= 0);
        CHECK(attr(g, "t") == times[k]);
        H5Gclose(g);
        const auto id = read<std::uint32_t>(f, std::string("frames/") + frames[k] + "/id", H5T_NATIVE_UINT32);
        REQUIRE(id.size() == sim.world().ps.size());
        for (std::size_t i = 0; i < id.size(); ++i) CHECK(id[i] == i);
        const auto kind = read<std::uint8_t>(f, std::string("frames/") + frames[k] + "/kind", H5T_NATIVE_UINT8);
        CHECK(std::count(kind.begin(), kind.end(), 0) == 820);   // case A at dr0 = 0.01: the paper's 820
        for (const char* field : {"x", "z", "ux", "uz", "rho", "p", "surface"})
            CHECK(read<double>(f, std::string("frames/") + frames[k] + "/" + field, H5T_NATIVE_DOUBLE).size() == id.size());
    }
    // One series row per step, one probe value per step and one at the start.
    for (const char* col : {"t", "dt", "mean_density_error", "max_speed", "kinetic_energy", "ppe_iterations", "ppe_residual", "step_wall_s",
                            "dt_velocity", "dt_force", "dt_viscous", "dt_limit"})
        CHECK(read<double>(f, std::string("series/") + col, H5T_NATIVE_DOUBLE).size() == static_cast<std::size_t>(steps));
    // Each step's dt is its smallest bound, or the landing on an output time (WCSPH: the
    // sound speed's bound, C_t h / c_s, sets it here).
    const auto dt_velocity = read<double>(f, "series/dt_velocity", H5T_NATIVE_DOUBLE);
    const auto limit = read<double>(f, "series/dt_limit", H5T_NATIVE_DOUBLE);
    const auto dt_steps = read<double>(f, "series/dt", H5T_NATIVE_DOUBLE);
    for (std::size_t k = 0; k < dt_steps.size(); ++k) {
        CHECK(dt_velocity[k] == doctest::Approx(s.time.courant * s.h() / s.sound_speed).epsilon(1e-12));
        CHECK((limit[k] == 0 || limit[k] == 5));
        if (limit[k] == 0) CHECK(dt_steps[k] == dt_velocity[k]);
    }
    CHECK(limit.back() == 5);   // the last steps land on t_end
    const auto t = read<double>(f, "series/t", H5T_NATIVE_DOUBLE);
    const auto dt = read<double>(f, "series/dt", H5T_NATIVE_DOUBLE);
    double sum = 0;
    for (double d : dt) sum += d;
    CHECK(sum == doctest::Approx(0.02).epsilon(1e-9));
    CHECK(t.back() == 0.02);
    CHECK(read<double>(f, "probes/floor_x0.4/value", H5T_NATIVE_DOUBLE).size() == static_cast<std::size_t>(steps + 1));
    const auto front = read<double>(f, "probes/front/value", H5T_NATIVE_DOUBLE);
    CHECK(front.front() == doctest::Approx(0.875));   // the bed's last particle, x = 0.88 - dr0/2
    const hid_t summary = H5Gopen2(f, "summary", H5P_DEFAULT);
    for (const char* a : {"wall_s", "steps", "particles", "mean_dt", "neighbours", "forces", "ppe_assemble", "ppe_solve", "output"})
        CHECK(H5Aexists(summary, a) > 0);
    CHECK(attr(summary, "steps") == steps);
    H5Gclose(summary);
    H5Fclose(f);
    // The XDMF sidecar names every frame.
    std::ifstream xdmf(std::filesystem::path(path).replace_extension(".xdmf"));
    std::stringstream text;
    text << xdmf.rdbuf();
    CHECK(text.str().find("wisp_test_output.h5:/frames/000002/p") != std::string::npos);
}

TEST_CASE("a diverging run stops with step, time and particle, and keeps the frames written before it") {
    const std::string path = test::scratch_path("wisp_test_diverge.h5");
    // A sound speed far too low for the column: the water falls through the floor (by
    // t = 0.06 s with the paper's walls; extrapolated ones fail it before a second frame).
    const Settings s = test::load("hydrostatic.toml", {"wcsph.c_s=0.3", "output.every=0.02", "method.density=summation",
                                                       "domain.initial_pressure=zero", "boundary.wall_pressure=density"});
    Simulation sim(s);
    int frames = 0;
    {
        ResultFile out(path, sim.world(), "wcsph", settings_to_toml(s));
        try {
            sim.run(&out, false);
            FAIL("the run should have diverged");
        } catch (const RunFailure& e) {
            const std::string msg = e.what();
            CHECK(msg.find("at step") != std::string::npos);
            CHECK(msg.find("t = ") != std::string::npos);
            CHECK(msg.find("particle") != std::string::npos);
        }
        frames = out.frames();
    }
    CHECK(frames >= 2);
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    REQUIRE(f >= 0);
    H5G_info_t info;
    const hid_t g = H5Gopen2(f, "frames", H5P_DEFAULT);
    H5Gget_info(g, &info);
    CHECK(static_cast<int>(info.nlinks) == frames);
    H5Gclose(g);
    CHECK(H5Lexists(f, "summary", H5P_DEFAULT) > 0);
    H5Fclose(f);
}

TEST_CASE("probes on still water at a hydrostatic start: height, front, and the Shepard pressure against brute force") {
    Simulation sim(test::load("hydrostatic.toml"));
    World& w = sim.world();
    sim.scheme().prepare(w);
    const ParticleStore& ps = w.ps;
    CHECK(probe_height(w, 0.2) == doctest::Approx(0.295).epsilon(1e-12));   // top row, dr0 / 2 below the surface
    CHECK(probe_front(w) == doctest::Approx(0.395).epsilon(1e-12));          // last column, dr0 / 2 from the wall
    CHECK(probe_height(w, 0.2) == probe_height(w, 0.2049));                  // within dr0 of x: the same column
    // Shepard-normalised kernel average of the fluid pressure, summed over every particle.
    const CubicSpline k(w.settings.h());
    for (const double x : {0.2, 0.003, 0.397}) {
        double weighted = 0, weights = 0;
        for (std::size_t j = 0; j < ps.size(); ++j) {
            if (ps.kind[j] != fluid) continue;
            const double wv = k.W(std::hypot(x - ps.x[j], 0.0 - ps.z[j])) * ps.mass[j] / ps.rho[j];
            weighted += ps.p[j] * wv, weights += wv;
        }
        CAPTURE(x);
        // On the floor the fluid fills all it can reach (half the kernel; a quarter in a
        // corner): any min_fill reads the Shepard average.
        for (const double min_fill : {0.0, 0.5, 0.9})
            CHECK(probe_pressure(w, x, 0.0, min_fill) == doctest::Approx(weighted / weights).epsilon(1e-12));
        // Near the floor, about rho0 g (H - 1.1 dr0).
        CHECK(probe_pressure(w, x, 0.0, 0.5) == doctest::Approx(1000.0 * 9.81 * 0.289).epsilon(0.02));
    }
    CHECK(probe_pressure(w, 0.2, 0.39, 0.0) == 0.0);   // no fluid within 2h: 0 Pa by definition
    // The fill rule, on a uniform 1 kPa (the surface rows' P = 0 aside): the reachable
    // kernel at 0.31 m is 5.2 % filled by the water below 0.3 m, at the water line 50 %,
    // at 0.29 m 94.8 % (sums over the lattice, h = 1.2 dr0).
    for (std::uint32_t i = 0; i < ps.size(); ++i)
        if (ps.kind[i] == fluid) w.ps.p[i] = 1000.0;
    const std::vector<std::pair<double, double>> fill_at = {{0.31, 0.052}, {0.30, 0.5}, {0.29, 0.948}};
    for (const auto& [z, fill] : fill_at) {
        CAPTURE(z);
        CHECK(probe_pressure(w, 0.2, z, 0.0) == doctest::Approx(1000.0).epsilon(1e-12));
        CHECK(probe_pressure(w, 0.2, z, fill - 0.01) == doctest::Approx(1000.0).epsilon(1e-12));
        CHECK(probe_pressure(w, 0.2, z, fill + 0.01) == 0.0);
    }
}

// The series' sums over the particles (kinetic energy, mean density error) are taken
// over fixed chunks, so that like the state they are the same for any thread count.
TEST_CASE("the series of a run with 1 thread and with 2 threads are the same, bit for bit") {
    const auto series_of = [](int threads) {
        omp_set_num_threads(threads);
        const std::string path = test::scratch_path("wisp_test_series_" + std::to_string(threads) + ".h5");
        const Settings s = test::load("dambreak_wet.toml", {"domain.dr0=0.005", "time.t_end=0.005", "output.every=0"});
        Simulation sim(s);
        {
            ResultFile out(path, sim.world(), "wcsph", settings_to_toml(s));
            CHECK(sim.run(&out, false).status == "completed");
        }
        const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
        std::vector<std::vector<double>> columns;
        for (const char* col : {"kinetic_energy", "mean_density_error", "max_speed"})
            columns.push_back(read<double>(f, std::string("series/") + col, H5T_NATIVE_DOUBLE));
        H5Fclose(f);
        return columns;
    };
    const int threads_before = omp_get_max_threads();
    const auto one = series_of(1), two = series_of(2);
    omp_set_num_threads(threads_before);   // the tests after this one run as before it
    REQUIRE(one.size() == two.size());
    for (std::size_t c = 0; c < one.size(); ++c) {
        REQUIRE(one[c].size() > 100);
        CHECK(one[c] == two[c]);
    }
}

// Eq. 23's bounds, each with its coefficient, and the caps after them (src/time_step.hpp):
// the smallest sets the step and is named; an output time dt_cap away is landed on whole, or
// split over the last two steps.
TEST_CASE("the time step is its smallest bound, then dt_max, the skin and the landing on an output time") {
    TimeStepBounds b;
    b.velocity = 3e-4, b.force = 2e-4, b.viscous = 5e-4;
    TimeStep s = choose_time_step(b, 0.0, TimeStepBounds::none, 1.0);
    CHECK(s.dt == 2e-4);
    CHECK(s.limit == DtLimit::force);
    b.viscous = 1e-4;
    CHECK(choose_time_step(b, 0.0, TimeStepBounds::none, 1.0).limit == DtLimit::viscous);
    CHECK(choose_time_step(b, 5e-5, TimeStepBounds::none, 1.0).limit == DtLimit::dt_max);
    s = choose_time_step(b, 0.0, 4e-5, 1.0);
    CHECK(s.dt == 4e-5);
    CHECK(s.limit == DtLimit::skin);
    s = choose_time_step(b, 0.0, TimeStepBounds::none, 1.5e-4);   // under two steps left: half of it
    CHECK(s.dt == 0.75e-4);
    CHECK(s.limit == DtLimit::output);
    CHECK(choose_time_step(b, 0.0, TimeStepBounds::none, 0.5e-4).dt == 0.5e-4);
    const TimeStepBounds none;   // ISPH at rest without gravity or viscosity: only the output time bounds it
    CHECK(choose_time_step(none, 0.0, TimeStepBounds::none, 0.01).dt == 0.01);
}

// time.courant_force and time.courant_viscous default to time.courant (Eq. 23's one C_t; ISPH's
// force bound: 0.05), and each bound takes its own.
TEST_CASE("Eq. 23's coefficients: courant's by default, each its own when set") {
    const Settings d = test::load("hydrostatic.toml");
    CHECK(d.time.courant_force == d.time.courant);
    CHECK(d.time.courant_viscous == d.time.courant);
    const Settings s = test::load("hydrostatic.toml", {"method.scheme=isph", "time.courant=0.25", "time.courant_force=0.1",
                                                       "time.courant_viscous=0.125"});
    Simulation sim(s);
    sim.scheme().prepare(sim.world());
    sim.scheme().advance(sim.world(), 1.0);
    const TimeStep& step = sim.world().last_step;
    const double h = s.h(), nu = s.viscosity.alpha * s.sound_speed * h / 8.0;   // artificial viscosity's
    CHECK(step.bounds.viscous == doctest::Approx(0.125 * h * h / nu).epsilon(1e-12));
    // ISPH's force bound: C_t on the predicted acceleration (at rest: g), and C_f on the last
    // step's whole acceleration (none before the first step).
    CHECK(step.bounds.force == doctest::Approx(0.25 * std::sqrt(h / 9.81)).epsilon(1e-3));
    CHECK(step.bounds.velocity == TimeStepBounds::none);   // at rest
    CHECK(step.limit == (step.bounds.viscous < step.bounds.force ? DtLimit::viscous : DtLimit::force));
    CHECK(sim.world().last_dt == step.dt);
    const double whole = sim.world().last_max_accel;   // the pressure holds most of gravity
    CHECK(whole > 0.0);
    CHECK(whole < 9.81);
    sim.scheme().prepare(sim.world());
    sim.scheme().advance(sim.world(), 1.0);
    const TimeStep& second = sim.world().last_step;
    MESSAGE("the still tank's second step: force bound " << second.bounds.force << " s, the whole acceleration "
                                                       << whole << " m/s^2 before it");
    CHECK(0.1 * std::sqrt(h / whole) < 0.25 * std::sqrt(h / 9.81));   // so the whole acceleration's part binds
    CHECK(second.bounds.force == doctest::Approx(0.1 * std::sqrt(h / whole)).epsilon(1e-12));
    CHECK(second.bounds.force > 0.1 * std::sqrt(h / 9.81));   // Eq. 23 with f_a = g and C_f's 0.1 would bind it
    // ISPH's own default on the force bound (docs/evidence.md, time.courant_force).
    CHECK(test::load("hydrostatic.toml", {"method.scheme=isph"}).time.courant_force == 0.05);
    CHECK(test::load("hydrostatic.toml", {"method.scheme=isph", "time.courant=0.3"}).time.courant_force == 0.05);
}
