#pragma once
// Everything a scheme advances: the particles, their cell grid and neighbour list,
// the clock, and where the step's time went.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "cell_grid.hpp"
#include "neighbour_list.hpp"
#include "particle_store.hpp"
#include "rank_team.hpp"
#include "scene_setup.hpp"
#include "settings.hpp"
#include "solid_walls.hpp"
#include "time_step.hpp"

namespace wisp {

// Seconds spent in each phase, summed over the run (docs/design.md /summary).
struct PhaseTimes {
    double neighbours = 0;    // cell sort, reorder, neighbour list
    double sort = 0;          // the cell sort and reorder alone (part of neighbours)
    double density = 0;       // density, equation of state, free surface, dummies
    double forces = 0;        // acceleration and continuity passes
    double integration = 0;   // predictor, corrector, dt, health check
    double output = 0;        // probes, series, frames
    double ppe_assemble = 0;  // ISPH: building the pressure Poisson system
    double ppe_solve = 0;     // ISPH: solving it
    double exchange = 0;      // several ranks: sending and receiving the shares (part of the above)
};

struct World {
    Settings settings;
    RankTeam team;   // the ranks that run the case (one by default)
    ParticleStore ps;
    SceneExtent extent{};
    SolidWalls solids;   // the case's [[walls]] (none in most cases), where they are now

    // The [[walls]] that move (src/walls/wall_motion.hpp): each of their wall and dummy
    // particles by id, the shape it belongs to and where it starts.
    struct MovingWalls {
        std::vector<std::uint32_t> ids;
        std::vector<int> shape;
        std::vector<double> x0, z0;
        std::vector<int> shape_of_id;          // every particle's moving shape, or -1 (empty where none moves)
        // Each shape's displacement, velocity and acceleration at the time they were last placed.
        std::vector<WallMotion::Vec> shift, velocity, acceleration;
        double speed = 0.0;                    // the largest of their speeds, then
        bool empty() const { return ids.empty(); }
    } moving;
    // Puts the moving walls' particles (and their solids) where their laws have them at
    // `time`, at their velocity then. The schemes call it at each stage's time.
    void place_walls(double time);
    // The largest speed of a fluid particle or a moving wall: what a neighbour list's skin
    // must allow for.
    double max_speed() const { return std::max(max_fluid_norm(ps.ux, ps.uz), moving.speed); }
    CellGrid grid;
    NeighbourList neighbours;
    std::vector<std::uint8_t> reorder_bytes;   // reorder()'s scratch for the byte fields
    std::vector<std::uint32_t> order;
    PhaseTimes times;
    double t = 0.0;
    long step = 0;
    double last_dt = 0.0;
    TimeStep last_step;   // the step's bounds and what set it, for /series (src/time_step.hpp)
    // ISPH and WCSPH's Verlet step: the largest fluid acceleration of the last step, which
    // bounds the next step (Eq. 23's f_a); kept in the frames, so that a restart's first
    // step is the same.
    double last_max_accel = 0.0;
    // WCSPH's Verlet step: whether last_max_accel, which its dt needs before the step's
    // one force pass, is there: not before a fresh run's first step; a restart reads it.
    bool rates_carried = false;
    std::size_t fluid_count = 0;
    // Particles that live through the run (fluid, wall, dummy walls); mirror walls' images
    // come and go above it.
    std::size_t persistent_count = 0;
    bool mirror_walls = false;
    long mirror_bounces = 0;   // fluid particles reflected back across a mirror wall
    long spilled_count = 0;    // fluid particles that went over a side wall's top
    // WCSPH with time.stepping = "dual": the steps that began with a fresh neighbour list
    // (the advection steps; with "single" every step does).
    long advection_steps = 0;
    long ppe_iterations = 0;   // ISPH: solver iterations summed over the steps
    long ppe_unconverged = 0;  // ISPH: solves that stopped at isph.max_iter
    // No particle of a gravity-driven flow in this tank can be this fast: ten times the
    // speed of a free fall from the tank's top (infinite without gravity).
    double speed_limit = 0.0;

    explicit World(const Settings& s, RankTeam ranks = RankTeam::single());

    // Several ranks: sends this rank's share of each field (the particles of its blocks) to
    // every rank, so that every rank holds all of them (rank_team.hpp). A pass that reads
    // what another particle's pass wrote comes after the share of it; nothing on one rank.
    template <class... Fields>
    void share(Fields&... fields) {
        if (!team.many()) return;
        const double t0 = omp_get_wtime();
        (team.share(fields), ...);
        times.exchange += omp_get_wtime() - t0;
    }

    // The pressure a dummy particle (or mirror image) i carries beyond its anchor a's:
    // rho0 g . (r_i - r_a) with boundary.dummy_pressure = "hydrostatic" (Adami, Hu & Adams
    // 2012, for a wall at rest), 0 with "copy".
    // gravity_scale: gravity_scale() of this pass, asked once by the caller.
    double dummy_offset(std::uint32_t i, std::uint32_t a, double gravity_scale) const {
        return gravity_scale * (dummy_rho0_gx_ * (ps.x[i] - ps.x[a]) + dummy_rho0_gz_ * (ps.z[i] - ps.z[a]));
    }

