#pragma once
// The resolved settings of one run: every case-file key with its default filled in.
// io/case_file.cpp turns a TOML file into this; nothing else reads TOML.
#include <limits>
#include <string>
#include <vector>

#include "wall_motion.hpp"

namespace wisp {

enum class SchemeKind { wcsph, isph };
enum class KernelKind { cubic, wendland };
enum class DensityMode { summation, continuity };
enum class ViscosityModel { laminar, artificial };
enum class BoundaryTreatment { dummy, repulsive, mirror, none };   // none: no walls, an open domain
enum class SurfaceDetection { density, divergence };   // Eq. 24, or div r (Lee et al. 2008)
enum class ProbeKind { pressure, front, height };
enum class Preconditioner { jacobi, boomeramg };
// hypre preconditioned by Jacobi keeps nothing from one solve to the next, so it reads the
// PPE's assembled arrays in place; BoomerAMG's hierarchy outlives the step, so hypre takes a
// copy of the matrix in the rows' numbering by particle id (Eigen takes a copy of its own).
inline bool hypre_reads_in_place(Preconditioner p) { return p == Preconditioner::jacobi; }
enum class PpeBackendKind { hypre_bicgstab, eigen_bicgstab };
// WCSPH density diffusion added to Eq. 14 (docs/accuracy.md).
enum class DensityDiffusionKind { none, molteni, antuono, fourtakas };
enum class IsphVariant { dv, di };   // source term: div(u*) / dt, or (rho0 - rho*) / (rho0 dt^2)

struct Rect {
    double x0, z0, width, height;
};

struct Circle {
    double xc, zc, radius;
};

// A [[walls]] entry: a solid obstacle inside the tank (src/walls/solid_walls.hpp). closed: a
// polygon, the solid its inside; open: a polyline, the solid a plate on its right (walking
// from the first vertex to the last), 2 (layers + 1) dr0 thick, a wall on each face.
struct WallShape {
    std::string name;              // for messages (default "walls[k]")
    std::vector<double> x, z;      // m, the vertices in order (at t = 0)
    bool closed = true;
    WallMotion motion;             // a prescribed motion (src/walls/wall_motion.hpp), or none
};

struct ProbeSpec {
    std::string name;
    ProbeKind kind;
    double x = 0.0, z = 0.0;   // pressure: the point; height: x only; front: unused
    double min_fill = 0.5;     // pressure: the least share of its reachable kernel the fluid must fill (io/probes.hpp)
};

struct Settings {
    std::string source_file;   // the case file, for messages

    struct {
        std::string name;
        std::string description;
    } case_info;

    struct {
        double tank_length = 0.0, tank_height = 0.0;   // m; the tank's inner walls are x = 0, x = L, z = 0 (0: no tank)
        std::vector<Rect> fluid;                       // m
        std::vector<Circle> circles;                   // m, fluid disks beside the rectangles
        std::vector<WallShape> fluid_polygons;         // m, fluid polygons beside them (closed, named by their key)
        // Initial velocity u = G r (domain.initial_velocity_gradient = [[Gxx, Gxz], [Gzx, Gzz]]), 1/s.
        double gxx = 0.0, gxz = 0.0, gzx = 0.0, gzz = 0.0;
        double dr0 = 0.0;                              // m, initial particle spacing
        bool hydrostatic_start = false;                // initial_pressure = "hydrostatic" (continuity only)
        double max_particles = 2e7;                    // a case making more is refused (domain.max_particles)
    } domain;

    struct {
        double rho0 = 1000.0;   // kg/m^3
        double nu = 1.0e-6;     // m^2/s
        double gx = 0.0, gz = -9.81;   // m/s^2
        double gravity_ramp = 0.0;     // s; gravity rises from 0 over this time (0: on from the start)
    } physics;

