"""Run a translated case through the LAMMPS library and write the dp3D outputs.

The physics is all in the generated case.lmp; this module only runs it in
chunks (the same chunks as in.dp3d), and between chunks writes the dp3D files
on their schedule. It does no per-step work.
"""

from __future__ import annotations

import dataclasses
import math
import os
import time
from pathlib import Path

from dp3d_lmp.translators.coordfile import (
    DP3D_COORD_HEADER,
    CoordFile,
    ObjectKind,
    Particle,
    format_coord,
)
from dp3d_lmp.translators.fortran import format_e, format_e_column
from dp3d_lmp.translators.histc import (
    BOND_STATUSES,
    DISPLACEMENT_HISTORY,
    ContactHistory,
    WrittenContact,
    dp3d_histc_text,
)
from dp3d_lmp.translators.lammps_input import CHUNK_KEYWORDS, RUN_CHUNK, Translation
from dp3d_lmp.translators.lammps_syntax import compute, equal
from dp3d_lmp.translators.large_dens import format_voronoi_dens
from dp3d_lmp.translators.periodic import nearest_image
from dp3d_lmp.translators.plugin_columns import (
    BOND_BREAK_COLUMNS,
    CONTACT_SUMS,
    OBJECT_VECTOR,
    PARTICLE_VIRIAL_COLUMNS,
    PARTICLE_VIRIAL_VECTOR,
    STATE_VECTOR,
    TENSOR_COMPONENTS,
    index,
    ref,
)
from dp3d_lmp.translators.plugin_columns import CONTACT_COLUMNS as CONTACT_NAMES
from dp3d_lmp.translators.plugin_columns import OBJECT_CONTACT_COLUMNS as OBJECT_CONTACT_NAMES

from . import dp3d_tables
from .dp3d_log import log_block, log_coord_notice, log_units_block
from .gathered import gather_particles
from .interrupts import RunControl
from .pair_coordination import pair_coordinations
from .progress import RECORD_KEY, Progress, StallWatch
from .schedule import QUANTITY, Schedule
from .writers import (
    CONTACT_STATUSES,
    CSTATUS_COLUMNS,
    LARGE_DENS_STATUSES,
    TSTRESS_COLUMNS,
    VISCOPLASTIC_STATUSES,
    ZAVE_COLUMNS,
    ColumnFile,
    LogFile,
)

THERMO = ("step", "time", "dt", "v_dp3d_density", "v_dp3d_density_geom", "v_dp3d_eps_xx",
          "v_dp3d_eps_yy", "v_dp3d_eps_zz", "v_dp3d_epsx", "v_dp3d_epsy", "v_dp3d_epsz",
          "v_dp3d_epsmax", "v_dp3d_epsvdot",
          "v_dp3d_epsxdot", "v_dp3d_epsydot", "v_dp3d_epszdot", "v_dp3d_sig_xx",
          "v_dp3d_sig_yy", "v_dp3d_sig_zz", "v_dp3d_sig_xy", "v_dp3d_sig_xz", "v_dp3d_sig_yz",
          "v_dp3d_pressure", "c_dp3d_ke", "c_dp3d_kinetic", "c_dp3d_erot", "c_dp3d_force_error",
          "v_dp3d_ekin_norm", "v_dp3d_z", "v_dp3d_aoR",
          *(ref("c_dp3d_state", STATE_VECTOR, n) for n in ("contacts", "mean_a",
                                                          "plastic_loading",
                                                          "plastic_unloading", "ksnap",
                                                          *CONTACT_SUMS, "bonds",
                                                          "broken_bonds")),
          "atoms", "v_dp3d_mean_radius", "v_dp3d_radius_deviation", "v_dp3d_ups")
# with stress_ref objects: Love's stress of the whole packing, what dp3D's tstress shows
LOVE_THERMO = (*(f"v_dp3d_love_sig_{c}" for c in TENSOR_COMPONENTS), "v_dp3d_love_pressure")
# the stiffness bonds' split of the stress (tstress C31-C39)
BOND_STRESS_THERMO = (*(f"v_dp3d_bond_sig_{c}{c}_{part}" for part in range(3) for c in "xyz"),
                      "v_dp3d_elastic_energy")
# the sintering mode: its temperature (tstress C29) and its necks' statuses (cstatus C30, C31)
SINTER_THERMO = ("v_dp3d_temperature_c", ref("c_dp3d_state", STATE_VECTOR, "small_sinter"),
                 ref("c_dp3d_state", STATE_VECTOR, "sinter_equil"))
# Love's stress's other triangle, l_y F_x ... (dp3D's sigxy, sigxz, sigyz: tstress C14, C15, C17)
TRANSPOSED_THERMO = tuple(f"v_dp3d_love_sig_{c}" for c in PARTICLE_VIRIAL_VECTOR)


# tests only: the MPI rank named here fails (OSError) after the first chunk, as a rank whose
# output folder vanished would (tests/test_mpi.py: no rank may hang on the others)
FAULT_RANK_ENV = "DP3D_LMP_FAULT_RANK"


class RunFailed(Exception):
    """A run that blew up: NaN, lost atoms or LAMMPS error. The message is the diagnosis."""


# thermo keyword -> dp3D's quantity (the others: v_dp3d_NAME -> NAME)
_THERMO_NAMES = {"step": "timestep", "time": "time", "dt": "dt", "c_dp3d_ke": "kin_energy",
                 "c_dp3d_kinetic": "kin_energy_dp3d", "c_dp3d_erot": "rot_energy",
                 "c_dp3d_force_error": "ferror",
                 "atoms": "atoms", "v_dp3d_z": "z_mean",
                 **{ref("c_dp3d_state", STATE_VECTOR, n): name for n, name in (
                     ("contacts", "n_contacts"), ("mean_a", "mean_a"),
                     ("plastic_loading", "plastic"), ("plastic_unloading", "plast_unl"),
                     ("ksnap", "ksnap"), *((s, s) for s in CONTACT_SUMS),
                     ("bonds", "bonds"), ("broken_bonds", "broken_bonds"),
                     ("small_sinter", "small_sinter"), ("sinter_equil", "sinter_equil"))}}


