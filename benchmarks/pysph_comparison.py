#!/usr/bin/python3
"""sphst against PySPH on the same 5000-particle static flat interface, 2 threads, one invocation.

    /usr/bin/python3 benchmarks/pysph_comparison.py [--build build] [--min-time 2]
                                                    [--out reports/results/speed/pysph_comparison.json]

sphst: the speed issue's reference scene as `bench_static_interface --benchmark_filter=TargetStep`
measures it (benchmarks/target_scene.hpp: cubic spline, hdx 1.5, CSF, difference normals, Morris'
corrected curvature, fixed dt 1.649e-4), its instance BM_TargetStep/0/2/1 (cubic, 2 threads, default skin) from the
build folder --build. Google Benchmark chooses the number of steps for --min-time and times them from
the initial state (scene set-up and one warm step excluded).
PySPH: its static-interface example pysph.examples.surface_tension.interface_instability (50 x 100
particles, cubic spline, hdx 1.5) with its scheme "morris" (CSF) and --openmp,
given the same dt and run for the same number of steps. PySPH generates and compiles its code on first
use: a one-step warm-up run compiles it into PySPH's cache, and the time taken is PySPH's own for the
timed run, the wall time of its solver loop (cpu_time in its .info file), which excludes set-up and
compilation and includes one force evaluation more than the steps (its initial acceleration).

Both run with OMP_NUM_THREADS=2. Each rate is particle-steps per second of the 5000 particles;
ratio = sphst / PySPH. The JSON lists what the two runs share ("same") and what differs
("differences"). Without PySPH (Debian: apt-get install python3-pysph; not a dependency of sphst)
it prints a "skipped" line and exits 0.
"""
import argparse
import datetime
import importlib.util
import json
import os
import pathlib
import platform
import re
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
THREADS = 2
DT = 1.649e-4  # sphst's fixed dt of the target scene; PySPH's example computes 1.64903e-4
PARTICLES = 5000
SPHST_BENCHMARK = "BM_TargetStep/0/2/1/"  # kernel 0 = cubic, 2 threads, the default skin (Verlet list reused)
PYSPH_EXAMPLE = "pysph.examples.surface_tension.interface_instability"
PYSPH_SCHEME = "morris"
PYSPH_OPTIONS = ["--openmp", "--scheme", PYSPH_SCHEME, "--kernel", "CubicSpline", "--timestep", repr(DT),
                 "--disable-output", "--quiet"]
SAME = [
    "the scene: periodic 0.5 x 1, colour band 0.25 < y < 0.75, dx 0.01 (5000 particles), rho0 1, c 20, sigma 1",
    "cubic spline, hdx 1.5; dt 1.649e-4 (PySPH's example computes 1.64903e-4 and is given 1.649e-4 with --timestep)",
    "one force evaluation per step: sphst velocity Verlet (kick-drift-kick), PySPH PECIntegrator with "
    "TransportVelocityStep (also kick-drift-kick)",
    "summation density; smoothed colour; difference normal sum_b V_b (c~_b - c~_a) grad W_ab with the reliable "
    "normals |n| h > 0.01 (PySPH MorrisColorGradient); Morris' corrected curvature "
    "(InterfaceCurvatureFromDensity with_morris_correction); symmetric pressure force (p_a + p_b)/(rho_a rho_b) "
    "(MomentumEquationPressureGradientMorris); CSF force",
    "double precision; 2 OpenMP threads",
]
DIFFERENCES = [
    "periodic boundaries: sphst's cell grid finds the periodic images of its 5000 particles; PySPH's "
    "DomainManager (n_layers 6) copies them into ghost particles, and its density, colour, normal and curvature "
    "groups (real=False) are evaluated on the ghosts too (pysph.particles_with_ghosts in all)",
    "neighbours: sphst keeps one Verlet list (skin 0.1 of the support), refreshed every step and rebuilt with "
    "the cell sort only when a particle has moved half the skin, with the flow kernel tabulated per pair; PySPH's "
    "linked-list NNPS (no neighbour cache, the default) bins once per evaluation and searches the cells anew "
    "in each of its five equation groups",
    "curvature sweep: sphst visits the pairs of the particles with reliable normals only; PySPH every particle's",
    "viscosity: sphst inviscid, no viscous term is evaluated; PySPH evaluates MomentumEquationViscosityMorris "
    "with nu = 0",
    "equation of state: sphst isothermal p = c^2 (rho - rho0); PySPH Tait, gamma 1.4, p0 = c^2 rho0",
    "initial velocity: sphst speed 0.05 in random directions (mean removed); PySPH every particle (0.053, 0.053)",
    "timed steps: PySPH's timed loop includes one more force evaluation than its steps (its initial "
    "acceleration); sphst's excludes the benchmark's one warm step",
]


