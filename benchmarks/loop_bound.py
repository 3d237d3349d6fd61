#!/usr/bin/python3
"""The loop-bound estimate of the speed issue, from our own microbenchmarks, against the sweeps.

    loop_bound.py --build BUILD [--out FILE.md] [--dim 2] [--min-time 1]

A pair sweep cannot run faster than reading its pairs and evaluating its kernel functions, so its
bound, per pair, is
    t_bound = t_stream + n_W t_W + n_grad t_grad
with t_stream the time per pair of BM_PairStream (bench_stages: the list read, r_ab rebuilt from the
positions and one gathered value per pair, no kernel), t_W and t_grad the time per evaluation of W and
grad W (bench_kernels, one thread: a floor for each call), and n_W, n_grad the calls per pair of the
sweep (density: one W; smoothed colour: one W; difference normal: one grad W; pressure force: one
grad W). The efficiency of a sweep is t_bound / t_measured (BM_Stage, same run, one thread); that of
the force evaluation, the sums over the four sweeps (the curvature visits only the interface
particles' pairs and the CSF force has no pair loop: both are listed, outside the sums). The
benchmarks run one after the other in this process: compare within one run.
"""
import argparse
import json
import pathlib
import subprocess

KERNELS = {"cubic": 0, "quintic": 1}  # index in all_kernel_types and in bench_stages' kernels
STAGES = ["grid_build_reorder", "neighbour_list", "density", "smoothed_color", "difference_normal",
          "curvature_morris_corrected", "pressure_force", "surface_tension csf"]
CALLS = {"density": (1, 0), "smoothed_color": (1, 0), "difference_normal": (0, 1), "pressure_force": (0, 1)}  # (W, grad)


def run(program, pattern, min_time):
    out = subprocess.run([program, f"--benchmark_filter={pattern}", "--benchmark_format=json",
                          f"--benchmark_min_time={min_time}"], check=True, capture_output=True, text=True).stdout
    return json.loads(out)["benchmarks"]


def ns_per_item(b):
    return 1e9 / b["items_per_second"]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", type=pathlib.Path, required=True)
    parser.add_argument("--out", type=pathlib.Path)
    parser.add_argument("--dim", type=int, default=2, choices=(2, 3))
    parser.add_argument("--min-time", type=float, default=1.0)
    parser.add_argument("--suffix", default="", help="_f32: the float build's benchmarks")
    args = parser.parse_args()
    bench = args.build / "benchmarks"
    d = args.dim
    lines = [f"Loop bound per pair sweep ({d}D, one thread, {'float' if args.suffix else 'double'}; "
             "`benchmarks/loop_bound.py`): ns per pair", ""]
    for kernel, k in KERNELS.items():
        kernels = run(bench / f"bench_kernels{args.suffix}", f"BM_Kernel(Value|Gradient)<{d}>/{k}$", args.min_time)
        t_W = ns_per_item(next(b for b in kernels if b["name"].startswith("BM_KernelValue")))
        t_grad = ns_per_item(next(b for b in kernels if b["name"].startswith("BM_KernelGradient")))
        stages = run(bench / f"bench_stages{args.suffix}", f"BM_Stage<{d}>/[0-7]/{k}/1/0/|BM_PairStream<{d}>/{k}/1/",
                     args.min_time)
        t_stream = ns_per_item(next(b for b in stages if b["name"].startswith("BM_PairStream")))
        measured = {STAGES[int(b["name"].split("/")[1])]: b for b in stages if b["name"].startswith("BM_Stage")}
        lines += [f"### {kernel}", "",
                  f"t_stream {t_stream:.2f} ns, t_W {t_W:.2f} ns, t_grad {t_grad:.2f} ns; "
                  f"{measured['density']['pairs_per_particle']:.1f} pairs per particle.", "",
                  "| stage | measured µs | ns per item | bound ns per pair | efficiency |", "|---|---|---|---|---|"]
        bound_sum = measured_sum = 0.0
        for stage in STAGES:
            b = measured[stage]
            us = b["real_time"] if b["time_unit"] == "us" else b["real_time"] / 1e3
            if stage in CALLS:
                n_W, n_grad = CALLS[stage]
                bound = t_stream + n_W * t_W + n_grad * t_grad
                efficiency = bound / ns_per_item(b)
                bound_sum += bound / ns_per_item(b) * us
                measured_sum += us
                lines.append(f"| {stage} | {us:.0f} | {ns_per_item(b):.2f} | {bound:.2f} | {efficiency:.0%} |")
            else:
                lines.append(f"| {stage} | {us:.0f} | {ns_per_item(b):.2f} | | |")
        lines += [f"| four pair sweeps | {measured_sum:.0f} | | bound {bound_sum:.0f} µs | {bound_sum / measured_sum:.0%} |", ""]
    text = "\n".join(lines) + "\n"
    print(text)
    if args.out:
        args.out.write_text(text)


if __name__ == "__main__":
    main()
