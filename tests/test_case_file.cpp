// Case files: defaults, overrides, and one clear error per kind of bad input, naming
// the file and the key (docs/design.md "Case files").
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "errors.hpp"
#include "scheme.hpp"
#include "test_support.hpp"

using namespace wisp;

namespace {
// The error message of loading `name` with `overrides`, or "" if it loads.
std::string error_of(const std::vector<std::string>& overrides, const std::string& name = "dambreak_wet.toml") {
    try {
        const Settings s = test::load(name, overrides);
        make_scheme(s);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

std::string write_temp(const std::string& text) {
    const auto path = std::filesystem::path(test::scratch_path("wisp_test_case.toml"));
    std::ofstream(path) << text;
    return path.string();
}
}  // namespace

TEST_CASE("every shipped case file loads, and its resolved settings load back to the same") {
    for (const char* name : {"dambreak_wet.toml", "dambreak_box.toml", "dambreak_dry.toml", "hydrostatic.toml",
                             "fig09_dummy_walls_density.toml", "fig10_repulsive_walls.toml"}) {
        CAPTURE(name);
        const Settings s = test::load(name);
        const std::string resolved = settings_to_toml(s);
        const Settings again = load_case(write_temp(resolved));
        CHECK(settings_to_toml(again) == resolved);
    }
}

TEST_CASE("case A: the paper's numbers") {
    const Settings s = test::load("dambreak_wet.toml");
    CHECK(s.h() == doctest::Approx(0.006));
    CHECK(s.sound_speed == doctest::Approx(10.0 * std::sqrt(2.0 * 9.81 * 0.25)));
    CHECK(s.dummy_layers == 3);   // 2h = 2.4 dr0 behind the wall line
    CHECK(s.probes.size() == 2);
}

TEST_CASE("--set overrides any key, with or without quotes") {
    const Settings s = test::load("dambreak_wet.toml", {"method.density=continuity", "time.t_end=0.5",
                                                         "viscosity.model=\"laminar\"", "wcsph.c_s=30"});
    CHECK(s.method.density == DensityMode::continuity);
    CHECK(s.time.t_end == 0.5);
    CHECK(s.viscosity.model == ViscosityModel::laminar);
    CHECK(s.sound_speed == 30.0);
}

TEST_CASE("bad input names the file, the key and what was expected") {
    auto has = [](const std::string& msg, const std::string& part) {
        CAPTURE(msg);
        CHECK(msg.find(part) != std::string::npos);
    };
    const std::string file = "dambreak_wet.toml";
    std::string e = error_of({"method.h_factr=1.2"});
    has(e, file), has(e, "method.h_factr"), has(e, "unknown key");
    e = error_of({"domain.dr0=0"});
    has(e, "domain.dr0"), has(e, "> 0");
    e = error_of({"domain.dr0=-0.01"});
    has(e, "domain.dr0");
    e = error_of({"method.h_factor=0.9"});
    has(e, "method.h_factor"), has(e, ">= 1");
    e = error_of({"method.h_factor=\"big\""});
    has(e, "method.h_factor"), has(e, "expected a number"), has(e, "\"big\"");
    e = error_of({"domain.fluid=[[0.0, 0.0, 1.0, 0.25]]"});
    has(e, "domain.fluid[0]"), has(e, "outside the tank");
    e = error_of({"method.scheme=sph"});
    has(e, "method.scheme"), has(e, "\"wcsph\""), has(e, "\"sph\"");
    e = error_of({"method.kernel=gauss"});
    has(e, "method.kernel"), has(e, "\"cubic\", \"wendland\"");
    e = error_of({"time.t_end=-1"});
    has(e, "time.t_end");
    e = error_of({"output.fields=[\"x\", \"q\"]"});
    has(e, "output.fields"), has(e, "\"q\"");
    e = error_of({"output.fields=[\"p\"]"});
    has(e, "must include");
    e = error_of({"domain.initial_pressure=hydrostatic"});
    has(e, "domain.initial_pressure"), has(e, "continuity");
    e = error_of({"boundary.layers=-1"});
    has(e, "boundary.layers");
    e = error_of({"physics.gravity_ramp=-0.5"});
    has(e, "physics.gravity_ramp"), has(e, ">= 0");
    e = error_of({"physics.gravity_ramp=0.5", "domain.initial_pressure=hydrostatic"}, "hydrostatic.toml");
    has(e, "physics.gravity_ramp"), has(e, "domain.initial_pressure = \"zero\"");
    e = error_of({"time.t_end"});
    has(e, "KEY=VALUE");
    CHECK(error_of({}, "no_such_case.toml").find("no such case file") != std::string::npos);
}

TEST_CASE("a malformed file gives its line; a missing required key is named") {
    std::string path = write_temp("[domain]\ntank = [0.4, 0.4\n");
    try {
        load_case(path);
        FAIL("expected an error");
    } catch (const InputError& e) {
        CHECK(std::string(e.what()).find(path + ":2") != std::string::npos);
    }
    path = write_temp("[domain]\ntank = [0.4, 0.4]\nfluid = [[0, 0, 0.1, 0.1]]\n[time]\nt_end = 1.0\n");
    try {
        load_case(path);
        FAIL("expected an error");
    } catch (const InputError& e) {
        CHECK(std::string(e.what()).find("domain.dr0") != std::string::npos);
    }
}

TEST_CASE("probes: bad kinds, positions and duplicates are refused") {
    const std::string base = "[domain]\ntank = [0.4, 0.4]\nfluid = [[0, 0, 0.1, 0.1]]\ndr0 = 0.01\n[time]\nt_end = 1.0\n";
    auto err = [&](const std::string& probes) {
        try {
            load_case(write_temp(base + probes));
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    CHECK(err("[[probes]]\nname = \"a\"\nkind = \"pressure\"\nposition = [0.1, 0.0]\n").empty());
    CHECK(err("[[probes]]\nname = \"a\"\nkind = \"speed\"\n").find("probes[0].kind") != std::string::npos);
    CHECK(err("[[probes]]\nname = \"a\"\nkind = \"pressure\"\n").find("probes[0].position") != std::string::npos);
    CHECK(err("[[probes]]\nname = \"a\"\nkind = \"pressure\"\nposition = [0.9, 0.0]\n").find("outside the tank") != std::string::npos);
    CHECK(err("[[probes]]\nname = \"a\"\nkind = \"front\"\n[[probes]]\nname = \"a\"\nkind = \"front\"\n").find("duplicate") != std::string::npos);
    CHECK(err("[[probes]]\nname = \"a\"\nkind = \"front\"\ncolour = 1\n").find("probes[0].colour") != std::string::npos);
    CHECK(err("[[probes]]\nname = \"a\"\nkind = \"pressure\"\nposition = [0.1, 0.0]\nmin_fill = 0.0\n").empty());
    CHECK(err("[[probes]]\nname = \"a\"\nkind = \"pressure\"\nposition = [0.1, 0.0]\nmin_fill = 1.5\n").find("probes[0].min_fill") !=
          std::string::npos);
    CHECK(err("[[probes]]\nname = \"a\"\nkind = \"front\"\nmin_fill = 0.5\n").find("pressure probes only") != std::string::npos);
}

TEST_CASE("every option combines with either scheme; options of another choice are refused") {
    // Turbulence and surface viscosity go beside artificial viscosity (case A has it) in both schemes.
    for (const char* scheme : {"method.scheme=wcsph", "method.scheme=isph"})
        for (const char* o : {"viscosity.surface=true", "viscosity.turbulence=smagorinsky"}) {
            CAPTURE(scheme);
            CAPTURE(o);
            CHECK(error_of({scheme, o}).empty());
        }
    // Every correction, viscosity and wall treatment is carried into ISPH.
    for (const char* o : {"corrections.tensile=true", "corrections.kernel_gradient=true", "viscosity.turbulence=smagorinsky",
                          "boundary.treatment=repulsive", "boundary.treatment=mirror"}) {
        CAPTURE(o);
        CHECK(error_of({"method.scheme=isph", "viscosity.model=laminar", o}).empty());
    }
    // A WCSPH-only density setting is accepted with ISPH, and the user is told it has no effect.
    CHECK(error_of({"method.scheme=isph", "method.density=continuity"}).empty());
    CHECK(test::load("dambreak_dry.toml", {"method.scheme=isph"}).notes.size() == 1);
    // Mirror walls take a slip condition and no dummy layers; slip belongs to them.
    CHECK(error_of({"boundary.treatment=mirror", "boundary.slip=no-slip"}).empty());
    CHECK(error_of({"boundary.treatment=mirror", "boundary.slip=sticky"}).find("boundary.slip") != std::string::npos);
    CHECK(error_of({"boundary.treatment=mirror", "boundary.layers=3"}).find("no dummy layers") != std::string::npos);
    CHECK(error_of({"boundary.slip=free"}).find("applies to boundary.treatment = \"mirror\" only") != std::string::npos);
    // The extrapolated wall pressure belongs to dummy walls; ISPH is told it solves its walls.
    CHECK(error_of({"boundary.wall_pressure=extrapolated"}).empty());
    CHECK(error_of({"boundary.wall_pressure=fluid"}).find("boundary.wall_pressure") != std::string::npos);
    for (const char* walls : {"boundary.treatment=mirror", "boundary.treatment=repulsive"}) {
        CAPTURE(walls);
        CHECK(error_of({walls, "boundary.wall_pressure=extrapolated"}).find("applies to boundary.treatment = \"dummy\" only") !=
              std::string::npos);
    }
    const Settings isph_walls = test::load("dambreak_wet.toml", {"method.scheme=isph", "boundary.wall_pressure=extrapolated"});
    CHECK_FALSE(isph_walls.boundary.extrapolated_walls);
    CHECK(std::any_of(isph_walls.notes.begin(), isph_walls.notes.end(),
                      [](const std::string& n) { return n.find("wall_pressure") != std::string::npos; }));
    // WCSPH's surface pressure: Tait's by default with the continuity density, P = 0 with
    // summation, where Tait's is refused; ISPH is told its surface is P = 0 whatever is set.
    CHECK_FALSE(test::load("hydrostatic.toml").wcsph.zero_surface_pressure);
    CHECK(test::load("dambreak_wet.toml").wcsph.zero_surface_pressure);
    CHECK(test::load("hydrostatic.toml", {"wcsph.surface_pressure=zero"}).wcsph.zero_surface_pressure);
    const Settings nonnegative = test::load("hydrostatic.toml", {"wcsph.surface_pressure=tait-nonnegative"});
    CHECK(nonnegative.wcsph.nonnegative_surface_pressure);
    CHECK_FALSE(nonnegative.wcsph.zero_surface_pressure);
    CHECK_FALSE(test::load("hydrostatic.toml").wcsph.nonnegative_surface_pressure);
    CHECK(error_of({"wcsph.surface_pressure=tait-nonnegative"}).find("needs method.density") != std::string::npos);
    CHECK(error_of({"wcsph.surface_pressure=tait"}).find("needs method.density = \"continuity\"") != std::string::npos);
    CHECK(error_of({"wcsph.surface_pressure=state"}).find("wcsph.surface_pressure") != std::string::npos);
    CHECK(test::load("hydrostatic.toml", {"method.scheme=isph"}).wcsph.zero_surface_pressure);
    const Settings isph_tait = test::load("hydrostatic.toml", {"method.scheme=isph", "wcsph.surface_pressure=tait"});
    CHECK(isph_tait.wcsph.zero_surface_pressure);
    CHECK(std::any_of(isph_tait.notes.begin(), isph_tait.notes.end(),
                      [](const std::string& n) { return n.find("surface_pressure") != std::string::npos; }));
    // Eigen's backend has no BoomerAMG.
    CHECK(error_of({"method.scheme=isph", "viscosity.model=laminar", "isph.solver=eigen-bicgstab",
                    "isph.preconditioner=boomeramg"}).find("needs isph.solver = \"hypre-bicgstab\"") != std::string::npos);
    // Reusing a set-up belongs to BoomerAMG, and needs a count of at least 1.
    CHECK(error_of({"method.scheme=isph", "isph.preconditioner=jacobi", "isph.amg_reuse_steps=5"})
              .find("applies to isph.preconditioner = \"boomeramg\" (or \"auto\") only") != std::string::npos);
    // With "auto" (the default) it is accepted, and noted where "auto" chose Jacobi.
    const Settings reuse_auto = test::load("hydrostatic.toml", {"method.scheme=isph", "isph.amg_reuse_steps=5"});
    CHECK(reuse_auto.isph.preconditioner == Preconditioner::jacobi);
    CHECK(std::any_of(reuse_auto.notes.begin(), reuse_auto.notes.end(),
                      [](const std::string& n) { return n.find("isph.amg_reuse_steps has no effect here") != std::string::npos; }));
    CHECK(error_of({"method.scheme=isph", "isph.preconditioner=boomeramg", "isph.amg_reuse_steps=0"}).find("isph.amg_reuse_steps") !=
          std::string::npos);
    CHECK(error_of({"method.scheme=isph", "isph.preconditioner=boomeramg", "isph.amg_reuse_steps=1"}).empty());
    // ISPH settings belong to ISPH.
    CHECK(error_of({"isph.tol=0.01"}).find("applies to method.scheme = \"isph\" only") != std::string::npos);
    // DI's settings belong to DI (the default variant), with their ranges.
    const Settings di = test::load("dambreak_wet.toml", {"method.scheme=isph"});
    CHECK(di.isph.variant == IsphVariant::di);
    CHECK(di.isph.di_smoothing == 1);
    CHECK(di.isph.di_gravity_timescale);
    CHECK(test::load("dambreak_wet.toml", {"method.scheme=isph", "isph.di_smoothing=0", "isph.di_timescale=step"}).isph.di_smoothing == 0);
    for (const char* key : {"isph.di_relaxation=0.2", "isph.di_smoothing=2", "isph.di_timescale=step"}) {
        CAPTURE(key);
        CHECK(error_of({"method.scheme=isph", "isph.variant=dv", key}).find("applies to isph.variant = \"di\" only") !=
              std::string::npos);
        CHECK(error_of({key}).find("applies to method.scheme = \"isph\" only") != std::string::npos);
    }
    CHECK(error_of({"method.scheme=isph", "isph.di_smoothing=5"}).find("isph.di_smoothing") != std::string::npos);
    CHECK(error_of({"method.scheme=isph", "isph.di_smoothing=4294967297"}).find("isph.di_smoothing") != std::string::npos);
    CHECK(error_of({"method.scheme=isph", "isph.di_smoothing=-1"}).find("isph.di_smoothing") != std::string::npos);
    CHECK(error_of({"method.scheme=isph", "isph.di_timescale=hours"}).find("isph.di_timescale") != std::string::npos);
    // Their off values are accepted.
    CHECK(error_of({"corrections.kernel_gradient=false", "viscosity.turbulence=none"}).empty());
    CHECK(error_of({"corrections.kernel_gradient=true"}).empty());
}

// isph.preconditioner = "auto", the default: BoomerAMG below tol 1e-3 or from 2e5 PPE rows
// (fluid and wall particles, estimated from the case), else Jacobi; Eigen always Jacobi.
TEST_CASE("isph.preconditioner = \"auto\" follows the tolerance and the case's size") {
    const auto chosen = [](const std::vector<std::string>& extra) {
        std::vector<std::string> o = {"method.scheme=isph"};
        o.insert(o.end(), extra.begin(), extra.end());
        return test::load("dambreak_wet.toml", o).isph.preconditioner;
    };
    CHECK(chosen({}) == Preconditioner::jacobi);                                       // 820 fluid particles, tol 0.01
    CHECK(chosen({"isph.tol=1e-3"}) == Preconditioner::jacobi);                        // the measured tie
    CHECK(chosen({"isph.tol=9e-4"}) == Preconditioner::boomeramg);
    CHECK(chosen({"domain.dr0=0.00125"}) == Preconditioner::jacobi);                   // 52 k fluid particles
    CHECK(chosen({"domain.dr0=0.000625"}) == Preconditioner::boomeramg);               // 210 k
    CHECK(chosen({"domain.dr0=0.000625", "isph.solver=eigen-bicgstab"}) == Preconditioner::jacobi);
    CHECK(chosen({"isph.preconditioner=jacobi", "isph.tol=1e-6"}) == Preconditioner::jacobi);   // an explicit choice stands
    const Settings s = test::load("dambreak_wet.toml", {"method.scheme=isph", "domain.dr0=0.000625"});
    CHECK(s.isph.ppe_rows_estimate == doctest::Approx(209920 + (0.88 + 2 * 0.8) / 0.000625 + 2).epsilon(1e-9));   // fluid, wall line
    CHECK(auto_preconditioner_choice(s).find("isph.preconditioner = \"auto\" chose \"boomeramg\": about 2.14e+05 rows at tol 0.01") == 0);
    const std::string toml = settings_to_toml(s);
    CHECK(toml.find("preconditioner = \"boomeramg\"\n") != std::string::npos);
    // The resolved file reads back as the explicit choice (a restart keeps it).
    const Settings again = load_case_text(toml, "resolved.toml", {});
    CHECK_FALSE(again.isph.preconditioner_auto);
    CHECK(again.isph.preconditioner == Preconditioner::boomeramg);
}
