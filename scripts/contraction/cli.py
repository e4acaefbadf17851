"""``contraction``: mesh and run the sudden-contraction cases from a case file.

    contraction mesh CASE.toml --out DIR        gmsh mesh (MSH 2.2) and wall STLs only
    contraction flow CASE.toml --run-dir DIR    mesh + steady liquid flow (serial, or MPI with --np)
    contraction check CASE.toml                 validate a case file and print the resolved parameters
    contraction dem CASE.toml --run-dir DIR     DEM-only run (no liquid): release, impacts, collisions
    contraction member --run-dir DIR            one member end to end (mesh .. analyze), resuming
    contraction render RUN_DIR                  pictures of a member: flow + tracks, the wall's edge, erosion map
    contraction clean DIR                       remove what the toolkit wrote into a member directory
    contraction sweep CASE.toml --study NAME    render and run a study (velocities x fluids x seeds), -j parallel
    contraction report --study NAME             aggregate a study's finished members into runs/NAME/report/
    contraction slurm --study NAME              SLURM job array over a study's members + dependent report job
    contraction convergence CASE.toml --name N  mesh convergence of the wall-impact statistics (levels x seeds)
"""

from __future__ import annotations

import argparse
import json
import os
import select
import signal
import sys
import threading
from pathlib import Path

from erosion_post.errors import InputError  # erosion-post's readers (a wall STL it cannot read, steps.vtk_series)

from .casegen.render import TemplateError
from .config.caseconfig import CaseError, load_case
from .steps.dem import DemError
from .steps.foamrun import FoamError
from .studies.study_cli import COMMANDS as STUDY_COMMANDS
from .studies.study_cli import add_study_commands, run_study_command
from .views import VIEWS