def ascii_path(folder: Path) -> Path:
    """folder itself when its path is ASCII; else a link to it, named in ASCII in the
    temporary folder (the same name on every rank), for the paths LAMMPS's input commands
    read (include, log, dumps): LAMMPS fails on the other characters of a path."""
    if str(folder).isascii():
        return folder
    import hashlib
    import tempfile

    digest = hashlib.sha1(str(folder.resolve()).encode()).hexdigest()[:16]
    link = Path(tempfile.gettempdir()) / f"dp3d-lmp-{digest}"
    if not str(link).isascii():
        raise OSError(f"the run folder {folder} has non-ASCII characters, which LAMMPS "
                      "cannot read, and the temporary folder too: set TMPDIR to an ASCII path")
    try:
        link.symlink_to(folder.resolve(), target_is_directory=True)
    except FileExistsError:
        if link.resolve() != folder.resolve():
            link.unlink()
            link.symlink_to(folder.resolve(), target_is_directory=True)
    return link


def _light_variables(tr: Translation) -> dict[str, str]:
    """Record keys the driver reads after every chunk, and the equal-style variables that
    give them: what the schedules, the progress line and the health checks need. Reading
    these few is much cheaper than the whole record, which is read only when a row is
    written."""
    keys = {"timestep", "time", "density", "pressure", "atoms"}
    for name in ("writing output files", "writing coordinate files",
                 "writing contact history files"):
        what = tr.case.schedule(name)[0]
        if what in QUANTITY:
            keys.add(QUANTITY[what])
    keys.update(RECORD_KEY[c.name] for c in tr.case.termination if c.name in RECORD_KEY)
    return {k: f"dp3d_{k}" for k in sorted(keys)}




# the 'object' file (guide 4.5): per object, the vector of its fix dp3d/object; a sphere's
# centre and a cylinder's axis point too (elements 9-11), where the _coord files put them
# the object file's name of each element of fix dp3d/object's vector (plugin_columns.py)
OBJECT_VALUES = {"fx": "fx", "fy": "fy", "fz": "fz", "r": "r", "sig": "stress",
                 "contacts": "contacts"}
OBJECT_PLACE = {"cx": "centre_x", "cy": "centre_y", "cz": "centre_z"}
# the tallies of the objects' contacts that cstatus, zave and the log add to the pairs' (their
# statuses, the sums of contact_tally.h)
OBJECT_TALLIES = {"plastic": "plastic_loading", "plast_unl": "plastic_unloading",
                   "sum_a": "sum_a", **{s: s for s in CONTACT_SUMS}}


def object_thermo(tr: Translation) -> dict[str, str]:
    """Thermo keywords of the objects' fixes -> their 'object' file columns."""
    out = {}
    for o in tr.meta.get("objects", []):
        for name, element in OBJECT_VALUES.items():
            out[ref(f"f_{o['fix']}", OBJECT_VECTOR, element)] = f"{name}_{o['number']}"
        if o.get("kind", "plane") != "plane":
            for name, element in OBJECT_PLACE.items():
                out[ref(f"f_{o['fix']}", OBJECT_VECTOR, element)] = f"{name}_{o['number']}"
    return out


def object_tally_thermo(tr: Translation) -> dict[str, str]:
    """Thermo keywords of the tallies of the objects' contacts -> their record names
    (plastic_N, plast_unl_N, sliding_N, ...), which cstatus, zave and the log add to the
    particle pairs' as dp3D does."""
    return {ref(f"f_{o['fix']}", OBJECT_VECTOR, element): f"{name}_{o['number']}"
            for o in tr.meta.get("objects", []) for name, element in OBJECT_TALLIES.items()}


def record_variables(keywords: tuple[str, ...], extra_names: dict[str, str] | None = None
                     ) -> tuple[dict[str, str], list[str]]:
    """dp3D's quantity (timestep, density, sig_xx, ...) -> the equal-style variable that
    gives it, for each thermo keyword of a full record; and the commands that define the
    variables of the keywords that are not variables already (step, c_..., f_...), named
    dp3d_QUANTITY as the light variables of _light_variables read them."""
    names = {**_THERMO_NAMES, **(extra_names or {})}
    out: dict[str, str] = {}
    commands: list[str] = []
    for key in keywords:
        name = names.get(key, key.removeprefix("v_dp3d_"))
        if key.startswith("v_"):
            out[name] = key[2:]
        else:
            out[name] = f"dp3d_{name}"
            commands.append(equal(f"dp3d_{name}", key))
    return out, commands


def packing_constants(tr: Translation) -> dp3d_tables.PackingConstants:
    """What the dp3D rows need besides the record."""
    return dp3d_tables.PackingConstants(_material_one(tr), tr.meta.get("large_dens", False),
                                        _viscoplastic(tr), _sintering(tr))


def _heated(tr: Translation) -> bool:
    """The case follows temperature stages: the sintering mode, or bonds that expand (its
    temperature is tstress's C29 and its particles' in the _coord files)."""
    return _sintering(tr) or bool(tr.meta.get("temperature"))


def _sintering(tr: Translation) -> bool:
    """The case runs in the sintering mode (its statuses are dp3D's sinter, small_sinter and
    sinter_equil; it writes no _histc, as dp3D 3.6)."""
    return tr.meta.get("mode") == "sintering"


def _viscoplastic(tr: Translation) -> bool:
    """The case runs in the viscoplasticity mode (its statuses are dp3D's viscoplast)."""
    return tr.meta.get("mode") == "viscoplasticity"


def _material_one(tr: Translation) -> bool:
    """Every particle is of material 1: zave's z_ij come from the record."""
    return {p.material for p in tr.coord.particles} == {1}


def _record(lmp, variables: dict[str, str]) -> dict[str, float]:
    """The record of these variables at the end of a chunk (the computes are current
    there: LAMMPS evaluates its thermo output, however short, at the last step of every
    run). A quantity LAMMPS cannot evaluate any more (a NaN made it non-numeric) is a
    blow-up: RunFailed, the caller adds the step and the advice."""
    out = {}
    for k, v in variables.items():
        try:
            out[k] = float(lmp.extract_variable(v))
        except Exception as exc:     # LAMMPS: "Non-numeric variable value in variable formula"
            raise BlowUp(f"{k} could not be evaluated ({str(exc).strip()})") from None
    return out


class BlowUp(Exception):
    """A record quantity became non-numeric: the run blew up numerically."""


