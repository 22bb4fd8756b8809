// wisp command line (docs/design.md "Command line"): run, check, info.
// Exit status: 0 success, 1 the run failed, 2 bad input.
#include <omp.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "case_file.hpp"
#include "case_keys.hpp"
#include "errors.hpp"
#include "decomposition.hpp"
#include "launch.hpp"
#include "rank_team.hpp"
#include "result_file.hpp"
#include "restart.hpp"
#include "result_info.hpp"
#include "simulation.hpp"
#include "version.hpp"

namespace {

const char* usage = R"(wisp - WCSPH and ISPH for free-surface flows

usage:
  wisp run CASE.toml [--set KEY=VALUE]... [--out FILE.h5] [--threads N] [--quiet]
  wisp run --restart FILE.h5 [--from-frame N] [CASE.toml] [--set KEY=VALUE]... [--out NEW.h5]
           [--force] [--threads N] [--quiet]
  mpirun -np P wisp run ...    the same run across P MPI ranks, each with --threads N
  wisp check CASE.toml [--set KEY=VALUE]... [--ranks P]
  wisp check --keys
  wisp info FILE.h5
  wisp --help | --version

run     runs the case and writes FILE.h5 (HDF5) and FILE.xdmf (for ParaView);
        prints one summary line on stdout
check   validates the case file and prints the resolved settings as TOML, then the
        keys without effect in the case (and with --ranks P how P ranks share the cells);
        with --keys, every key a case file can hold, its type, default and allowed values
info    prints what a result file holds

options:
  --set KEY=VALUE   overrides a case key by its dotted path, e.g. --set time.t_end=0.5,
                    --set method.density=continuity, --set domain.dr0=0.0025
                    (VALUE is read as TOML; a bare word is a string)
  --out FILE.h5     result file (default: output.file of the case, else CASE_NAME.h5)
  --threads N       OpenMP threads (default: OMP_NUM_THREADS, else every core)
  --quiet           no progress line
  --ranks P         (check) how P MPI ranks (mpirun -np P wisp run) would share the cells
  --keys            (check) every key of a case file: type, default, allowed values
  --restart FILE.h5 continues the run of FILE.h5 from its last complete frame, with the
                    settings stored in it (or CASE.toml's, if given), appending to it
                    (or to a copy, with --out); only time.t_end and [output] may change
  --from-frame N    continues from frame N instead
  --force           lets a restart change other settings (recorded in the file), or
                    discard the frames after N of FILE.h5

exit status: 0 success, 1 the run failed (diverged), 2 bad input
)";

struct Args {
    std::string command, target, out, restart;
    std::vector<std::string> overrides;
    int threads = 0, from_frame = -1, ranks = 0;
    bool quiet = false, force = false, keys = false;
};

long whole_number(const std::string& option, const std::string& v, long lowest) {
    char* end = nullptr;
    const long n = std::strtol(v.c_str(), &end, 10);
    if (v.empty() || *end || n < lowest || n > 1000000000)
        throw wisp::InputError(option + ": expected a whole number >= " + std::to_string(lowest) + ", got '" + v + "'");
    return n;
}

Args parse_args(int argc, char** argv) {
    Args a;
    std::vector<std::string> rest(argv + 1, argv + argc);
    if (rest.empty()) throw wisp::InputError("no command given; try wisp --help");
    a.command = rest[0];
    for (std::size_t k = 1; k < rest.size(); ++k) {
        const std::string& arg = rest[k];
        auto value = [&]() -> const std::string& {
            if (k + 1 >= rest.size()) throw wisp::InputError(arg + ": needs a value");
            return rest[++k];
        };
        if (arg == "--set") a.overrides.push_back(value());
        else if (arg.rfind("--set=", 0) == 0) a.overrides.push_back(arg.substr(6));
        else if (arg == "--out") a.out = value();
        else if (arg == "--threads") {
            a.threads = static_cast<int>(whole_number(arg, value(), 1));
            if (a.threads > 4096) throw wisp::InputError("--threads: at most 4096");
        } else if (arg == "--restart") a.restart = value();
        else if (arg == "--from-frame") a.from_frame = static_cast<int>(whole_number(arg, value(), 0));
        else if (arg == "--force") a.force = true;
        else if (arg == "--ranks") a.ranks = static_cast<int>(whole_number(arg, value(), 1));
        else if (arg == "--quiet") a.quiet = true;
        else if (arg == "--keys") a.keys = true;
        else if (arg.rfind("--", 0) == 0) throw wisp::InputError("unknown option " + arg + "; try wisp --help");
        else if (a.target.empty()) a.target = arg;
        else throw wisp::InputError("unexpected argument '" + arg + "'");
    }
    if (a.keys) {
        if (a.command != "check") throw wisp::InputError(a.command + ": --keys belongs to 'wisp check'");
        if (!a.target.empty() || !a.overrides.empty() || a.ranks)
            throw wisp::InputError("check --keys takes no case file, --set or --ranks: it prints every key of any case");
        return a;
    }
    if (a.target.empty() && a.restart.empty()) throw wisp::InputError(a.command + ": needs a file; try wisp --help");
    if (a.command != "run" && (a.threads || a.quiet || !a.out.empty() || !a.restart.empty() || a.force))
        throw wisp::InputError(a.command + ": --out, --threads, --quiet, --restart and --force belong to 'wisp run'");
    if (a.restart.empty() && (a.from_frame >= 0 || a.force))
        throw wisp::InputError("--from-frame and --force belong to a restart (--restart FILE.h5)");
    if (a.command == "info" && !a.overrides.empty()) throw wisp::InputError("info: --set belongs to 'wisp run' and 'wisp check'");
    if (a.command != "check" && a.ranks) throw wisp::InputError(a.command + ": --ranks belongs to 'wisp check'");
    return a;
}

// The ranks of this run (rank_team.hpp): every rank of mpirun's, else this process alone.
wisp::RankTeam team = wisp::RankTeam::single();

// Prints on the first rank only (every rank finds the same).
bool leads() { return team.leads(); }

// Several ranks: whether the first rank's `ok` holds, told to every rank, so that all of
// them stop, or none, where only the first rank can fail (its result file).
bool first_rank_says(bool ok) {
    if (!team.many()) return ok;
    int flag = ok;
    MPI_Bcast(&flag, 1, MPI_INT, 0, team.comm());
    return flag != 0;
}

// The result file, opened by the first rank alone; the others write nothing.
template <class... Args>
std::unique_ptr<wisp::ResultFile> open_output(const std::string& path, Args&&... args) {
    std::unique_ptr<wisp::ResultFile> out;
    std::string why;
    if (leads()) {
        try {
            out = std::make_unique<wisp::ResultFile>(path, std::forward<Args>(args)...);
        } catch (const std::exception& e) {
            why = e.what();
        }
    }
    if (!first_rank_says(why.empty())) throw wisp::InputError(leads() ? why : "the first rank could not open " + path);
    return out;
}

// The wisp-plot beside this executable (build/wisp-plot in the build folder, PREFIX/bin once
// installed), as the user would type it.
std::string plot_command = "wisp-plot";

// After the summary, on a terminal: where the result is and the command that shows it.
void say_where_the_result_is(const wisp::ResultFile& out) {
    const std::filesystem::path h5(out.path());
    std::filesystem::path png = h5;
    png.replace_extension(".png");
    std::filesystem::path xdmf = h5;
    xdmf.replace_extension(".xdmf");
    std::printf("wisp: the result is in %s (open %s in ParaView); its last frame as a picture: %s %s --frame -1 %s\n",
                h5.c_str(), xdmf.c_str(), plot_command.c_str(), h5.c_str(), png.c_str());
}

// Runs to the end into `out` (null on every rank but the first); the first rank prints the
// summary line, or the failure and what was kept.
int run_into(wisp::Simulation& sim, wisp::ResultFile* out, const Args& a) {
    const char* scheme = sim.world().settings.method.scheme == wisp::SchemeKind::isph ? "isph" : "wcsph";
    try {
        const wisp::RunSummary r = sim.run(out, !a.quiet && leads());
        if (!out) return 0;
        std::printf("wisp: scheme=%s particles=%zu steps=%ld advection_steps=%ld acoustic_per_advection=%.3g t=%.6g wall_s=%.3f mean_dt=%.4g ppe_iters_mean=%.3g "
                    "boundary=%zu outside=%zu in_walls=%zu bounces=%ld spilled=%ld ranks=%d threads=%d frames=%d status=\"%s\" out=%s\n",
                    scheme, r.particles, r.steps, r.advection_steps, r.advection_steps ? double(r.steps) / r.advection_steps : 0.0, r.t, r.wall_s, r.mean_dt, r.ppe_iters_mean, r.boundary_particles, r.fluid_outside, r.fluid_in_walls,
                    r.mirror_bounces, r.spilled, r.ranks, r.threads, out->frames(), r.status.c_str(), out->path().c_str());
        if (!a.quiet && isatty(STDOUT_FILENO)) say_where_the_result_is(*out);
        return 0;
    } catch (const wisp::RunFailure& e) {   // found alike on every rank (World::check_health)
        if (out)
            std::fprintf(stderr, "wisp: error: %s\nwisp: %d frames written before it are kept in %s\n", e.what(),
                         out->frames(), out->path().c_str());
        return 1;
    }
}

// Several ranks: OpenMP threads alike on every rank (the fewest any has), since the ranks
// cut the cells into ranks x threads blocks alike (cell_grid.hpp).
void set_threads(const Args& a) {
    if (a.threads) omp_set_num_threads(a.threads);
    if (!team.many()) return;
    int threads = omp_get_max_threads(), fewest = threads;
    MPI_Allreduce(&threads, &fewest, 1, MPI_INT, MPI_MIN, team.comm());
    omp_set_num_threads(fewest);
}

int run(const Args& a) {
    wisp::Settings s = wisp::load_case(a.target, a.overrides);
    if (!a.out.empty()) s.output.file = a.out;
    set_threads(a);
    wisp::Simulation sim(s, team);   // any refusal comes before a file is written
    if (leads()) {
        for (const std::string& note : s.notes) std::fprintf(stderr, "wisp: note: %s\n", note.c_str());
        if (std::filesystem::exists(s.output.file))   // said even with --quiet: it is data being replaced
            std::fprintf(stderr, "wisp: replacing %s\n", s.output.file.c_str());
    }
    const char* scheme = s.method.scheme == wisp::SchemeKind::isph ? "isph" : "wcsph";
    const auto out = open_output(s.output.file, sim.world(), scheme, wisp::settings_to_toml(s));
    return run_into(sim, out.get(), a);
}

// wisp run --restart FILE.h5: everything is checked before anything is written.
int restart(const Args& a) {
    const wisp::RestartPlan plan = wisp::plan_restart({a.restart, a.from_frame, a.target, a.overrides, a.out, a.force});
    set_threads(a);
    wisp::Simulation sim(plan.settings, team);
    std::string changes;
    for (const std::string& c : plan.changes) changes += (changes.empty() ? "" : "; ") + c;
    if (leads()) {
        for (const std::string& note : plan.settings.notes) std::fprintf(stderr, "wisp: note: %s\n", note.c_str());
        if (plan.forced) std::fprintf(stderr, "wisp: note: forced, and recorded in the file: %s\n", changes.c_str());
    }
    // Every rank reads the frame (the file does not depend on how many ranks wrote it), and
    // has closed it before the first rank writes to it.
    sim.resume_from(plan.source, plan.frame);
    if (team.many()) MPI_Barrier(team.comm());
    if (leads() && !plan.in_place) {
        if (std::filesystem::exists(plan.target)) std::fprintf(stderr, "wisp: replacing %s\n", plan.target.c_str());
        std::filesystem::copy_file(plan.source, plan.target, std::filesystem::copy_options::overwrite_existing);
    }
    if (!a.quiet && leads())
        std::fprintf(stderr, "wisp: continuing %s from frame %d (t = %.6g s, step %ld) into %s\n", plan.source.c_str(),
                     plan.frame, plan.t, sim.world().step, plan.target.c_str());
    const wisp::Continuation c{plan.frame, plan.source, wisp::settings_to_toml(plan.settings), changes, plan.forced};
    const auto out = open_output(plan.target, sim.world(), c);
    return run_into(sim, out.get(), a);
}

}  // namespace