    struct {
        SchemeKind scheme = SchemeKind::wcsph;
        KernelKind kernel = KernelKind::cubic;
        double h_factor = 1.2;                       // h = h_factor dr0
        DensityMode density = DensityMode::continuity;
        double surface_beta = 0.9;                   // Eq. 24: free surface where rho_sum < beta rho0
        SurfaceDetection surface_detection = SurfaceDetection::density;
        double surface_div_threshold = 1.5;          // divergence: free surface where div r < this
    } method;

    struct {
        ViscosityModel model = ViscosityModel::artificial;
        double alpha = 0.1;        // Eq. 21
        double alpha_wall = 0.0;   // Eq. 21's alpha between fluid and wall, dummy or image particles
        bool smagorinsky = false;  // turbulence = "smagorinsky": nu_T = (cs dr0)^2 |S| (section 1)
        double cs = 0.12;
        bool surface = false;      // Eq. 22 (Akbari 2017) on free-surface particles
        double alpha_s = 1.0;
        bool variable() const { return smagorinsky || surface; }
    } viscosity;

    struct {
        bool kernel_gradient = false;   // Eq. 19 (Bonet & Lok 1999), WCSPH
        bool tensile = false;           // Monaghan 2000, WCSPH
    } corrections;

    struct {
        BoundaryTreatment treatment = BoundaryTreatment::dummy;
        int layers = 0;       // dummy lines behind the wall line; 0 = enough to fill 2h
        double r_b = 0.0;     // repulsive: range of Eq. 25, m; 0 = 1.2 dr0
        double D = 4.0e-4;    // repulsive: strength of Eq. 25, m^2/s^2
        bool no_slip = false; // mirror: slip = "no-slip" (images reverse both velocity components) or "free"
        bool hydrostatic_dummies = false;   // dummy_pressure = "hydrostatic": p_d = p_w + rho0 g . (r_d - r_w); "copy": p_d = p_w
        bool extrapolated_walls = false;    // wall_pressure = "extrapolated": p_w from the fluid (Adami et al. 2012); "density": Eq. 4 of its own
    } boundary;

    struct {
        double c_s = 0.0;        // m/s; 0 = c_factor * u_ref
        double c_factor = 10.0;
        double u_ref = 0.0;      // m/s; 0 = sqrt(2 g H), H the tallest fluid rectangle's top
        double gamma = 7.0;
        DensityDiffusionKind density_diffusion = DensityDiffusionKind::fourtakas;   // continuity only (none with summation)
        double delta = 0.1;      // the diffusion coefficient is delta h c_s
        bool zero_surface_pressure = false;   // surface_pressure = "zero" (Eq. 24: P = 0 where flagged) or "tait" (Eq. 4 on fluid)
        bool nonnegative_surface_pressure = false;   // surface_pressure = "tait-nonnegative": Tait's, tension set to 0 where flagged
        // formulation = "riemann": the pair's pressure in the momentum equation and a pressure
        // dissipation in the continuity equation from a linearised Riemann problem along its
        // line (Zhang, Hu & Adams 2017), in place of artificial viscosity and density
        // diffusion by default; "standard": Eqs. 14 and 15.
        bool riemann = false;
    } wcsph;

    struct {
        IsphVariant variant = IsphVariant::di;
        double di_relaxation = 0.1;           // share of the density error the DI source undoes per step (see di_timescale)
        int di_smoothing = 1;                 // kernel-weighted averages of the density error before it is used (0 = none)
        bool di_gravity_timescale = true;     // di_timescale = "gravity" (the share per C_t sqrt(h / g) of time) | "step"
        bool zero_negative_pressure = true;        // negative_pressure = "zero": the fluid's tension set to 0 ("keep", "walls": kept)
        bool zero_negative_wall_pressure = true;   // "zero" or "walls": the wall particles' tension set to 0
        bool surface_correction = true;       // Eq. 19 on the free surface's pressure gradient
        bool difference_gradient = false;     // pressure_gradient = "difference" (kernel-corrected) | "symmetric" (Eq. 15)
        bool consistent_laplacian = true;     // surface_laplacian = "consistent" | "brookshaw" (PPE rows near the surface)
        PpeBackendKind solver = PpeBackendKind::hypre_bicgstab;
        Preconditioner preconditioner = Preconditioner::jacobi;   // as resolved (from "auto", by default)
        bool preconditioner_auto = true;       // isph.preconditioner = "auto": chosen by the rows and tol
        double ppe_rows_estimate = 0;          // "auto": the fluid and wall particles the case makes, about
        double tol = 0.01;           // ||r|| / ||b|| at which BiCGSTAB stops (the paper's 0.01)
        long max_iter = 500;
        long amg_reuse_steps = 100;   // BoomerAMG: most solves one set-up serves (1 = a set-up every solve)
        bool fail_on_no_converge = false;   // on_no_converge = "fail" | "warn"
        bool shifting = true;         // shifting = "lind" (Lind et al. 2012) | "none"
        double shifting_a = 2.0;      // A of D = A h |u| dt (Skillen et al. 2013)
        double shifting_cap = 0.0;    // largest |delta r| per step, in dr0; 0 = no cap
    } isph;