def run_translation(tr: Translation, lammps_dir: Path, out_dir: Path, comm=None,
                    progress=print) -> dict[str, float]:
    """Run the case written in lammps_dir; dp3D files go to out_dir (rank 0 only)."""
    from mpi4py import MPI  # noqa: F401  (MPI before lammps: design card)

    import lammps

    world = comm if comm is not None else MPI.COMM_WORLD
    rank = world.Get_rank()
    seen = ascii_path(lammps_dir)     # LAMMPS's input lines take ASCII paths only
    lmp = lammps.lammps(comm=world, cmdargs=["-log", str(seen / "log.lammps"),
                                             "-screen", "none", "-var", "dp3d_dir", str(seen)])
    files: dict[str, object] = {}
    log: LogFile | None = None
    extra_columns = tr.meta.get("tstress_extra_columns", [])   # eq. (64), rate_factor
    objects = object_thermo(tr)
    started = time.monotonic()
    try:
        if rank == 0:
            out_dir.mkdir(parents=True, exist_ok=True)
            log = LogFile(out_dir / "log")
            log.header(f"dp3d-lmp run of {tr.meta['case_dir']}")
            log.line(f"mode: {tr.case.mode}")
            log.line(f"coordinate file: {tr.meta['coordinate_file']} "
                     f"(length unit {tr.length_unit})")
            log.line(f"particles: {tr.coord.n_particles}   MPI ranks: {world.Get_size()}")
            for note in tr.notes:
                log.line(note)
            if "dp3d_units" in tr.meta:      # which its ups(1) and ups(2) are written in
                log.line(log_units_block(tr.meta["dp3d_units"]))
            log.line(f"LAMMPS input: {lammps_dir / 'in.dp3d'}")
            log.line("translated into (case.lmp):")
            for cmd in tr.case_lmp.splitlines():
                if cmd.startswith(("pair_", "fix ", "timestep", "boundary")):
                    log.line(f"  {cmd}")
            log.line("")
            # dp3D 3.6's columns first (dp3d_tables.py), then ours
            k = packing_constants(tr)
            t = dp3d_tables
            files["tstress"] = ColumnFile(
                out_dir / "tstress", TSTRESS_COLUMNS + tuple(extra_columns),
                t.named_lead(t.TSTRESS, lambda r: t.tstress_values(r, k)))
            files["zave"] = ColumnFile(out_dir / "zave", ZAVE_COLUMNS,
                                       t.named_lead(t.ZAVE, lambda r: t.zave_values(r, k)))
            files["cstatus"] = ColumnFile(
                out_dir / "cstatus", CSTATUS_COLUMNS,
                t.named_lead(t.CSTATUS, lambda r: t.cstatus_values(r, k)))
            if tr.meta.get("bonds"):
                files["rupt"] = ColumnFile(out_dir / "rupt", (), (
                    dp3d_tables.dp3d_header(dp3d_tables.RUPT),
                    lambda r: dp3d_tables.dp3d_row(dp3d_tables.RUPT, dp3d_tables.rupt_values(r))))
                files["fract_bonds"] = ColumnFile(out_dir / "fract_bonds", (), (
                    dp3d_tables.dp3d_header(dp3d_tables.FRACT_BONDS), lambda r: ""))
            if objects:
                listed = tr.meta["objects"]
                names = dp3d_tables.object_columns(listed)
                files["object"] = ColumnFile(
                    out_dir / "object", ("timestep", "time", "density", *objects.values()),
                    dp3d_lead=(dp3d_tables.object_header(names), lambda r: dp3d_tables.object_row(
                        names, dp3d_tables.object_values(r, listed))))
            warnings = [n for n in tr.notes if n.startswith("WARNING")] + list(tr.case.warnings)
            if warnings:
                (out_dir / "warnings").write_text("\n".join(warnings) + "\n")
        try:
            lmp.command(f"include {seen / 'case.lmp'}")
            # the record is read from variables; the thermo line only marks the chunk ends
            # (one column, so that LAMMPS does not evaluate the whole record twice a chunk)
            tallies = object_tally_thermo(tr)
            full, defs = record_variables(
                THERMO + (LOVE_THERMO if tr.meta.get("love_stress") else ())
                + (BOND_STRESS_THERMO if tr.meta.get("bonds") else ())
                + (SINTER_THERMO if _sintering(tr) else ("v_dp3d_temperature_c",)
                   if _heated(tr) else ())
                + (TRANSPOSED_THERMO if tr.meta.get("transposed_stress") else ())
                + tuple(f"v_dp3d_{c}" for c in extra_columns) + tuple(objects)
                + tuple(tallies), {**objects, **tallies})
            for cmd in defs:
                lmp.command(cmd)
            lmp.command("thermo_style custom step")
            lmp.command("thermo_modify norm no")
            chunk = int(tr.meta["run_chunk"])
            lmp.command(f"thermo {chunk}")
            tracked = any(p.tagged or p.spied for p in tr.coord.particles)
            # the contacts' _histc: on its schedule, and at a clean stop (runtime control)
            lmp.command(compute("dp3d_contacts", "dp3d/contacts"))
            if tr.meta.get("bonds"):     # the bonds broken between outputs (fract_bonds)
                lmp.command(compute("dp3d_bond_breaks", "dp3d/bond_breaks"))
            lmp.command("run 0")
        except Exception as exc:  # LAMMPS reports a bad generated input this way
            raise RunFailed(f"LAMMPS refused the generated input: {exc}") from None

        out_sched = Schedule(*tr.case.schedule("writing output files"))
        coord_sched = Schedule(*tr.case.schedule("writing coordinate files"))
        histc_sched = Schedule(*tr.case.schedule("writing contact history files"))
        rec = _record(lmp, full)
        rec.update(_pair_z(lmp, tr, world))
        rec.update(_bond_record(lmp, tr, world))
        # rupt's bonds broken since the start, by mode, counted from fract_bonds's rows
        breaks = {"breaks_tension": 0, "breaks_shear": 0}
        rec.update(breaks)
        out_sched.first(rec)
        coord_sched.first(rec)
        histc_sched.first(rec)
        n_coord = -1      # dp3D 3.6 numbers them from _coord0000, the start's
        _write_rows(files, rec)
        if log:
            _log_output(log, tr, rec, started)
        if coord_sched.what != "none":     # 'end' too: dp3D writes the start's and the end's
            n_coord += 1
            _write_coord(lmp, tr, out_dir, n_coord, world, rec)
            if log:
                _log_coord(log, rec, n_coord)
        n_atoms = rec["atoms"]
        progress_line = Progress(tr.case.termination, rec)
        stall = StallWatch(tr.case.termination, rec)
        advice = time_step_advice(tr)      # for the diagnosis of a blow-up
        light = _light_variables(tr)
        control = RunControl(out_dir, world)     # signals and 'dp3d-lmp signal' requests
        stopped_by = ""
        recomputed = False      # the last step's forces computed again after the run
        progress_due = int(rec["timestep"]) + 100 * RUN_CHUNK    # a line every 10 000 steps
        while True:
            try:
                lmp.command(f"run {chunk} {CHUNK_KEYWORDS}")
            except Exception as exc:
                hint = ""
                if "Lost atoms" in str(exc):
                    hint = ("\ndiagnosis: particles moved further than the neighbour skin in "
                            "one step: the time step is too large for the contact stiffness "
                            f"({advice})")
                raise RunFailed(f"LAMMPS stopped after step {int(rec['timestep'])}: "
                                f"{str(exc).strip()}{hint}") from None
            if os.environ.get(FAULT_RANK_ENV) == str(rank):
                raise OSError(f"injected fault on MPI rank {rank} ({FAULT_RANK_ENV})")
            stop = lmp.extract_variable("dp3d_stop") != 0.0
            # fix dp3d/halt ended the chunk early, before its thermo line: its step is read
            # as it is where it had its contacts tallied (a recomputation would not give that
            # step's forces, docs/numerics.md), else after a 'run 0'; under large_dens always
            # after one, which redoes the tessellation at the end as dp3D does
            if stop:
                recomputed = bool(tr.meta.get("large_dens")) or \
                    lmp.extract_fix("dp3d_halt", 0, 0) != 1.0
                if recomputed:
                    lmp.command("run 0 post no")
            try:
                now = _record(lmp, light)
            except BlowUp as exc:
                step = lmp.get_thermo("step")
                raise RunFailed(f"{exc} at step {int(step)}: the run blew up numerically "
                                f"({advice})") from None
            _check_health(now, n_atoms, advice)
            stalled = None if stop else stall.check(now)
            if stalled:
                raise RunFailed(f"stopped at step {int(now['timestep'])}: {stalled}")
            out_due, coord_due, histc_due = (out_sched.due(now), coord_sched.due(now),
                                             histc_sched.due(now))
            asked = control.check(last=stop)
            if "clean_stop" in asked and not stop:   # a _coord, its _histc, the rows; stop
                stopped_by = control.caught or "a clean_stop request"
                stop = True
                out_due = coord_due = histc_due = True
            out_due = out_due or "write_log" in asked
            if "write_coord" in asked:
                coord_due = histc_due = True
            if out_due or coord_due or histc_due or stop:
                rec = _record(lmp, full)
            else:
                rec = now
            if out_due or stop:
                rec.update(_pair_z(lmp, tr, world))
                rec.update(_bond_record(lmp, tr, world))
                _write_bond_breaks(lmp, tr, world, files, rec, n_coord, breaks)
                rec.update(breaks)
                _write_rows(files, rec)
                if tracked:
                    write_tags_and_spies(lmp, tr, out_dir, world, rec, files)
                if log:
                    _log_output(log, tr, rec, started)
            if coord_due or (stop and coord_sched.what != "none"):
                n_coord += 1
                _write_coord(lmp, tr, out_dir, n_coord, world, rec)
                if log:
                    _log_coord(log, rec, n_coord)
                if stop and tr.meta.get("large_dens"):
                    name = _write_voronoi_dens(lmp, out_dir, n_coord, world)
                    if log:
                        log.line(f"  wrote {name}")
            # dp3D writes no _histc in the sintering mode (guide 5.10)
            if (histc_due or (stop and histc_sched.what != "none")) and not _sintering(tr):
                name = write_histc(lmp, tr, out_dir, n_coord, world, rec)
                if log and name:
                    log.line(f"  wrote {name}")
            if stop:
                break
            if rank == 0 and int(rec["timestep"]) >= progress_due:
                progress(progress_line.line(rec))
                progress_due += 100 * RUN_CHUNK
        control.restore()
        if log:
            log.line("")
            how = f"stopped by {stopped_by}" if stopped_by else "terminated"
            log.line(f"simulation {how} at step {int(rec['timestep'])}, time "
                     f"{rec['time']:.6e} s: density {rec['density']:.5f}, "
                     f"pressure {rec['pressure']:.5e} Pa")
            if not stopped_by:
                log.line("its last rows: " + (
                    "the step's forces computed again after the run (docs/numerics.md)"
                    if recomputed else "the step as the run computed it"))
            if tr.meta.get("large_dens"):     # as dp3D counts its calls to voro++
                calls = lmp.extract_fix("dp3d_local_density", 0, 1, 3)
                log.line(f"Number of calls to get_density_voronoi: {int(calls)}")
        rec["stopped_by"] = stopped_by      # type: ignore[assignment]
        return rec
    except RunFailed as exc:
        if log:
            log.line(f"RUN FAILED: {exc}")
        raise
    finally:
        for fh in files.values():
            fh.close()  # type: ignore[attr-defined]
        if log:
            log.close()
        lmp.close()