    // The share of physics.gravity the fluid feels at the current time t: with
    // physics.gravity_ramp = T > 0 it rises as (1 - cos(pi t / T)) / 2 from 0 to 1 over
    // T, smoothly at both ends, so that still water started from P = 0 is loaded slowly
    // beside its acoustic period and does not ring (Adami, Hu & Adams 2012, section 6);
    // 1 from T on and always without a ramp. A step takes the value at its start.
    double gravity_scale() const {
        const double ramp = settings.physics.gravity_ramp;
        return t < ramp ? 0.5 * (1.0 - std::cos(3.141592653589793 * t / ramp)) : 1.0;
    }

    // The largest skin the cell grid supports; a scheme that needs more shortens dt.
    // WCSPH needs about C_t h u_max / c_s, 0.01 h in a dam break, when it sorts every step;
    // with time.stepping = "dual" its list serves a whole advection step: time.skin h.
    double max_skin() const { return settings.time.dual ? settings.time.skin * settings.h() : 0.05 * settings.h(); }

    // The mass every particle has, or 0 where they differ (the paper's massless repulsive
    // walls, spilled fluid): the pair passes then take it as a constant rather than gather
    // m_j, which gives the same sums bit for bit. Set by sort().
    double common_mass() const { return common_mass_; }

    // Cell sort and reorder of every state field (with mirror walls, after making this
    // step's images; in an open domain, on a grid fitted to the particles); sets the
    // threads' blocks.
    void sort();
    // With mirror walls: puts the images back in step with their fluid particles, after a
    // scheme has moved the fluid inside a step. Otherwise nothing.
    void refresh_images();
    // Moves the clock by one step of dt, then takes out the fluid that went over a wall
    // (spill_over_walls) and checks the rest (check_health).
    void end_step(double dt, bool walls_may_leak) {
        t += dt;
        ++step;
        last_dt = dt;
        spill_over_walls();
        check_health(walls_may_leak);
    }

    // Where a fluid particle stands against the walls: the one definition used by spilling,
    // the health check, fluid_outside and fluid_in_walls (docs/design.md, "Inside, in a
    // wall, over, through").
    //  - over: beyond a side wall's inner face and higher than its top less the wall's
    //    thickness (the top corner region, where a run-up jet rounds the corner): it went
    //    over the wall, or is going over it.
    //  - through: beyond the outermost wall particles (left, right, floor), where nothing
    //    pushes it back; with mirror walls more than dr0 / 2 past a wall plane, where its
    //    image would lie inside the fluid.
    //  - in_wall: short of that, but past the line of the first wall particles (dr0 / 2
    //    outside the tank), or past a mirror wall's plane: the walls push it back.
    //  - in a [[walls]] solid (SolidWalls::depth): through deeper than its wall line and
    //    dummies (T), in_wall deeper than dr0 / 2. A plate is 2 T thick, so a particle in it
    //    is at most in_wall.
    //  - inside: everything else, a splash above the tank included.
    enum class WallSide { inside, in_wall, over, through };
    WallSide wall_side(std::uint32_t i) const;
    WallSide tank_side(std::uint32_t i) const;   // the same against the tank's walls alone

    // A fluid particle over a side wall has left the tank: it becomes `spilled` (massless,
    // at rest, counted in spilled_count) and the run goes on.
    void spill_over_walls();

    // Throws RunFailure naming the step, time and particle if a fluid particle holds a
    // non-finite value, is faster than speed_limit or, unless walls may leak (repulsive
    // walls), went through a wall (the lowest such id, for any thread count).
    void check_health(bool walls_may_leak) const;

    // The largest |(a_i, b_i)| over fluid particles: max speed with (ux, uz), max
    // acceleration with (ax, az). An exact reduction: the same for any thread count.
    double max_fluid_norm(const std::vector<double>& a, const std::vector<double>& b) const;

    // Fluid particles through a wall (wall_side); nonzero in a run that goes on only with
    // repulsive walls, which may leak.
    std::size_t fluid_outside() const { return count_fluid(WallSide::through); }
    // Fluid particles in a wall (wall_side), pushed back by it.
    std::size_t fluid_in_walls() const { return count_fluid(WallSide::in_wall); }
    std::size_t count_fluid(WallSide where) const;

    // Neighbour list of radius 2h + skin (skin <= max_skin()) over the sorted particles;
    // with distances, the entries' squared distances for the next density pass
    // (NeighbourList::build).
    void find_neighbours(double skin, PairFactors* distances = nullptr);

private:
    void configure_grid(double xmin, double zmin, double xmax, double zmax);
    void follow_particles();
    double dummy_rho0_gx_ = 0.0, dummy_rho0_gz_ = 0.0;   // rho0 g, or 0 (dummy_offset)
    double common_mass_ = 0.0;
};

}  // namespace wisp