def _add_case_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("case", type=Path, help="case file (TOML), e.g. cases/contraction/case.toml")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="SECTION.KEY=VALUE",
                   help="override a case parameter, e.g. --set flow.inlet_velocity=3.5 (repeatable)")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="contraction", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("check", help="validate a case file and print the resolved parameters")
    _add_case_args(p)

    p = sub.add_parser("mesh", help="write the gmsh mesh and the DEM wall STLs")
    _add_case_args(p)
    p.add_argument("--out", type=Path, required=True, help="output folder")

    p = sub.add_parser("flow", help="mesh and solve the steady liquid flow into a run directory")
    _add_case_args(p)
    p.add_argument("--run-dir", type=Path, required=True, help="run directory (flow/, DEM/meshes/, run.json)")
    p.add_argument("--np", type=int, default=None, help="MPI ranks (overrides run.np of the case)")
    p.add_argument("--force", action="store_true", help="replace an existing CFD case in the run directory")

    p = sub.add_parser("dem", help="render and run the DEM-only case (no liquid) into a run directory")
    _add_case_args(p)
    p.add_argument("--run-dir", type=Path, required=True, help="run directory (DEM/, run.json)")
    p.add_argument("--np", type=int, default=None, help="MPI ranks (overrides run.np of the case)")

    p = sub.add_parser("member", help="run one member end to end (mesh, flow, dem, coupled, analyze), resuming",
                       description="Runs the steps of the member in --run-dir (its case file: member.toml); "
                                   "a step already done is skipped; logs: log.<step>.")
    p.add_argument("--run-dir", type=Path, required=True, help="member directory holding member.toml")
    p.add_argument("--np", type=int, default=None, help="MPI ranks (overrides run.np of member.toml)")
    p.add_argument("--until", default=None, help="stop after this step (mesh, flow, dem, coupled, analyze)")
    p = sub.add_parser("render", help="pictures of a member run (ParaView pvbatch on a private Xvfb server)",
                       description="Renders RUN_DIR/render/flow.png (axial slice coloured by |U|, particle tracks "
                                   "by speed), wall.png (the reducing wall's inner edge: mesh edges, tracks, first "
                                   "contacts) and erosion.png (the reducing wall from upstream coloured by erosion "
                                   "depth, the sample region outlined), and views.py: the same views as a ParaView "
                                   "Python script to open interactively.")
    p.add_argument("run_dir", type=Path, help="member run directory (after `contraction member`)")
    p.add_argument("--views", default=",".join(VIEWS),
                   help=f"comma-separated views to render (default and allowed: {','.join(VIEWS)})")
    p.add_argument("--out", type=Path, default=None, help="output folder (default RUN_DIR/render)")
    p.add_argument("--depth-model", default="paper",
                   help="erosion model whose depth colours the erosion view (default paper; any of the run's "
                        "analysis models: paper, finnie, oka, dnv, ecrc)")
    p.add_argument("--no-particles", action="store_true", help="draw the flow, mesh and wall only")
    p = sub.add_parser("wet-validation", help="validate the wet-contact model (DEM-only runs) and draw its figures",
                       description="Runs the wet-contact model's validations with demDriver in the contraction's "
                                   "walls (docs/wet-contacts.md): a sphere pushed onto the reducing wall against "
                                   "Brenner (1961), immersed normal impacts at St 1-1000 against the Legendre et "
                                   "al. (2006) fit for the paper's wall (e_pw 0.36) and a nearly elastic one "
                                   "(0.97), and the pair film's momentum balance; writes OUT/approach.png, "
                                   "restitution.png, the CSVs and OUT/runs/ (about 2.5 min).")
    p.add_argument("--out", type=Path, required=True, help="output folder (created)")
    p = sub.add_parser("dispersion-validation", help="validate turbulentDispersion in homogeneous turbulence",
                       description="Runs tracers through a box of frozen homogeneous turbulence (uniform k and "
                                   "omega, no mean flow) with couplingFoam and compares their long-time dispersion "
                                   "coefficient with the one Taylor's theorem gives for the model's eddies, "
                                   "then heavy particles drifting through it at 1 and 3 times the fluctuation's "
                                   "rms against Csanady's (1963) crossing-trajectory reduction, a finding "
                                   "(docs/validation.md); writes OUT/taylor.csv, OUT/taylor.json and OUT/runs/ "
                                   "(16^3 particles, 4 s and 2 s: about 4 min). Exits 1 when the tracers' D is "
                                   "more than 5 % off.")
    p.add_argument("--out", type=Path, required=True, help="output folder (created)")
    p.add_argument("--particles-per-side", type=int, default=16,
                   help="tracers on an N^3 lattice (default 16; allowed: 2 to 40)")
    p.add_argument("--end-time", type=float, default=4.0,
                   help="simulated time in s (default 4: 200 eddy lifetimes; allowed: 0.5 to 100)")
    p = sub.add_parser("deposition-validation", help="validate turbulentDispersion against turbulent deposition "
                       "in a vertical pipe",
                       description="Solves fully developed turbulent pipe flow (Re 10,000, kOmegaSST to the wall, "
                                   "periodic), then runs particles of each size (tau+ 0.3 to 100, one size per "
                                   "run) through it with couplingFoam, frozen, with the anisotropic and the "
                                   "isotropic eddies; a particle deposits at its first wall contact. Compares the "
                                   "deposition velocity V+ with the fits of Wood (1981) and Papavergos & Hedley "
                                   "(1984) (docs/validation.md); writes OUT/deposition.csv, OUT/deposition.png, "
                                   "OUT/deposition.json and OUT/runs/deposition/ (about 17 min). Exits 1 when V+ "
                                   "(anisotropic) is off the fits by more than 3x for 1 <= tau+ <= 10 or 2x above.")
    p.add_argument("--out", type=Path, required=True, help="output folder (created)")
    p.add_argument("--particles", type=int, default=None,
                   help="particles per size (default 4000; allowed: 10 to 100000)")
    p.add_argument("--duration-plus", type=float, default=None,
                   help="run length in wall time units nu/u*^2 (default 1500; allowed: 100 to 100000)")
    p.add_argument("--tau-plus", default=None,
                   help="comma-separated tau+ of the sizes (default 0.3,1,2,5,10,20,50,100; allowed: 0.05 to 1000)")
    p.add_argument("--np", type=int, default=1, help="MPI ranks of each run (default 1; allowed: 1 to 64)")
    p.add_argument("--publish", action="store_true",
                   help="also write docs/results/deposition.md (stamped) and docs/pictures/deposition.png")
    p = sub.add_parser("clean", help="remove what the toolkit wrote into a member directory (Allclean)",
                       description="Removes the member's outputs (flow/, DEM/, CFD/, analysis/, logs, markers, "
                                   "run.json, member.toml) and nothing else: a directory without a member case "
                                   "file, or a symbolic link, is refused; other files are kept and named.")
    p.add_argument("run_dir", type=Path, help="member directory holding member.toml")
    add_study_commands(sub)
    return parser