def time_step_advice(tr: Translation) -> str:
    """What sets the time step of this case, for a blow-up's diagnosis: fixed_dt when the
    input imposes it, else safe_dt and the mass upscaling."""
    fixed = tr.case.value("numerical parameters", "fixed_dt")
    if fixed is not None:
        return (f"check fixed_dt={fixed:g} s in '# numerical parameters:', which imposes the "
                "time step here (safe_dt does not act)")
    if tr.numerics.adaptive:
        return ("check safe_dt and upscale(1) in '# numerical parameters:', or run with "
                "--time-step rayleigh (a fixed step; docs/numerics.md)")
    return "check safe_dt and upscale(1) in '# numerical parameters:'"


def _check_health(rec: dict[str, float], n_atoms: float, advice: str) -> None:
    if rec["atoms"] != n_atoms:
        raise RunFailed(f"atoms were lost at step {int(rec['timestep'])}: {int(rec['atoms'])} "
                        f"of {int(n_atoms)} left; the time step is too large or the packing "
                        f"exploded ({advice})")
    for k in ("pressure", "kin_energy", "density"):
        if k in rec and not math.isfinite(rec[k]):
            raise RunFailed(f"{k} became {rec[k]} at step {int(rec['timestep'])}: the run "
                            f"blew up numerically ({advice})")


def _write_rows(files: dict, rec: dict[str, float]) -> None:
    if "tstress" in files:
        files["tstress"].row(rec)
        files["zave"].row(rec)
        # contact statuses (guide 5.8): plastic, plast_unl, and the rest hertzian
        hertzian = rec["n_contacts"] - rec["plastic"] - rec["plast_unl"]
        files["cstatus"].row({**rec, "hertzian": hertzian})
    if "object" in files:
        files["object"].row(rec)
    if "rupt" in files:
        files["rupt"].row(rec)


