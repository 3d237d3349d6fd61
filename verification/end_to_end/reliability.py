#!/usr/bin/env python3
"""End-to-end reliability checks of the sphst program (issue: reliability), one per subcommand:

  restart       a run restarted from its checkpoint at step k is bitwise the uninterrupted run
  interrupt     SIGINT/SIGTERM mid-run: final checkpoint and particle file, valid particles.pvd,
                status "interrupted"; the restart from it ends bitwise where the uninterrupted run does
  determinism   two runs of one scene: bitwise identical particle files, diagnostics and summary
                (other than its timings)
  failing-output  a file-size limit (RLIMIT_FSIZE) that a write exceeds: a clear error naming the
                file, status "failed", no truncated or temporary file left behind (a full disk,
                /dev/full, is tested on the writers themselves in test_output.cpp)
  refused       output folders and checkpoints that must be refused, each leaving the folder as it was
  soak          a long run (the equilibrium rod to t = 10, label "study"): no blow-up, mass exact,
                momentum within its round-off bound (or reported, for a model that does not conserve
                it), and a restart from half way that ends bitwise at the same state

Usage: reliability.py SUBCOMMAND --sphst PROGRAM --scene SCENE --out DIR [--set key=value ...]
"""
import argparse
import json
import resource
import shutil
import signal
import subprocess
import sys
import time
import xml.etree.ElementTree as ElementTree
from pathlib import Path

# summary.json keys that hold timings or describe the invocation, not the computed state.
TIMING_KEYS = {"wall_seconds", "particle_steps_per_second", "stage_seconds", "restarted_from", "last_checkpoint"}


class CheckFailed(Exception):
    pass


def check(condition, message):
    if not condition:
        raise CheckFailed(message)


def run(args, out, *extra, expect=0, limit_bytes=None):
    command = [args.sphst, "run", str(args.scene), "--out", str(out), "--threads", "2"]
    for assignment in args.set:
        command += ["--set", assignment]
    command += list(extra)

    def limit():
        if limit_bytes is not None:
            resource.setrlimit(resource.RLIMIT_FSIZE, (limit_bytes, limit_bytes))

    done = subprocess.run(command, capture_output=True, text=True, preexec_fn=limit)
    check(done.returncode == expect,
          f"{' '.join(command)}: exit code {done.returncode}, expected {expect}\n{done.stderr[-2000:]}")
    return done


def restart(args, out, checkpoint, expect=0):
    command = [args.sphst, "run", str(out / "scene.toml"), "--restart", str(checkpoint), "--threads", "2"]
    done = subprocess.run(command, capture_output=True, text=True)
    check(done.returncode == expect,
          f"{' '.join(command)}: exit code {done.returncode}, expected {expect}\n{done.stderr[-2000:]}")
    return done


def fresh(path):
    shutil.rmtree(path, ignore_errors=True)
    return path


def step_of(name):
    return int(name.rsplit("_", 1)[1].split(".")[0])


def checkpoint_state(path):
    """The arrays of a checkpoint: everything after the header line (the header holds timings)."""
    data = path.read_bytes()
    first = data.index(b"\n")
    return data[data.index(b"\n", first + 1) + 1:]


def summary_state(path):
    summary = json.loads(path.read_text())
    summary.pop("provenance")  # the same build and scene; threads and seeds are compared via the data
    return {key: value for key, value in summary.items() if key not in TIMING_KEYS}


def compare_runs(reference, other, from_step=0):
    """Every particle file, checkpoint (arrays) of step >= from_step, the diagnostics, the series
    and the summary of `other` are those of `reference`, bit for bit. Returns the count compared."""
    compared = 0
    for file in sorted(reference.glob("particles_*.vtp")):
        if step_of(file.name) >= from_step:
            check((other / file.name).exists(), f"{other / file.name} is missing")
            check(file.read_bytes() == (other / file.name).read_bytes(), f"{file.name} differs from {reference}")
            compared += 1
    for file in sorted(reference.glob("checkpoint_*.ckpt")):
        if step_of(file.name) >= from_step:
            check(checkpoint_state(file) == checkpoint_state(other / file.name), f"{file.name} differs")
            compared += 1
    for name in ("diagnostics.csv", "particles.pvd"):
        check((reference / name).read_bytes() == (other / name).read_bytes(), f"{name} differs from {reference}")
        compared += 1
    check(summary_state(reference / "summary.json") == summary_state(other / "summary.json"),
          "summary.json differs beyond its timings")
    extra = {p.name for p in other.iterdir()} - {p.name for p in reference.iterdir()}
    check(not extra - {"checkpoint_%06d.ckpt" % from_step}, f"files the reference does not have: {sorted(extra)}")
    return compared + 1