class Terminated(KeyboardInterrupt):
    """SIGTERM (``kill``, ``timeout``, a stopped sweep), handled like Ctrl-C instead of the default sudden death,
    which would leave the running solver orphaned and run.json saying 'running'."""


def _on_sigterm(signum, frame) -> None:
    raise Terminated()


def _stdout_reader_gone() -> bool:
    """Whether standard output is a pipe whose reader has closed it (poll reports an error on its write end)."""
    try:
        poller = select.poll()
        poller.register(sys.stdout.fileno(), select.POLLOUT)
        return any(events & select.POLLERR for _, events in poller.poll(0))
    except (OSError, ValueError):
        return False


def main(argv: list[str] | None = None) -> int:
    """The command line; with ``argv`` None (the process's own arguments) an interrupted command ends by its
    signal, as shell loops and schedulers expect of a tool stopped with Ctrl-C or SIGTERM; given ``argv`` it
    returns 128 + the signal instead."""
    args = build_parser().parse_args(argv)
    in_main = threading.current_thread() is threading.main_thread()
    previous = signal.getsignal(signal.SIGTERM) if in_main else None
    if in_main and previous is not signal.SIG_IGN:      # a parent that ignores SIGTERM keeps it ignored
        signal.signal(signal.SIGTERM, _on_sigterm)
    try:
        rc = _command(args)
        sys.stdout.flush()          # a closed pipe shows here, inside the handlers, not at the interpreter's exit
        return rc
    except KeyboardInterrupt as exc:
        # Ctrl-C or SIGTERM: the running OpenFOAM / LIGGGHTS process is stopped with it (steps.foamrun) and a
        # member's step is marked failed in run.json; the next run does it again
        sig = signal.SIGTERM if isinstance(exc, Terminated) else signal.SIGINT
        print(f"contraction: interrupted ({sig.name}): stopped; a step that was running is not marked done",
              file=sys.stderr)
        if argv is None and in_main:
            sys.stderr.flush()
            signal.signal(sig, signal.SIG_DFL)
            os.kill(os.getpid(), sig)
        return 128 + sig
    except BrokenPipeError as exc:
        if not _stdout_reader_gone():
            print(f"contraction: error: {exc.strerror or exc} (a pipe the command writes to was closed)",
                  file=sys.stderr)
            return 1
        # the reader of the output went away (`contraction check CASE | head`): stop quietly, as a shell tool
        # killed by SIGPIPE does; the output nobody reads any more goes to /dev/null, not into an error
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 128 + signal.SIGPIPE
    except OSError as exc:
        # a folder or file the command cannot create, read or write (permissions, an immutable or read-only
        # folder, a full disk): one line naming it; the step that met it has written nothing it could not finish
        where = f"{exc.filename}: " if exc.filename else ""
        print(f"contraction: error: {where}{exc.strerror or exc} (the command could not create, read or write it)",
              file=sys.stderr)
        return 1
    finally:
        if in_main and previous is not None and previous is not signal.SIG_IGN:
            signal.signal(signal.SIGTERM, previous)