# the columns of compute dp3d/contacts and of fix dp3d/object's rows (plugin_columns.py)
CONTACT_COLUMNS = len(CONTACT_NAMES)
OBJECT_CONTACT_COLUMNS = len(OBJECT_CONTACT_NAMES)
C = index(CONTACT_NAMES)
O = index(OBJECT_CONTACT_NAMES)  # noqa: E741


def gather_rows(lmp, world, fix_id: str, ncols: int, compute: bool = False):
    """The local array of fix fix_id (or of compute fix_id) from every rank, sorted, on
    rank 0; else None."""
    import numpy as np
    from lammps import LMP_STYLE_LOCAL, LMP_TYPE_ARRAY

    extract = lmp.numpy.extract_compute if compute else lmp.numpy.extract_fix
    rows = extract(fix_id, LMP_STYLE_LOCAL, LMP_TYPE_ARRAY)   # its rows only
    mine = np.zeros((0, ncols)) if rows is None else np.array(rows, dtype=float)
    mine = mine.reshape(-1, ncols)
    parts = world.gather(mine, root=0)
    if world.Get_rank() != 0:
        return None
    allrows = np.concatenate(parts)
    return allrows[np.lexsort(allrows.T[::-1])] if len(allrows) else allrows


def _pair_z(lmp, tr: Translation, world) -> dict[str, float]:
    """zave's z11 z12 z21 z22 (dp3d_lmp/pair_coordination.py); with material 1 alone they
    come from the record (dp3d_tables.zave_values), without gathering. Collective: every rank
    calls it."""
    if _material_one(tr):
        return {}
    materials = [p.material for p in tr.coord.particles]
    contacts = gather_contacts(lmp, world)
    objects = [gather_rows(lmp, world, o["fix"], OBJECT_CONTACT_COLUMNS)
               for o in tr.meta.get("objects", [])]
    if contacts is None:                   # not rank 0: it writes no rows
        return {}
    return pair_coordinations(materials, contacts, [r for rows in objects for r in rows])


def _bond_record(lmp, tr: Translation, world) -> dict[str, float]:
    """rupt's clusters with stiffness bonds: their number (a particle without bonds is one),
    the two largest, from the bonds that hold (bond_clusters). Collective."""
    if not tr.meta.get("bonds"):
        return {}
    contacts = gather_contacts(lmp, world)
    if contacts is None:
        return {}
    cluster = bond_clusters(contacts, C, tr.coord.n_particles)
    sizes: dict[int, int] = {}
    for c in cluster:
        if c:
            sizes[c] = sizes.get(c, 0) + 1
    loose = cluster.count(0)
    ordered = sorted(sizes.values(), reverse=True) + [1] * loose
    return {"clusters": len(sizes) + loose, "cluster_max1": ordered[0] if ordered else 0,
            "cluster_max2": ordered[1] if len(ordered) > 1 else 0}


def _intact_bonds(lmp, tr: Translation, world) -> list[tuple[int, int]]:
    """The stiffness bonds that hold now, particle pairs and with objects, sorted as cdp3D
    writes them (on rank 0; [] elsewhere). Collective."""
    contacts = gather_contacts(lmp, world)
    objects = [(o["number"], gather_rows(lmp, world, o["fix"], OBJECT_CONTACT_COLUMNS))
               for o in tr.meta.get("objects", [])]
    if contacts is None:
        return []
    held = [(int(c[0]), int(c[1])) for c in contacts if int(c[C["flag"]]) == 1]
    held += [(int(r[O["tag"]]), number) for number, rows in objects for r in rows
             if int(r[O["flag"]]) == 1]
    return sorted(held)


def _write_bond_breaks(lmp, tr: Translation, world, files: dict, rec: dict[str, float],
                       n_coord: int, breaks: dict[str, int]) -> None:
    """dp3D's fract_bonds rows of the bonds broken since the last output (compute
    dp3d/bond_breaks, gathered on rank 0), counted into breaks by mode. Collective."""
    if not tr.meta.get("bonds"):
        return
    found = gather_rows(lmp, world, "dp3d_bond_breaks", len(BOND_BREAK_COLUMNS), compute=True)
    if found is None or "fract_bonds" not in files:
        return
    for mode in found[:, BOND_BREAK_COLUMNS.index("mode")].astype(int).tolist():
        breaks["breaks_tension" if mode == 1 else "breaks_shear"] += 1
    strengths = {tuple(int(m) for m in k.split(",")): v
                 for k, v in tr.meta["bond_strengths"].items()}
    # the particles' materials, then the objects' (a bond with one has j its number)
    mats = [p.material for p in tr.coord.particles] + [o.material for o in tr.coord.objects]
    radii = [p.radius for p in tr.coord.particles]
    mean_radius = sum(radii) / len(radii)
    fh = files["fract_bonds"].fh
    for row in sorted(found.tolist()):
        fh.write(dp3d_tables.fract_bonds_row(rec, row, mats, radii, mean_radius, strengths,
                                             f"_coord{max(n_coord, 0):04d}") + "\n")
    fh.flush()


def gather_contacts(lmp, world, touching=None):
    """Every contact of every rank (compute dp3d/contacts), sorted, on rank 0; else None.
    With touching (particle ids), only the contacts of those particles."""
    import numpy as np
    from lammps import LMP_STYLE_LOCAL, LMP_TYPE_ARRAY

    rows = lmp.numpy.extract_compute("dp3d_contacts", LMP_STYLE_LOCAL, LMP_TYPE_ARRAY)
    n = CONTACT_COLUMNS
    mine = np.zeros((0, n)) if rows is None else np.asarray(rows, dtype=float).reshape(-1, n)
    if touching is not None:
        mine = mine[np.isin(mine[:, 0], touching) | np.isin(mine[:, 1], touching)]
    mine = np.array(mine)       # a copy: LAMMPS's own array changes with the next step
    parts = world.gather(mine, root=0)
    if world.Get_rank() != 0:
        return None
    contacts = np.concatenate(parts)
    return contacts[np.lexsort((contacts[:, 1], contacts[:, 0]))]


TAG_COLUMNS = ("timestep", "time", "density", "indentation", "contact_radius", "force_n",
               "force_t", "status")
SPY_COLUMNS = ("timestep", "time", "x", "y", "z", "vx", "vy", "vz", "fx", "fy", "fz",
               "coordination")