    struct {
        double t_end = 0.0;      // s
        double courant = 0.1;    // C_t of Eq. 23's velocity bound (a case file's default: 0.3 for WCSPH, 0.1 for ISPH)
        double courant_force = 0.1;     // its force bound's coefficient (a case file's default: courant)
        double courant_viscous = 0.1;   // its viscous bound's coefficient (a case file's default: courant)
        double dt_max = 0.0;     // s; 0 = no cap
        long max_steps = 0;      // 0 = no cap (the run stops at t_end)
        // WCSPH's step: Monaghan's (1989) predictor-corrector (two density and two force
        // passes a step), or position Verlet (Zhang, Rezavand & Hu 2020: one density pass,
        // one momentum pass and one continuity pass; src/schemes/wcsph_integrator.hpp).
        bool verlet = false;     // integrator = "verlet" | "predictor_corrector"
        // WCSPH with Verlet: the dual criteria (Zhang, Rezavand & Hu 2020). The cell sort and
        // the neighbour list once an advection step (at most courant_advection h / max(|u|,
        // u_ref) long, or as long as the list's skin holds every pair that can come within
        // 2h), the acoustic steps inside it reusing the list, the density re-initialised at
        // the first of them (src/schemes/wcsph.hpp).
        bool dual = false;                // stepping = "dual" | "single"
        double courant_advection = 0.25;  // the advection step's coefficient
        double skin = 0.25;               // the list's skin beyond 2h, in h (single: 0.05 h at most)
        bool density_reinit = true;       // density_reinit = "free-surface" | "none" (the continuity density)
    } time;

    struct {
        std::string file;        // result path; empty = "<case name>.h5" in the working directory
        double every = 0.0;      // s between frames; 0 = first and last frame only
        std::vector<std::string> fields;
    } output;

    std::vector<ProbeSpec> probes;
    std::vector<WallShape> walls;   // [[walls]]: obstacles beside the tank's own walls

    // isph.preconditioner = "auto" picks BoomerAMG below this tolerance or from this many PPE
    // rows (io/case_file.cpp, resolve_preconditioner: the measurements behind them).
    static constexpr double amg_below_tol = 1e-3;
    static constexpr double amg_from_rows = 2e5;

    // Derived values, filled by resolve_derived() once the keys are read.
    double h() const { return method.h_factor * domain.dr0; }
    bool has_walls() const { return boundary.treatment != BoundaryTreatment::none; }
    bool ppe_read_in_place() const { return isph.solver == PpeBackendKind::hypre_bicgstab && hypre_reads_in_place(isph.preconditioner); }
    double sound_speed = 0.0;    // m/s, the c_s of the run
    std::vector<std::string> notes;   // what the reader tells the user (settings without effect)
    int dummy_layers = 0;        // the number actually used
};

// Every per-frame field a result file can hold (docs/design.md, /frames).
inline const std::vector<std::string>& all_frame_fields() {
    static const std::vector<std::string> names = {"x", "z", "ux", "uz", "rho", "p", "kind", "id", "surface"};
    return names;
}

}  // namespace wisp