def _command(args) -> int:
    if args.command in STUDY_COMMANDS:
        return run_study_command(args)
    if args.command == "clean":
        from .steps.member import CleanError, MemberBusy, clean_member
        try:
            removed, kept = clean_member(args.run_dir)
        except (CleanError, MemberBusy, OSError) as exc:
            print(f"contraction: error: {exc}", file=sys.stderr)
            return 1
        print(f"clean: removed {len(removed)} entr{'y' if len(removed) == 1 else 'ies'} of {args.run_dir}"
              + (f"; kept {len(kept)} the toolkit did not write: {', '.join(kept)}" if kept else ""))
        return 0
    if args.command == "render":
        from .steps.rundir import MemberBusy
        from .views.pictures import RenderError, render_member
        try:
            s = render_member(args.run_dir, [v for v in args.views.split(",") if v], args.out, args.depth_model,
                              with_particles=not args.no_particles)
        except (RenderError, MemberBusy) as exc:
            print(f"contraction: error: {exc}", file=sys.stderr)
            return 1
        print(f"render: {', '.join(s['files'])} ({s['tracks']} tracks from {s['frames']} VTK frames, "
              f"{s['contacts']} first contacts; {s['wall_time_s']:.1f} s)")
        return 0
    if args.command == "wet-validation":
        from .validation.immersed_contacts import write_validation
        try:
            summary = write_validation(args.out)
        except (CaseError, DemError) as exc:
            print(f"contraction: error: {exc}", file=sys.stderr)
            return 1
        print(json.dumps(summary, indent=2))
        print(f"wet-validation: {args.out / 'approach.png'}, {args.out / 'restitution.png'}")
        return 0
    if args.command == "dispersion-validation":
        from .steps import foamrun
        from .validation.dispersion import TAYLOR_WALKS, TaylorSpec, write_taylor_validation
        if not 2 <= args.particles_per_side <= 40:
            return _usage(f"--particles-per-side {args.particles_per_side} is out of range; allowed: 2 to 40")
        if not 0.5 <= args.end_time <= 100:
            return _usage(f"--end-time {args.end_time:g} is out of range; allowed: 0.5 to 100 s")
        try:
            r = write_taylor_validation(args.out, TaylorSpec(n_side=args.particles_per_side,
                                                             end_time=args.end_time))
        except foamrun.FoamError as exc:
            print(f"contraction: error: {exc}", file=sys.stderr)
            return 1
        for walk in TAYLOR_WALKS:
            w = r[walk]
            print(f"dispersion-validation ({walk}): D = {w['D_mean']:.4g} m2/s against Taylor's "
                  f"{w['reference']:.4g} m2/s ({100 * w['rel_error']:+.1f} %, allowed +-{100 * w['tolerance']:.0f} "
                  f"%): {'passed' if w['passed'] else 'FAILED'}")
        for c in r["csanady"]:
            walk = f"{c['walk']}, {c['crossing']} crossing" if c["crossing"] else c["walk"]
            print(f"dispersion-validation ({walk}, heavy, v_t/sigma {c['drift_ratio']:.2f}): D / D_0 along "
                  f"the drift {c['along']:.3f} (Csanady {c['csanady_along']:.3f}), across {c['across']:.3f} "
                  f"(Csanady {c['csanady_across']:.3f})")
        print(f"dispersion-validation: {args.out / 'taylor.csv'}")
        return 0 if r["passed"] else 1
    if args.command == "deposition-validation":
        return _deposition_validation(args)
    if args.command == "member":
        from .steps.member import MemberBusy, StepError, run_member
        try:
            run_member(args.run_dir, args.np, args.until)
        except (CaseError, StepError, MemberBusy) as exc:
            print(f"contraction: error: {exc}", file=sys.stderr)
            return 1
        return 0
    try:
        overrides = list(args.overrides)
        if getattr(args, "np", None) is not None:
            overrides.append(f"run.np={args.np}")
        case = load_case(args.case, overrides)
        target = getattr(args, "run_dir", None) or getattr(args, "out", None)
        if target is not None and args.command in ("flow", "dem"):
            from .steps.foamrun import foam_path_problem
            if foam_path_problem(target):
                raise CaseError(f"--run-dir: {foam_path_problem(target)}")
        if args.command == "check":
            print(json.dumps(case.to_dict(), indent=2))
        elif args.command == "mesh":
            from .casegen.mesh import build_contraction
            from .casegen.wall_stl import write_wall_stls
            info = build_contraction(case.geometry, case.mesh, args.out / "contraction.msh")
            tris = write_wall_stls(case.geometry, case.stl, args.out)
            print(f"mesh: {info['cells']} hexahedra -> {args.out / 'contraction.msh'}; STL triangles {tris}")
        elif args.command == "flow":
            from .steps.flowcase import run_flow_case
            s = run_flow_case(case, args.run_dir, force=args.force)
            print(f"flow: {s['cells']} cells, {s['iterations']} iterations ({s['convergence']}), "
                  f"{s['wall_time_total_s']:.0f} s; "
                  f"pressure drop {s['pressure_drop_Pa']:.1f} Pa; dp/dz upstream {s['dpdz_upstream_Pa_m']:.1f} "
                  f"Pa/m ({100 * s['dpdz_upstream_error']:+.2f} % vs theory); summary: "
                  f"{args.run_dir / 'flow/flow-summary.json'}")
        elif args.command == "dem":
            from .steps.dem import run_dem_case
            s = run_dem_case(case, args.run_dir)
            print(f"dem: {s['particles']} particles, {s['steps']} steps on {s['np']} rank(s), "
                  f"{s['wall_time_s']:.1f} s; rows {s['rows']}; tables: {args.run_dir / 'DEM/post'}")
    except (CaseError, TemplateError, FoamError, FileExistsError, DemError, InputError) as exc:
        print(f"contraction: error: {exc}", file=sys.stderr)
        return 2
    return 0