def write_tags_and_spies(lmp, tr: Translation, out_dir: Path, world, rec: dict[str, float],
                         files: dict) -> None:
    """Rows of the _tagNNNNNNN_MMMMMMM (contacts between tagged particles) and _spyNNNNNNN
    (spied particles) files, guide 5.12-5.13. Collective: every rank calls it."""
    import numpy as np

    tagged = {k + 1 for k, p in enumerate(tr.coord.particles) if p.tagged}
    spied = [k + 1 for k, p in enumerate(tr.coord.particles) if p.spied]
    # the contacts of the tagged and spied particles: all that their rows and their
    # coordinations need
    contacts = gather_contacts(lmp, world, np.array(sorted(tagged.union(spied)), dtype=float))
    # contacts of tagged particles with objects (all objects are tagged, guide 4.3)
    with_objects = [(o["number"], gather_rows(lmp, world, o["fix"], OBJECT_CONTACT_COLUMNS))
                    for o in tr.meta.get("objects", [])] if tagged else []
    # the particles as they are now, by id (dp3d_lmp/gathered.py)
    with_virial = bool(tr.meta.get("particle_stress")) and "density" in rec
    now = gather_particles(lmp, world, ("x", "v", "f", "rmass", "radius", *(
        ("c_dp3d_pvirial",) if with_virial else ())) if spied else ("radius",))
    if contacts is None:
        return
    s = tr.meta["length_scale_to_m"]

    def radius(pid: int) -> float:
        return float(now["radius"][now.row(pid)])
    # the tangential history is Mindlin's displacement for these laws (else a force)
    displacement = tr.case.choice("friction model") in DISPLACEMENT_HISTORY
    if tagged:
        z = np.bincount(contacts[:, :2].astype(int).ravel(),
                        minlength=int(now.ids.max(initial=0)) + 1)

    def tag_file(name: str) -> ColumnFile:
        # dp3D 3.6's name (seven digits) and columns, then ours (dp3d_tables.TAG)
        if name not in files:
            files[name] = ColumnFile(
                out_dir / name, TAG_COLUMNS, encoding="latin-1",
                dp3d_lead=(dp3d_tables.dp3d_header(dp3d_tables.TAG),
                           lambda r: dp3d_tables.tag_row(r, r["tagged"])))
        return files[name]

    tagged_ids = np.array(sorted(tagged), dtype=float)
    between_tagged = np.isin(contacts[:, 0], tagged_ids) & np.isin(contacts[:, 1], tagged_ids)
    for c in contacts[between_tagged]:
        i, j = int(c[0]), int(c[1])
        ri, rj = radius(i), radius(j)
        contact = dp3d_tables.TaggedContact(
            int(c[C["status"]]), c[C["delta"]], c[C["delta_max"]], c[C["a"]], c[C["n"]],
            c[C["t"]],
            float(np.linalg.norm(c[C["h_x"]:C["h_z"] + 1])) if displacement else 0.0,
            ri * rj / (ri + rj), int(z[i]), int(z[j]),
            _viscoplastic(tr))
        tag_file(f"_tag{i:07d}_{j:07d}").row(
            {**rec, "indentation": c[C["delta"]] / s, "contact_radius": c[C["a"]] / s,
             "force_n": c[C["n"]], "force_t": c[C["t"]], "status": c[C["status"]],
             "tagged": contact})
    for number, rows in with_objects:
        for c in rows[np.isin(rows[:, 0], tagged_ids)] if rows is not None else ():
            i = int(c[0])
            contact = dp3d_tables.TaggedContact(
                int(c[O["status"]]), c[O["delta"]], c[O["delta_max"]], c[O["a"]], c[O["n"]],
                c[O["t"]],
                float(np.linalg.norm(c[O["h_x"]:O["h_z"] + 1])) if displacement else 0.0,
                c[O["rstar"]], int(z[i]), int(len(rows)))
            tag_file(f"_tag{i:07d}_{number:07d}").row(
                {**rec, "indentation": c[O["delta"]] / s, "contact_radius": c[O["a"]] / s,
                 "force_n": c[O["n"]], "force_t": c[O["t"]], "status": c[O["status"]],
                 "tagged": contact})
    present = set(now.ids.tolist()) if spied else set()
    for pid in spied:
        name = f"_spy{pid:07d}"               # dp3D 3.6's name, then its columns and ours
        if name not in files:
            files[name] = ColumnFile(out_dir / name, SPY_COLUMNS, encoding="latin-1",
                                     dp3d_lead=(" ".join(dp3d_tables.SPY),
                                                lambda r: dp3d_tables.spy_row(r, r["spied"])))
        if pid not in present:
            continue                          # it has left the run
        k = now.row(pid)
        x, v, f = (tuple(float(c) for c in now[q][k]) for q in ("x", "v", "f"))
        mine = (contacts[:, 0] == pid) | (contacts[:, 1] == pid)
        z = int(mine.sum())
        stress = (0.0, 0.0, 0.0)
        if with_virial:       # as the _coord row's (dp3D's _spy and _coord agree: measured)
            sig = particle_stresses(now["c_dp3d_pvirial"].reshape(len(now.ids), -1)[k:k + 1],
                                    now["radius"][k:k + 1], rec["density"])[0]
            stress = tuple(float(sig[PARTICLE_VIRIAL_COLUMNS.index(c)])
                           for c in ("xx", "yy", "zz"))
        spied_particle = dp3d_tables.SpiedParticle(
            x, v, f, float(now["rmass"][k]), float(now["radius"][k]),
            float(contacts[mine, 4].max()) if z else 0.0, z, stress)
        files[name].row({**rec, "x": x[0] / s, "y": x[1] / s, "z": x[2] / s,
                         "vx": v[0] / s, "vy": v[1] / s, "vz": v[2] / s,
                         "fx": f[0], "fy": f[1], "fz": f[2], "coordination": z,
                         "spied": spied_particle})


def _log_output(log: LogFile, tr: Translation, rec: dict[str, float], started: float) -> None:
    """dp3D's block of the log at an output (docs/outputs.md)."""
    with_objects = dp3d_tables.object_contacts(rec)
    packing = tr.meta.get("inertia_packing", (0.0, 0.0))
    factors = tr.meta.get("log_ups_factors", (1.0, 1.0))
    log.line(log_block(rec, time.monotonic() - started, with_objects, tuple(packing),
                       tuple(factors)))