def check_folder_whole(out):
    """No temporary file; particles.pvd parses and every file it lists exists; diagnostics.csv
    is whole rows. Returns the pvd's file names."""
    temporaries = [p.name for p in out.iterdir() if p.name.endswith(".tmp")]
    check(not temporaries, f"temporary files left in {out}: {temporaries}")
    files = [d.get("file") for d in ElementTree.parse(out / "particles.pvd").getroot().iter("DataSet")]
    for name in files:
        check((out / name).exists(), f"particles.pvd lists {name}, which is missing")
    text = (out / "diagnostics.csv").read_text()
    check(text.endswith("\n"), "diagnostics.csv ends in a partial row")
    rows = text.splitlines()
    columns = len(rows[0].split(","))
    check(all(len(row.split(",")) == columns for row in rows), "diagnostics.csv has a partial row")
    return files


def command_restart(args):
    base = Path(args.out)
    full, restarted = fresh(base / "full"), fresh(base / "restarted")
    run(args, full, "--set", f"output.checkpoint_every={args.checkpoint_every}")
    steps = json.loads((full / "summary.json").read_text())["steps"]
    checkpoints = sorted(step_of(p.name) for p in full.glob("checkpoint_*.ckpt"))
    k = max(s for s in checkpoints if s < steps // 2 + 1)  # a checkpoint about half way
    check(0 < k < steps, f"no checkpoint inside the run (steps {steps}, checkpoints {checkpoints})")
    shutil.copytree(full, restarted)
    restart(args, restarted, restarted / ("checkpoint_%06d.ckpt" % k))
    compared = compare_runs(full, restarted, k)
    print(f"restart from step {k} of {steps}: {compared} files bitwise identical to the uninterrupted run")


def command_interrupt(args):
    base = Path(args.out)
    full, stopped = fresh(base / "full"), fresh(base / "stopped")
    run(args, full)
    steps = json.loads((full / "summary.json").read_text())["steps"]
    number = signal.SIGINT if args.signal == "INT" else signal.SIGTERM
    command = [args.sphst, "run", str(args.scene), "--out", str(stopped), "--threads", "2"]
    for assignment in args.set:
        command += ["--set", assignment]
    process = subprocess.Popen(command, stderr=subprocess.PIPE, text=True)
    diagnostics = stopped / "diagnostics.csv"
    deadline = time.time() + 60
    while time.time() < deadline and process.poll() is None:  # wait until a few steps are done
        if diagnostics.exists() and diagnostics.read_text().count("\n") > args.after_rows:
            break
        time.sleep(0.01)
    process.send_signal(number)
    _, err = process.communicate(timeout=120)
    check(process.returncode == 128 + number, f"exit code {process.returncode}, expected {128 + number}\n{err}")
    summary = json.loads((stopped / "summary.json").read_text())
    check(summary["status"] == "interrupted" and summary["interrupted_by"] == "SIG" + args.signal,
          f"summary.json: status {summary['status']}, interrupted_by {summary.get('interrupted_by')}")
    k = summary["steps"]
    check(0 < k < steps, f"the run stopped at step {k} of {steps}: not in the middle")
    files = check_folder_whole(stopped)
    check(files[-1] == "particles_%06d.vtp" % k, f"the last particle file is {files[-1]}, not that of step {k}")
    checkpoint = stopped / summary["last_checkpoint"]
    check(checkpoint.name == "checkpoint_%06d.ckpt" % k, f"the final checkpoint is {checkpoint.name}")
    restart(args, stopped, checkpoint)
    last = "particles_%06d.vtp" % steps
    check((stopped / last).read_bytes() == (full / last).read_bytes(), f"{last} after the restart differs")
    for file in full.glob("particles_*.vtp"):
        check(file.read_bytes() == (stopped / file.name).read_bytes(), f"{file.name} differs")
    print(f"SIG{args.signal} at step {k} of {steps}: valid output; the restart ends bitwise at the uninterrupted state")


def command_determinism(args):
    base = Path(args.out)
    first, second = fresh(base / "first"), fresh(base / "second")
    run(args, first)
    run(args, second)
    compared = compare_runs(first, second)
    print(f"two runs: {compared} files bitwise identical")


def command_failing_output(args):
    base = Path(args.out)
    probe = fresh(base / "probe")
    run(args, probe, "--set", "output.checkpoint_every=1000000")
    particle_file = (probe / "particles_000000.vtp").stat().st_size
    checkpoint_file = max(p.stat().st_size for p in probe.glob("checkpoint_*.ckpt"))
    diagnostics = (probe / "diagnostics.csv").stat().st_size
    # A limit above one particle file but below the whole diagnostics table: diagnostics.csv
    # fails part way through the run. Then one between a particle file and a checkpoint.
    for name, limit, extra, failing in (
            ("diagnostics", particle_file + 1024, [], "diagnostics.csv"),
            ("checkpoint", (particle_file + checkpoint_file) // 2, ["--set", "output.checkpoint_every=5"],
             "checkpoint_000005.ckpt")):
        check(limit < (diagnostics if name == "diagnostics" else checkpoint_file),
              f"scene too small for the {name} case: limit {limit}")
        out = fresh(base / name)
        done = run(args, out, *extra, expect=1, limit_bytes=limit)
        check(f"cannot write {out / failing}" in done.stderr, f"the error does not name {failing}: {done.stderr}")
        summary = json.loads((out / "summary.json").read_text())
        check(summary["status"] == "failed" and failing in summary["error"], f"summary.json: {summary.get('status')}")
        check_folder_whole(out)
        check(not (out / failing).exists() or failing == "diagnostics.csv", f"a partial {failing} was left behind")
        for file in out.glob("particles_*.vtp"):
            check(file.read_bytes().endswith(b"</AppendedData>\n</VTKFile>\n"), f"{file.name} is truncated")
        print(f"file-size limit {limit} B: '{failing}' named, status failed, every file whole")


def command_refused(args):
    base = Path(args.out)
    run_dir = fresh(base / "run")
    run(args, run_dir, "--set", "output.checkpoint_every=5")

    def unchanged_after(what, action, needle):
        before = {p.name: p.read_bytes() for p in run_dir.iterdir()}
        done = action()
        check(needle in done.stderr, f"{what}: the message does not say '{needle}': {done.stderr}")
        after = {p.name: p.read_bytes() for p in run_dir.iterdir()}
        check(before == after, f"{what}: the folder changed")
        print(f"refused, folder untouched: {what}")

    unchanged_after("a non-empty folder without --overwrite", lambda: run(args, run_dir, expect=1), "--overwrite")
    unchanged_after("a restart with another scene",
                    lambda: run(args, run_dir, "--restart", str(run_dir / "checkpoint_000005.ckpt"), "--set",
                                "discretization.hdx=1.25", expect=2), "another scene")
    elsewhere = fresh(base / "elsewhere")
    elsewhere.mkdir(parents=True)
    unchanged_after("a restart into another folder",
                    lambda: run(args, elsewhere, "--restart", str(run_dir / "checkpoint_000005.ckpt"), "--set",
                                "output.checkpoint_every=5", expect=2),
                    "own folder")
    if args.other_precision:
        def other_program():
            command = [args.other_precision, "run", str(run_dir / "scene.toml"), "--restart",
                       str(run_dir / "checkpoint_000005.ckpt")]
            done = subprocess.run(command, capture_output=True, text=True)
            check(done.returncode == 2, f"{' '.join(command)}: exit code {done.returncode}, expected 2")
            return done
        unchanged_after("a restart by the program of the other precision", other_program, "'real'")
    corrupt, truncated = base / "corrupt.ckpt", base / "truncated.ckpt"
    data = bytearray((run_dir / "checkpoint_000005.ckpt").read_bytes())
    data[-3] ^= 0x40
    for broken, content, needle in ((corrupt, bytes(data), "hash"), (truncated, bytes(data[:-100]), "truncated")):
        copy = run_dir / broken.name
        copy.write_bytes(content)
        unchanged_after(f"a {broken.stem} checkpoint", lambda: restart(args, run_dir, copy, expect=2), needle)
        copy.unlink()
    in_the_way = base / "a_file"
    in_the_way.write_text("not a folder\n")
    for target in (in_the_way, in_the_way / "below"):
        done = run(args, target, expect=1)
        check(str(in_the_way) in done.stderr, f"the error does not name {in_the_way}: {done.stderr}")
        check(in_the_way.read_text() == "not a folder\n", "the file in the way was changed")
        print(f"refused: output folder {target} with a file in the way")


def command_soak(args):
    base = Path(args.out)
    full, restarted = fresh(base / "full"), fresh(base / "restarted")
    run(args, full, "--set", f"output.checkpoint_every={args.checkpoint_every}")
    summary = json.loads((full / "summary.json").read_text())
    check(summary["status"] == "ok", f"status {summary['status']}: {summary.get('blow_up')}")
    steps, particles = summary["steps"], summary["particles"]
    rows = [[float(x) for x in line.split(",")] for line in (full / "diagnostics.csv").read_text().splitlines()[1:]]
    eps = 2.0 ** -52 if summary["provenance"]["real"] == "double" else 2.0 ** -23
    mass0 = rows[0][8]
    mass_drift = max(abs(row[8] - mass0) for row in rows)
    # The total mass is a sum of N terms in a changing (cell-sorted) order: within N eps M.
    check(mass_drift <= particles * eps * mass0, f"mass drifts by {mass_drift:.3e} (bound {particles * eps * mass0:.3e})")
    max_speed = max(row[9] for row in rows)
    momentum_drift = max(abs(row[k] - rows[0][k]) for row in rows for k in (4, 5, 6))
    # Pairwise-antisymmetric forces: each step's impulses cancel to a few eps of |m v| per
    # particle, so the drift stays within 2 (steps + 1) N eps M max_speed (as check_run_output).
    bound = 2 * (steps + 1) * particles * eps * mass0 * max_speed
    if args.momentum == "conserved":
        check(momentum_drift <= bound, f"momentum drifts by {momentum_drift:.3e}, round-off bound {bound:.3e}")
    checkpoints = sorted(step_of(p.name) for p in full.glob("checkpoint_*.ckpt"))
    k = max(c for c in checkpoints if c <= steps // 2)
    shutil.copytree(full, restarted)
    restart(args, restarted, restarted / ("checkpoint_%06d.ckpt" % k))
    last = "particles_%06d.vtp" % steps
    check((restarted / last).read_bytes() == (full / last).read_bytes(), f"{last} after the restart from {k} differs")
    check((restarted / "diagnostics.csv").read_bytes() == (full / "diagnostics.csv").read_bytes(),
          "diagnostics.csv after the restart differs")
    record = {"steps": steps, "particles": particles, "t_end": summary["t_end"], "wall_seconds": summary["wall_seconds"],
              "particle_steps_per_second": summary["particle_steps_per_second"], "mass_drift": mass_drift,
              "momentum_drift": momentum_drift, "momentum_roundoff_bound": bound, "momentum": args.momentum,
              "max_speed": max_speed, "restart_from_step": k, "restart_identical": True}
    (base / "soak.json").write_text(json.dumps(record, indent=2) + "\n")
    print(f"soak: {steps} steps of {particles} particles to t = {summary['t_end']:.6g} in {summary['wall_seconds']:.1f} s; "
          f"mass drift {mass_drift:.3e}; momentum drift {momentum_drift:.3e} (round-off bound {bound:.3e}, "
          f"{args.momentum}); restart from step {k} bitwise identical at step {steps}")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("command", choices=["restart", "interrupt", "determinism", "failing-output", "refused", "soak"])
    parser.add_argument("--sphst", required=True)
    parser.add_argument("--scene", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--set", action="append", default=[])
    parser.add_argument("--checkpoint-every", type=int, default=10)
    parser.add_argument("--other-precision", help="refused: the program of the other precision (sphst_f32)")
    parser.add_argument("--signal", choices=["INT", "TERM"], default="INT")
    parser.add_argument("--after-rows", type=int, default=20, help="interrupt once diagnostics.csv has this many rows")
    parser.add_argument("--momentum", choices=["conserved", "reported"], default="conserved",
                        help="soak: assert the round-off bound, or only report the drift (CSF)")
    args = parser.parse_args()
    Path(args.out).mkdir(parents=True, exist_ok=True)
    commands = {"restart": command_restart, "interrupt": command_interrupt, "determinism": command_determinism,
                "failing-output": command_failing_output, "refused": command_refused, "soak": command_soak}
    try:
        commands[args.command](args)
    except CheckFailed as failure:
        print(f"FAILED: {failure}", file=sys.stderr)
        sys.exit(1)


if __name__ == "__main__":
    main()