def sphst_run(build, min_time, env):
    """Runs the reference benchmark; returns (its JSON context, steps, seconds of those steps)."""
    command = [str(build / "benchmarks" / "bench_static_interface"), f"--benchmark_filter={SPHST_BENCHMARK}",
               f"--benchmark_min_time={min_time}", "--benchmark_format=json"]
    result = json.loads(subprocess.run(command, check=True, capture_output=True, text=True, env=env).stdout)
    [bench] = result["benchmarks"]
    assert bench["time_unit"] == "ms" and bench["particles"] == PARTICLES, bench
    return result["context"], bench["iterations"], bench["real_time"] * bench["iterations"] / 1e3


def pysph_run(steps, env):
    """Runs the example for `steps` steps after a one-step warm-up that compiles it; returns (options, particles,
    particles with the periodic ghosts, seconds of the solver loop)."""
    options = PYSPH_OPTIONS + ["--max-steps", str(steps), "--tf", repr(2 * steps * DT)]  # the step count ends the run
    with tempfile.TemporaryDirectory() as tmp:
        for name, run_options in (("warmup", PYSPH_OPTIONS + ["--max-steps", "1"]), ("timed", options)):
            subprocess.run([sys.executable, "-m", PYSPH_EXAMPLE, *run_options, "--directory", f"{tmp}/{name}"],
                           check=True, env=env, stdout=subprocess.DEVNULL)
        info = json.loads(pathlib.Path(tmp, "timed", "interface_instability.info").read_text())
        log = pathlib.Path(tmp, "timed", "interface_instability.log").read_text()
    assert info["completed"], info
    with_ghosts = int(re.search(r"No of particles:\s*fluid: (\d+)", log).group(1))
    from pysph.examples.surface_tension import interface_instability as example
    particles = len(example.MultiPhase().create_particles()[0].x)
    return options, particles, with_ghosts, info["cpu_time"]


def machine():
    model = next((line.split(":", 1)[1].strip() for line in open("/proc/cpuinfo") if line.startswith("model name")),
                 platform.processor())
    return {"host": platform.node(), "cpu": model, "cpus": os.cpu_count(), "os": platform.platform(),
            "load_avg_before": os.getloadavg()}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", type=pathlib.Path, default=ROOT / "build")
    parser.add_argument("--min-time", type=float, default=2.0, help="sphst's --benchmark_min_time, s (sets the steps)")
    parser.add_argument("--out", type=pathlib.Path, default=ROOT / "reports/results/speed/pysph_comparison.json")
    args = parser.parse_args()
    if importlib.util.find_spec("pysph") is None:
        print("skipped: PySPH not installed (apt-get install python3-pysph)")
        return
    import pysph

    env = dict(os.environ, OMP_NUM_THREADS=str(THREADS))
    host = machine()
    context, steps, sphst_seconds = sphst_run(args.build, args.min_time, env)
    pysph_options, pysph_particles, pysph_with_ghosts, pysph_seconds = pysph_run(steps, env)
    host["load_avg_after"] = os.getloadavg()  # the runs load 2 cores: more is other work
    sphst_rate = PARTICLES * steps / sphst_seconds
    pysph_rate = pysph_particles * steps / pysph_seconds
    result = {
        "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "commit": context["sphst_git_commit"],
        "machine": host,
        "threads": THREADS,
        "steps": steps,
        "dt": DT,
        "sphst": {"benchmark": f"bench_static_interface --benchmark_filter={SPHST_BENCHMARK} "
                               f"--benchmark_min_time={args.min_time}",
                  "scheme": "CSF, summation density, difference normals, Morris' corrected curvature, "
                            "symmetric pressure, inviscid, velocity Verlet",
                  "build_type": context["sphst_build_type"], "compiler": context["sphst_compiler"],
                  "cxx_flags": context["sphst_cxx_flags"], "particles": PARTICLES,
                  "wall_seconds": sphst_seconds, "particle_steps_per_second": sphst_rate},
        "pysph": {"version": pysph.__version__, "example": PYSPH_EXAMPLE, "scheme": PYSPH_SCHEME,
                  "options": " ".join(pysph_options),
                  "timing": "PySPH's own wall time of its solver loop (cpu_time of its .info file), after a one-step "
                            "warm-up run that compiled its generated code",
                  "particles": pysph_particles, "particles_with_ghosts": pysph_with_ghosts,
                  "wall_seconds": pysph_seconds, "particle_steps_per_second": pysph_rate},
        "ratio_sphst_over_pysph": sphst_rate / pysph_rate,
        "same": SAME,
        "differences": DIFFERENCES,
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=2) + "\n")
    print(f"{steps} steps, {THREADS} threads: sphst {sphst_rate:.4g} particle-steps/s ({sphst_seconds:.2f} s), "
          f"PySPH {pysph.__version__} {pysph_rate:.4g} ({pysph_seconds:.2f} s), ratio {sphst_rate / pysph_rate:.3g}; "
          f"written to {args.out}")


if __name__ == "__main__":
    main()