def _log_coord(log: LogFile, rec: dict[str, float], number: int) -> None:
    """dp3D's notice of a coordinate file, and ours with its step."""
    log.line(log_coord_notice(rec["density"], f"_coord{number:04d}"))
    log.line(f"  wrote _coord{number:04d} at step {int(rec['timestep'])}")


def write_histc(lmp, tr: Translation, out_dir: Path, n_coord: int, world,
                rec: dict[str, float]) -> str | None:
    """Gather the contacts of every rank and write _NNNN_histc on rank 0 (guide 5.10), in
    dp3D 3.6's layout with our columns after (docs/outputs.md), so that dp3D and dp3d-lmp
    both restart from it (guide 2.5). NNNN is the number of the last _coord file."""
    import numpy as np

    contacts = gather_contacts(lmp, world)
    objects = [(o["number"], gather_rows(lmp, world, o["fix"], OBJECT_CONTACT_COLUMNS))
               for o in tr.meta.get("objects", [])]
    now = gather_particles(lmp, world, ("x", "radius"))
    if contacts is None:
        return None
    boxlo, boxhi, *_ = lmp.extract_box()
    s = tr.meta["length_scale_to_m"]
    friction = tr.case.choice("friction model")
    h_unit = s if friction in DISPLACEMENT_HISTORY else 1.0
    large_dens = tr.meta.get("large_dens", False)
    words = (LARGE_DENS_STATUSES if large_dens else VISCOPLASTIC_STATUSES
             if _viscoplastic(tr) else CONTACT_STATUSES)
    mats = [p.material for p in tr.coord.particles]
    rows = []
    bonds = tr.meta.get("bonds", False)
    if bonds:
        words = BOND_STATUSES
        strengths = {tuple(int(m) for m in k.split(",")): tuple(v)
                     for k, v in tr.meta["bond_strengths"].items()}
        cluster = bond_clusters(contacts, C, len(mats))

    def tangential(h: tuple[float, float, float], magnitude: float) -> tuple[float, ...]:
        norm = math.sqrt(sum(c * c for c in h))      # T on i opposes its slip (eq. 4)
        return tuple(-magnitude * c / norm for c in h) if norm > 0.0 else (0.0, 0.0, 0.0)

    # each contact's unit normal from i to j, across periodic axes to the nearest image
    centres = now["x"].reshape(-1, 3)
    ij = now.rows(contacts[:, :2].astype(int)).reshape(-1, 2)
    rad = now["radius"]
    d = nearest_image(centres[ij[:, 1]] - centres[ij[:, 0]],
                      [hi - lo for lo, hi in zip(boxlo, boxhi, strict=True)], tr.case.periodic)
    normals = d / np.maximum(np.linalg.norm(d, axis=1), 1e-300)[:, None]
    for c, normal, (ri_row, rj_row) in zip(contacts, normals, ij, strict=True):
        i, j = int(c[0]), int(c[1])
        ri, rj = rad[ri_row], rad[rj_row]
        h = tuple(c[C[k]] / h_unit + 0.0 for k in ("h_x", "h_y", "h_z"))
        flag = int(c[C["flag"]])
        pair = tuple(sorted((mats[i - 1], mats[j - 1])))
        rows.append(WrittenContact(
            ContactHistory(i, j, h, c[C["delta_max"]] / s, flag,
                           c[C["delta"]] / s, c[C["a"]] / s, c[C["n1"]] if large_dens else None,
                           c[C["delta_0"]] / s if bonds else None,
                           tuple(float(c[C[k]]) for k in ("theta_n", "theta_tx", "theta_ty",
                                                          "theta_tz")) if bonds else None),
            c[C["n"]], tangential(h, c[C["t"]]), tuple(float(v) for v in normal),
            (mats[i - 1], mats[j - 1]), ri * rj / (ri + rj) / s,
            words[flag] if bonds else words[int(c[C["status"]])],
            strengths.get(pair, (0.0, 0.0)) if bonds and flag else (0.0, 0.0),
            cluster[i - 1] if bonds and flag == 1 else 0))
    n_part = len(mats)
    for number, found in objects:       # contacts with objects: j is the object's number
        for c in found:
            i = int(c[0])
            h = tuple(c[O[k]] / h_unit + 0.0 for k in ("h_x", "h_y", "h_z"))
            rows.append(WrittenContact(
                ContactHistory(i, number, h, c[O["delta_max"]] / s, int(c[O["flag"]]),
                               c[O["delta"]] / s, c[O["a"]] / s,
                               c[O["n1"]] if large_dens else None,
                               0.0 if bonds else None, (0.0,) * 4 if bonds else None),
                c[O["n"]], tangential(h, c[O["t"]]),
                tuple(float(c[O[k]]) for k in ("normal_x", "normal_y", "normal_z")),
                (mats[i - 1], tr.coord.objects[number - n_part - 1].material),
                c[O["rstar"]] / s, words[int(c[O["status"]])]))
    name = f"_{max(n_coord, 0):04d}_histc"     # the last _coord's number
    unit = tr.length_unit
    (out_dir / name).write_text(dp3d_histc_text(rows, unit, large_dens), encoding="latin-1")
    n_obj = len(rows) - len(contacts)
    with_objects = f" and {n_obj} with objects" if objects else ""
    return (f"{name} ({len(contacts)} contacts{with_objects}, friction model {friction}, "
            f"lengths in {unit}, dp3D 3.6's layout)")


def bond_clusters(contacts, columns: dict[str, int], n_particles: int) -> list[int]:
    """Each particle's cluster, the class of its bonds that hold (guide 2.9: bonded i-j and
    i-k put i, j, k in one cluster), numbered 1, 2, ... in the order of their lowest
    particle; 0 for a particle without bonds (dp3D 3.6's C16_clust of a chain in one
    cluster is 1; its numbering of several is not measured)."""
    parent = list(range(n_particles + 1))

    def root(k: int) -> int:
        while parent[k] != k:
            parent[k] = parent[parent[k]]
            k = parent[k]
        return k

    bonded = set()
    for c in contacts:
        if int(c[columns["flag"]]) == 1:
            i, j = int(c[0]), int(c[1])
            bonded.update((i, j))
            parent[root(max(i, j))] = root(min(i, j))
    number: dict[int, int] = {}
    out = []
    for k in range(1, n_particles + 1):
        if k not in bonded:
            out.append(0)
            continue
        out.append(number.setdefault(root(k), len(number) + 1))
    return out


def _input_temperatures(coord: CoordFile) -> list[str]:
    """Each particle's temperature as the input coordinate file gives it (0 degC without)."""
    if "Temp_degC" in coord.columns:
        k = coord.columns.index("Temp_degC") - 6
        return [p.extra[k] for p in coord.particles]
    return [format_e(0.0, 4)] * coord.n_particles