def _deposition_validation(args) -> int:
    """contraction deposition-validation: the checked options, the run, its one-line verdict."""
    from dataclasses import replace

    from .results import ResultsError
    from .steps import foamrun
    from .validation.deposition import DepositionSpec, write_deposition_validation

    spec = DepositionSpec(np=args.np)
    if not 1 <= args.np <= 64:
        return _usage(f"--np {args.np} is out of range; allowed: 1 to 64")
    if args.particles is not None:
        if not 10 <= args.particles <= 100_000:
            return _usage(f"--particles {args.particles} is out of range; allowed: 10 to 100000")
        spec = replace(spec, particles=args.particles)
    if args.duration_plus is not None:
        if not 100 <= args.duration_plus <= 1e5:
            return _usage(f"--duration-plus {args.duration_plus:g} is out of range; allowed: 100 to 100000")
        spec = replace(spec, duration_plus=args.duration_plus)
    if args.tau_plus is not None:
        try:
            taus = tuple(float(t) for t in args.tau_plus.split(","))
        except ValueError:
            taus = ()
        if not taus or not all(0.05 <= t <= 1000 for t in taus):
            return _usage(f"--tau-plus {args.tau_plus!r} is not a comma-separated list of numbers from 0.05 to 1000")
        spec = replace(spec, tau_plus=taus)
    try:
        r = write_deposition_validation(args.out, spec, publish=args.publish)
    except (foamrun.FoamError, RuntimeError, ResultsError) as exc:
        print(f"contraction: error: {exc}", file=sys.stderr)
        return 1
    rows = {f"{x['tau_plus']:g}": x for x in r["rows"] if x["fluctuation"] == "anisotropic"}
    shown = ", ".join(f"{t}: {rows[t]['v_plus']:.3g}" for t in rows)
    mixed = r.get("well_mixed")
    mixed_text = (f"; tracers {'stay' if mixed['passed'] else 'do NOT stay'} well mixed (largest departure "
                  f"{mixed['worst_sigmas']:.1f} sd)" if mixed else "")
    print(f"deposition-validation: u* = {r['flow']['u_star']:.4g} m/s (f {r['flow']['friction_factor']:.4g}, "
          f"Blasius {r['flow']['friction_factor_blasius']:.4g}); V+ (anisotropic) at tau+ {shown}: "
          f"{'within' if r['passed'] else 'NOT within'} the fits' factors{mixed_text}; {args.out / 'deposition.csv'}")
    return 0 if r["passed"] and (not mixed or mixed["passed"]) else 1


def _usage(message: str) -> int:
    """A validation command's bad option: its one line on stderr, exit 2."""
    print(f"contraction: error: {message}", file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main())