int main(int argc, char** argv) {
    if (const std::filesystem::path self(argv[0]); self.has_parent_path() &&
                                                    std::filesystem::exists(self.parent_path() / "wisp-plot"))
        plot_command = (self.parent_path() / "wisp-plot").string();
    // Started by mpirun as several ranks: 'wisp run' runs the case across them; the other
    // commands refuse, with one line from the first rank and exit 2 from every one.
    if (const int ranks = wisp::launched_ranks(); ranks > 1) {
        if (argc < 2 || std::string(argv[1]) != "run") {
            if (wisp::launched_rank() == 0) std::fprintf(stderr, "wisp: error: %s\n", wisp::ranks_refusal(ranks).c_str());
            return 2;
        }
        wisp::initialise_mpi();
        team = wisp::RankTeam::of(MPI_COMM_WORLD);
    }
    try {
        if (argc >= 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h" || std::string(argv[1]) == "help")) {
            std::fputs(usage, stdout);
            return 0;
        }
        if (argc >= 2 && std::string(argv[1]) == "--version") {
            std::printf("wisp %s\n", wisp::wisp_version);
            return 0;
        }
        const Args a = parse_args(argc, argv);
        if (a.command == "run") return a.restart.empty() ? run(a) : restart(a);
        if (a.command == "check" && a.keys) {
            std::fputs(wisp::describe_case_keys().c_str(), stdout);
            return 0;
        }
        if (a.command == "check") {
            const wisp::Settings s = wisp::load_case(a.target, a.overrides);
            wisp::make_scheme(s);   // the same refusals as 'run'
            for (const std::string& note : s.notes) std::fprintf(stderr, "wisp: note: %s\n", note.c_str());
            // The ranks' shares first: a refusal prints nothing else.
            const std::string shares = a.ranks ? wisp::describe(wisp::decompose(s, a.ranks)) : std::string();
            std::fputs(wisp::settings_to_toml(s).c_str(), stdout);
            // The keys whose value cannot change this run, as TOML comments (io/case_keys.hpp).
            const auto inert = wisp::inert_keys(s);
            if (!inert.empty()) std::fputs("\n# Keys without effect in this case (a case that sets one gets a note):\n", stdout);
            for (const auto& k : inert) std::fprintf(stdout, "#   %s: %s\n", k.key.c_str(), k.reason.c_str());
            if (const std::string why = wisp::auto_preconditioner_choice(s); !why.empty())
                std::fprintf(stdout, "\n# %s\n", why.c_str());
            if (!shares.empty()) std::fprintf(stdout, "\n%s", shares.c_str());
            return 0;
        }
        if (a.command == "info") {
            wisp::print_result_info(a.target, std::cout);
            return 0;
        }
        throw wisp::InputError("unknown command '" + a.command + "'; try wisp --help");
    } catch (const wisp::InputError& e) {   // the case and the command line: alike on every rank
        if (leads()) std::fprintf(stderr, "wisp: error: %s\n", e.what());
        return 2;
    } catch (const wisp::RunFailure& e) {
        if (leads()) std::fprintf(stderr, "wisp: error: %s\n", e.what());
        return 1;
    } catch (const std::exception& e) {   // may be one rank's alone: the others are stopped with it
        std::fprintf(stderr, "wisp: internal error%s: %s\n", team.many() ? (" on rank " + std::to_string(team.rank())).c_str() : "",
                     e.what());
        if (team.many()) MPI_Abort(team.comm(), 1);
        return 1;
    }
}