def _write_voronoi_dens(lmp, out_dir: Path, number: int, world) -> str:
    """_coordNNNN_voronoi_dens beside the run's last _coord, as dp3D 3.6 writes it: the
    local densities of the last tessellation (at termination the 'run 0' redoes it; a
    clean_stop keeps the last one), which a restart from that _coord reads as its initial
    ones (collective; rank 0 writes)."""
    name = f"_coord{number:04d}_voronoi_dens"
    now = gather_particles(lmp, world, ("d_dp3d_rho",))
    if now is not None:
        (out_dir / name).write_text(format_voronoi_dens(now["d_dp3d_rho"]))
    return name


def particle_stresses(virial, radii, density: float):
    """Each particle's stress, eq. (63) over its volume of eq. (61), V = (4/3) pi R^3 / rho
    (docs/outputs.md): its rows of compute dp3d/particle_virial over -V, dp3D's sign,
    tension positive (Pa)."""
    volume = 4.0 / 3.0 * math.pi * radii ** 3 / density
    return -virial / volume[:, None]


def _write_coord(lmp, tr: Translation, out_dir: Path, number: int, world,
                 rec: dict[str, float] | None = None) -> None:
    """Gather the particles (collective) and write _coordNNNN on rank 0: those in the run
    now, in id order, each with what the input file said of it (material, label, marks)."""
    import numpy as np

    with_virial = bool(tr.meta.get("particle_stress"))
    # large_dens: each particle's local density of the last tessellation (dp3D's 'density')
    local = ("d_dp3d_rho",) if tr.meta.get("large_dens") else ()
    bonds = _intact_bonds(lmp, tr, world) if tr.meta.get("bonds") else tr.coord.bonds
    now = gather_particles(lmp, world, ("x", "v", "radius", *local,
                                        *(("c_dp3d_pvirial",) if with_virial else ())))
    if now is None:      # not rank 0
        return
    boxlo, boxhi, *_ = lmp.extract_box()
    s = tr.meta["length_scale_to_m"]
    density = rec["density"] if rec and "density" in rec else None
    layout_36 = tr.length_unit == "mm"   # dp3D 3.6's layout; a run in metres keeps the old one
    ids = now.ids.tolist()
    n = len(ids)
    centres = now["x"].reshape(n, 3) / s
    rad = now["radius"]
    width = len(PARTICLE_VIRIAL_COLUMNS)
    sig = np.zeros((n, width))
    if with_virial and density:
        sig = particle_stresses(now["c_dp3d_pvirial"].reshape(n, width), rad, density)
    if layout_36:
        # dp3D 3.6's 25 columns (docs/outputs.md): Temp, velocity (mm/s), max_force_N and
        # deltats (not filled: zeros), the nine stress components (MPa; dp3D's sigxy is
        # sum F_x l_y, our yx column: xx yy zz yx zx xy zy xz yz of PARTICLE_VIRIAL_COLUMNS),
        # the local density (large_dens; else a zero) and eps (zeros)
        # the particles are at the stages' temperature (dp3D 3.6's _coord files)
        temperature = ([format_e((rec or {}).get("temperature_c", 0.0), 4)]
                       * tr.coord.n_particles if _heated(tr)
                       else _input_temperatures(tr.coord))
        zero = [format_e(0.0, 4)] * n

        def column(values: np.ndarray) -> list[str]:
            return [c.lstrip() for c in format_e_column(values, 4, 11)]
        velocities = now["v"].reshape(n, 3) / s
        order = ("xx", "yy", "zz", "yx", "zx", "xy", "zy", "xz", "yz")
        stresses = [column(sig[:, PARTICLE_VIRIAL_COLUMNS.index(c)] * 1e-6 + 0.0)
                    for c in order]
        extras = list(zip([temperature[pid - 1] for pid in ids],
                          *(column(velocities[:, c]) for c in range(3)), zero, zero,
                          *stresses, column(now["d_dp3d_rho"]) if local else zero,
                          zero, zero, zero, strict=True))
    elif with_virial and density:    # the older layout: six stress columns in Pa after R
        extras = [tuple(f"{t:.12e}" for t in row[:6]) for row in sig.tolist()]
    else:
        extras = [()] * n
    parts = []
    for pid, place, r, extra in zip(ids, centres.tolist(), (rad / s).tolist(), extras,
                                    strict=True):
        p = tr.coord.particles[pid - 1]       # the id is the particle's line in the input
        parts.append(Particle(p.material, p.label, *place, r, p.tagged, p.spied, p.marked,
                              extra))
    lo = [boxlo[k] / s for k in range(3)]
    hi = [boxhi[k] / s for k in range(3)]
    objects = []
    for k, o in enumerate(tr.coord.objects):      # the objects where they are now
        obj = tr.coord.n_particles + k + 1     # dp3D's number of the object
        r = rec.get(f"r_{obj}") if rec else None
        if r is None:
            objects.append(o)
            continue
        place = tuple(rec[f"{c}_{obj}"] / s for c in OBJECT_PLACE) \
            if f"cx_{obj}" in rec else None
        if o.kind == ObjectKind.SPHERE and place:
            objects.append(dataclasses.replace(o, params=(*place, r / s)))
        elif o.kind == ObjectKind.CYLINDER and place:
            objects.append(dataclasses.replace(o, params=(*o.params[:3], r / s),
                                               axis_point=place))
        else:
            objects.append(dataclasses.replace(o, params=(*o.params[:3], r / s)))
        if o.kind != ObjectKind.PLANE:
            continue
        axis = next(a for a in range(3) if abs(o.params[a]) > 0.5)
        if o.params[axis] > 0:            # the box of a walled axis is its planes
            hi[axis] = r / s
        else:
            lo[axis] = -r / s
    # the bonds: with 'bonds', those that hold now, as dp3D 3.6 lists them (its _coord after
    # a break lists the others only; the _histc keeps the broken ones); else the input
    # coordinate file's, carried as they are
    c = CoordFile(box=(*lo, *hi), particles=tuple(parts),
                  objects=tuple(objects),     # the 3.6 layout writes Temp 0 where none is given
                  bonds=tuple(bonds), bond_type=tr.coord.bond_type,
                  column_header=DP3D_COORD_HEADER if layout_36 else None)
    (out_dir / f"_coord{number:04d}").write_text(format_coord(c))
