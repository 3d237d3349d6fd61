"""Checks of the report tools on small study folders made here: compare.py (matching on the
record's keys, selections, the tolerance gate, refusing a folder without a record),
make_report's reuse rule (a result is reused only when complete, of the same command and newer
than the program) and provenance table, and accuracy_cost's pure functions (Pareto front, the
cheapest configuration at a target error, convergence), the 3D cases' analytic values in the
Morris numbers, and the capillary-wave section (orders, non-convergence). Run:
/usr/bin/python3 -m unittest reports/test_reports.py
"""
import json
import math
import os
import pathlib
import subprocess
import sys
import tempfile
import time
import unittest

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import cases  # noqa: E402
import make_report  # noqa: E402
import morris_numbers  # noqa: E402
import morris_runs  # noqa: E402

accuracy_cost = cases.load_section("accuracy_cost")

HEADER = "label,case,model,kernel,hdx,particles_across,mu,pressure_jump,wall_seconds\n"


def study(folder, rows, status="complete", command="morris_study equilibrium_rod OUT"):
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "equilibrium_rod_summary.csv").write_text(HEADER + "".join(rows))
    record = {"schema": "sphst-study/1", "study": "morris_equilibrium_rod", "status": status, "command": command,
              "provenance": {"git_commit": "test"},
              "tables": [{"file": "equilibrium_rod_summary.csv",
                          "keys": ["case", "model", "kernel", "hdx", "particles_across", "mu"], "rows": "one run"}]}
    (folder / "provenance.json").write_text(json.dumps(record))
    return folder


def compare(*args):
    return subprocess.run([sys.executable, str(HERE / "compare.py"), *map(str, args)], capture_output=True, text=True)


class Compare(unittest.TestCase):
    def setUp(self):
        self.tmp = pathlib.Path(tempfile.mkdtemp())
        self.a = study(self.tmp / "a", ["r1,equilibrium_rod,csf,quintic,1.5,25,0.05,4.5,10\n",
                                        "r2,equilibrium_rod,stress,quintic,1.5,25,0.05,4.4,20\n"])

    def test_identical_results_pass_a_zero_tolerance(self):
        result = compare(self.a, self.a, "--tolerance", "0")
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        self.assertIn("largest relative difference (timings excluded): 0.000%", result.stdout)

    def test_a_changed_value_beyond_the_tolerance_fails_and_timings_never_do(self):
        # The same runs with keys written differently (0.050 is 0.05), a jump 1 % off, a slower wall time.
        b = study(self.tmp / "b", ["x,equilibrium_rod,csf,quintic,1.5,25,0.050,4.545,99\n",
                                   "y,equilibrium_rod,stress,quintic,1.5,25,0.05,4.4,99\n"])
        self.assertEqual(compare(self.a, b, "--tolerance", "0.02").returncode, 0)
        failing = compare(self.a, b, "--tolerance", "0.005")
        self.assertEqual(failing.returncode, 1)
        self.assertIn("beyond tolerance 0.005: pressure_jump +1.000%", failing.stdout)
        self.assertNotIn("wall_seconds +", failing.stdout.split("largest")[1])

    def test_two_models_of_one_study_are_matched_on_the_other_keys(self):
        result = compare(self.a, self.a, "--a", "model=csf", "--b", "model=stress", "--ignore", "model")
        self.assertEqual(result.returncode, 0)
        self.assertIn("-2.222%", result.stdout)  # 4.4 against 4.5
        self.assertNotIn("only in", result.stdout)

    def test_a_lost_number_or_a_changed_status_fails_the_gate(self):
        b = study(self.tmp / "c", ["x,equilibrium_rod,csf,quintic,1.5,25,0.05,nan,10\n",
                                   "y,equilibrium_rod,stress,quintic,1.5,25,0.05,,20\n"])
        result = compare(self.a, b, "--tolerance", "0.5")
        self.assertEqual(result.returncode, 1)
        self.assertIn("pressure_jump changed", result.stdout)

    def test_two_rows_with_one_key_stop_the_comparison(self):
        result = compare(self.a, self.a, "--ignore", "model")
        self.assertNotEqual(result.returncode, 0)
        self.assertIn("two rows with", result.stderr)

    def test_a_folder_without_a_record_is_refused(self):
        (self.tmp / "bare").mkdir()
        result = compare(self.a, self.tmp / "bare")
        self.assertNotEqual(result.returncode, 0)
        self.assertIn("provenance.json not found", result.stderr)


class Reuse(unittest.TestCase):
    def test_only_a_complete_result_of_the_same_command_newer_than_the_program_is_reused(self):
        tmp = pathlib.Path(tempfile.mkdtemp())
        program = tmp / "verification" / "morris_study"
        program.parent.mkdir(parents=True)
        program.write_text("")
        past = time.time() - 100
        os.utime(program, (past, past))
        entry = cases.Study("rod", "morris_equilibrium_rod", "morris_study", ("equilibrium_rod", "{dir}"))
        folder = tmp / "rod"
        command = " ".join(entry.command(tmp, folder, make_report.PLANS['full']))
        study(folder, [], command=command)
        self.assertTrue(make_report.reusable(entry, tmp, folder, make_report.PLANS['full']))
        study(folder, [], command=command + " --quick")
        self.assertFalse(make_report.reusable(entry, tmp, folder, make_report.PLANS['full']))
        study(folder, [], status="running", command=command)
        self.assertFalse(make_report.reusable(entry, tmp, folder, make_report.PLANS['full']))
        study(folder, [], command=command)
        os.utime(program, None)  # rebuilt after the result
        os.utime(folder / "provenance.json", (past, past))
        self.assertFalse(make_report.reusable(entry, tmp, folder, make_report.PLANS['full']))


def run(config, n, error, wall, work=None, cpu=None, u=None):
    return accuracy_cost.point(config, n, error, wall, wall if work is None else work, "ok", cpu, u=u)


class AccuracyCost(unittest.TestCase):
    def setUp(self):
        # Configuration a converges (error falls), b does not (it grows), c is one lucky coarse run.
        self.runs = [run("a", 25, 0.10, 1.0), run("a", 50, 0.02, 8.0), run("a", 100, 0.005, 64.0),
                     run("b", 25, 0.04, 2.0), run("b", 50, 0.06, 16.0), run("c", 25, 0.01, 30.0),
                     run("d", 25, 0.04, 2.0, work=1.0)]

    def test_the_pareto_front_keeps_exactly_the_runs_no_other_beats_in_cost_and_error(self):
        front = accuracy_cost.pareto(self.runs, "wall")
        self.assertEqual([(p["config"], p["n"]) for p in front],
                         [(("a",), 25), (("b",), 25), (("a",), 50), (("c",), 25), (("a",), 100)])
        for p in self.runs:  # every run off the front is dominated by one on it
            if p not in front:
                self.assertTrue(any(q["wall"] <= p["wall"] and q["error"] <= p["error"] for q in front))
        # Equal cost: only the more accurate of the two is on the front; a cheaper work measure reorders it.
        self.assertNotIn(self.runs[6], front)  # "d" ties "b" in wall seconds and error: the first of them is kept
        self.assertEqual(accuracy_cost.pareto(self.runs, "work")[0]["config"], ("d",))
        self.assertEqual(accuracy_cost.pareto([], "wall"), [])

    def test_the_cheapest_run_at_a_target_error(self):
        cheapest = accuracy_cost.cheapest
        self.assertEqual(cheapest(self.runs, 0.2, "wall")["wall"], 1.0)
        self.assertEqual(cheapest(self.runs, 0.05, "wall")["config"], ("b",))  # 0.04 at 2 s, of b and d the first
        self.assertEqual(cheapest(self.runs, 0.02, "wall")["wall"], 8.0)          # the target itself counts
        self.assertEqual(cheapest(self.runs, 0.01, "wall")["config"], ("c",))
        self.assertIsNone(cheapest(self.runs, 0.001, "wall"))
        # At equal cost the more accurate run wins.
        tie = [run("x", 25, 0.03, 5.0), run("y", 25, 0.01, 5.0)]
        self.assertEqual(cheapest(tie, 0.05, "wall")["config"], ("y",))

    def test_a_configuration_converges_only_when_its_error_falls_at_every_refinement(self):
        runs = self.runs + [run("e", 25, 0.1, 1.0), run("e", 100, 0.05, 9.0), run("e", 50, 0.2, 3.0)]
        accuracy_cost.mark_convergence(runs)
        verdict = {p["config"]: p["converging"] for p in runs}
        self.assertEqual(verdict, {("a",): True, ("b",): False, ("c",): False, ("d",): False, ("e",): False})

    def test_a_fall_within_the_uncertainty_is_not_convergence_and_does_not_reach_a_target(self):
        # h falls from 0.10 to 0.09 with uncertainties 0.004 each: 0.01 < 2 hypot(0.004, 0.004) = 0.0113, not resolved;
        # i falls by the same with 0.003 each: 0.01 > 0.0085, resolved
        runs = [run("h", 25, 0.10, 1.0, u=0.004), run("h", 50, 0.09, 8.0, u=0.004),
                run("i", 25, 0.10, 1.0, u=0.003), run("i", 50, 0.09, 8.0, u=0.003)]
        accuracy_cost.mark_convergence(runs)
        self.assertEqual({p["config"]: p["converging"] for p in runs}, {("h",): False, ("i",): True})
        # 0.09 + 2 x 0.004 = 0.098 reaches 0.1, 0.10 + 0.008 does not; an exact 0.1 reaches it
        self.assertEqual(accuracy_cost.cheapest(runs[:2], 0.1, "wall")["n"], 50)
        self.assertEqual(accuracy_cost.cheapest([run("j", 25, 0.1, 1.0, u=0.0)], 0.1, "wall")["n"], 25)
        self.assertEqual(accuracy_cost.error_text(runs[0]), "10.00% ± 0.4 %")

    def test_a_configuration_with_a_blown_up_run_does_not_converge(self):
        # Its ok runs alone would fall (0.1 at 25, 0.02 at 100), but the run at 50 blew up (its error is not used).
        runs = [run("f", 25, 0.1, 1.0), run("f", 100, 0.02, 9.0), run("f", 50, 0.05, 3.0), run("g", 25, 0.1, 1.0),
                run("g", 50, 0.05, 3.0)]
        runs[2]["status"] = "blown_up"
        accuracy_cost.mark_convergence(runs)
        self.assertEqual({p["config"]: p["converging"] for p in runs}, {("f",): False, ("g",): True})

    def test_cpu_seconds_are_the_time_only_when_every_run_has_them(self):
        self.assertEqual(accuracy_cost.time_key(self.runs), "wall")
        self.assertEqual(accuracy_cost.time_key([run("a", 25, 0.1, 2.0, cpu=1.0)]), "cpu")
        self.assertEqual(accuracy_cost.time_key([run("a", 25, 0.1, 2.0, cpu=1.0), run("a", 50, 0.1, 2.0)]), "wall")


class AccuracyCostSection(unittest.TestCase):
    def test_the_section_names_the_cheapest_converging_configuration_and_says_when_none_reaches_a_target(self):
        tmp = pathlib.Path(tempfile.mkdtemp())
        good, lucky = ("csf", "wendland_c2", 1.5), ("csf", "cubic", 1.0)
        runs = [run(good, 25, 0.06, 2.0, work=1e6, cpu=1.0), run(good, 50, 0.004, 20.0, work=1e7, cpu=10.0),
                run(lucky, 25, 0.003, 1.0, work=2e6, cpu=0.5), run(lucky, 50, 0.05, 10.0, work=2e7, cpu=5.0)]
        for p in runs:
            p["meta"] = {"t_end": "2", "mu": "0.05"}
        text = "\n".join(accuracy_cost.case_section("equilibrium_rod", runs, "eq", tmp))
        every, converging = text.split("Converging configurations only:")
        self.assertIn("| 1% | csf cubic hdx 1, 25 across | 0.30% | 0.5 |", every)           # the lucky run, every run
        self.assertIn("| 1% | csf wendland_c2 hdx 1.5, 50 across | 0.40% | 10.0 |", converging)  # the converging one
        self.assertIn("| 10% | csf wendland_c2 hdx 1.5, 25 across | 6.00% | 1.0 |", converging)
        self.assertIn("1 of 2 configurations converge: csf wendland_c2 hdx 1.5; in 1 the error grows", text)
        self.assertIn("t_end = 2, μ = 0.05", text)
        self.assertTrue((tmp / "eq.png").exists() and (tmp / "eq.csv").exists())
        none = accuracy_cost.case_section("equilibrium_rod", runs[:1], "one", tmp)
        self.assertIn("| 1% | none reaches it | | | | | |", none)


class SphereNumbers(unittest.TestCase):
    def run_of(self, case):
        return morris_runs.Run({"case": case, "sigma": "1", "radius": "0.25", "mu": "0.005", "pressure_jump": "8.8",
                                "kernel": "wendland_c2", "hdx": "1.5", "particles_across": "30"})

    def test_a_sphere_is_measured_against_2_sigma_over_r_and_lambs_3d_mode_2_period(self):
        sphere, rod = self.run_of("static_sphere"), self.run_of("equilibrium_rod")
        self.assertEqual((sphere.dim, rod.dim), (3, 2))
        self.assertAlmostEqual(morris_numbers.expected_jump(sphere), 8.0, places=12)
        self.assertAlmostEqual(morris_numbers.expected_jump(rod), 4.0, places=12)
        self.assertAlmostEqual(morris_numbers.jump_error(sphere), 0.1, places=12)
        # omega^2 = 24 sigma / (5 rho R^3) for n = 2, equal densities (docs/formulation.md §7)
        period = morris_numbers.inviscid_period(self.run_of("oscillating_sphere"))
        self.assertAlmostEqual(period, 2 * 3.141592653589793 / (24 / (5 * 0.25 ** 3)) ** 0.5, places=12)
        self.assertEqual(morris_numbers.laplace_label(sphere), "2σ/R")
        self.assertIsNone(morris_numbers.viscous_reference(sphere))  # viscous_rod.py is a 2D rod


class DensityRatioRuns(unittest.TestCase):
    def run_of(self, rho_out, volume, n="25"):
        row = {"case": "density_ratio_oscillating_drop", "model": "csf", "sigma": "1", "radius": "0.2", "mu": "0.005",
               "kernel": "quintic", "hdx": "1.5", "particles_across": n, "rho_in": "1", "rho_out": rho_out,
               "particle_volume": volume, "label": f"x{rho_out}{volume}{n}", "status": "ok"}
        return morris_runs.Run(row)

    def test_the_three_formulations_of_a_configuration_are_three_runs_with_their_own_inviscid_period(self):
        light, equal = self.run_of("0.001", "inverse_number_density"), self.run_of("1", "inverse_number_density")
        mass = self.run_of("0.001", "mass_over_density")
        self.assertEqual(len({light.key, equal.key, mass.key}), 3)
        self.assertEqual(morris_runs.Run({**light.row, "rho_out": "1", "particle_volume": "mass_over_density"}).model, "csf")
        # omega^2 = 6 sigma / ((rho_in + rho_out) R^3) (docs/formulation.md §7): the periods scale as sqrt(rho_in + rho_out)
        self.assertAlmostEqual(morris_numbers.inviscid_period(light) / morris_numbers.inviscid_period(equal),
                               (1.001 / 2) ** 0.5, places=12)
        self.assertAlmostEqual(morris_numbers.inviscid_period(equal), 0.32446, places=4)  # docs/formulation.md §7: 0.3245
        # a summary written before the densities were columns reads as Morris' equal densities
        old = morris_runs.Run({k: v for k, v in equal.row.items() if k not in ("rho_in", "rho_out", "particle_volume")})
        self.assertEqual((old.rho_in, old.rho_out, old.model), (1.0, 1.0, "csf"))


class ObservedOrder(unittest.TestCase):
    def test_an_error_falling_as_n_to_the_minus_p_has_order_p_and_no_order_otherwise(self):
        from convergence import observed_order, order_text
        self.assertAlmostEqual(observed_order(0.04 * 25 ** -2 * 625, 0.04 * 80 ** -2 * 625, 25, 80).value, 2.0, places=12)
        self.assertAlmostEqual(observed_order(-0.1, -0.05, 1, 2).value, 1.0, places=12)  # the sign is the error's, not the order's
        self.assertIsNone(observed_order(0.1, -0.01, 25, 50).value)  # brackets the answer
        self.assertIn("changes sign", observed_order(0.1, -0.01, 25, 50).reason)
        self.assertIsNone(observed_order(0.01, 0.02, 25, 50).value)
        self.assertEqual(order_text(0.01, 0.02, 25, 50), "none (the error grows x2)")
        self.assertIsNone(observed_order(float("nan"), 0.01, 25, 50).value)
        self.assertIsNone(observed_order(0.0, 0.01, 25, 50).value)


class BatchMean(unittest.TestCase):
    def test_the_rule_of_sphst_analyse(self):  # the numbers of verification/test_analysis.cpp's BatchMean tests
        from estimators import batch_mean
        mean, error = batch_mean(range(1, 11), 5)
        self.assertEqual(mean, 5.5)
        self.assertAlmostEqual(error, 2 ** 0.5, places=15)
        mean, error = batch_mean([100] + list(range(1, 11)), 5)
        self.assertAlmostEqual(mean, 155 / 11, places=13)
        self.assertAlmostEqual(error, 2 ** 0.5, places=15)
        self.assertIsNone(batch_mean(range(9), 5)[1])


class ReportLayout(unittest.TestCase):
    def test_contents_link_unique_anchors_placed_before_their_headings(self):
        from report_layout import with_contents
        lines = ["# Report", "intro", "## A b", "text", "### Sub", "## A b", "#### deep"]
        out = with_contents(lines, "## A b")
        self.assertEqual(out[:2], ["# Report", "intro"])
        self.assertIn("- [A b](#a-b)", out)
        self.assertIn("  - [Sub](#sub)", out)
        self.assertIn("- [A b](#a-b-2)", out)
        self.assertNotIn("deep", "".join(l for l in out if l.startswith("-")))
        self.assertEqual(out[out.index('<a id="a-b-2"></a>') + 2], "## A b")
        self.assertLess(out.index("## Contents"), out.index('<a id="a-b"></a>'))

    def test_a_long_table_moves_whole_to_a_csv_and_keeps_its_first_rows(self):
        import csv
        from report_layout import KEPT_ROWS, LONG_TABLE_ROWS, move_long_tables
        tmp = pathlib.Path(tempfile.mkdtemp())
        rows = [f"| {i} | x{i} |" for i in range(LONG_TABLE_ROWS + 5)]
        short = ["| a | b |", "|---|---|", "| 1 | 2 |"]
        lines, files = move_long_tables(["## Long one", "| n | name |", "|---|---|"] + rows + ["after"] + short, tmp)
        self.assertEqual(files, ["table_1_long-one.csv"])
        with open(tmp / files[0]) as f:
            table = list(csv.reader(f))
        self.assertEqual(table[0], ["n", "name"])
        self.assertEqual(len(table), LONG_TABLE_ROWS + 6)
        self.assertEqual(len([l for l in lines if l.startswith("| ") and "x" in l]), KEPT_ROWS)
        self.assertIn("[table_1_long-one.csv](table_1_long-one.csv)", "\n".join(lines))
        self.assertEqual(lines[-3:], short)  # a short table stays


class Demote(unittest.TestCase):
    def test_a_section_is_shifted_so_its_first_heading_is_at_the_level_asked_and_the_rest_keep_their_depth(self):
        self.assertEqual(make_report.demote_to("# A\ntext\n## B", 2), "## A\ntext\n### B")
        self.assertEqual(make_report.demote_to("## A\n### B", 2), "## A\n### B")
        self.assertEqual(make_report.demote_to("### A\n#### B", 2), "### A\n#### B")  # never promoted
        self.assertEqual(make_report.demote_to("no heading", 2), "no heading")


class Provenance(unittest.TestCase):
    def test_the_runs_of_one_accuracy_cost_study_share_a_row_and_other_results_keep_their_own(self):
        tmp = pathlib.Path(tempfile.mkdtemp())
        used = {"rod": ("stored", study(tmp / "rod", [], command="morris_study rod"), None)}
        for name in ("r1", "r2", "r3"):
            used[name] = ("stored", study(tmp / "cost" / name, [], command=f"morris_study {name}"), "accuracy_cost_x")
        rows = make_report.provenance_table(used, "0123456789abcdef")[2:]
        self.assertEqual(len(rows), 2)
        self.assertIn("| rod | stored: ", rows[0])
        self.assertTrue(rows[1].startswith("| accuracy_cost_x (3 runs) | stored: "), rows[1])
        self.assertIn(str(tmp / "cost") + "`", rows[1])

    def test_a_result_is_current_only_when_its_records_name_the_builds_fingerprint(self):
        tmp = pathlib.Path(tempfile.mkdtemp())
        old, new = study(tmp / "old", []), study(tmp / "new", [])
        record = json.loads((new / "provenance.json").read_text())
        record["provenance"]["physics_fingerprint"] = "0123456789abcdef"
        (new / "provenance.json").write_text(json.dumps(record))
        old_record, new_record = make_report.read_record(old), make_report.read_record(new)
        self.assertEqual(make_report.freshness([new_record], "0123456789abcdef"), "current")
        self.assertEqual(make_report.freshness([new_record], "fedcba9876543210"), "stale")
        self.assertEqual(make_report.freshness([old_record], "0123456789abcdef"), "stale")  # none recorded
        self.assertEqual(make_report.freshness([new_record, old_record], "0123456789abcdef"), "stale")
        import results_provenance
        stale = dict(results_provenance.stale_results(tmp, "0123456789abcdef"))
        self.assertEqual(list(stale), ["old"])
        self.assertIn("no fingerprint recorded", stale["old"])



class CapillaryWaveSection(unittest.TestCase):
    """The capillary-wave section's summary on made-up runs whose series are Prosperetti's curve plus a constant
    offset (so the rms error is the offset, with no sampling error): the observed order with its uncertainty, a fall
    within the uncertainty not resolved, runs to different end times kept apart, and a plain sentence when a model's
    error does not fall."""

    def test_orders_and_a_model_that_does_not_converge(self):
        capillary_wave = cases.load_section("capillary_wave")
        from analytic import prosperetti_amplitude

        def row(model, n, rms, t_end=1.0):
            summary = {"label": f"capillary_wave_{model}_quintic_hdx1.5_n{n}", "model": model, "resolution": str(n),
                       "t_end": str(t_end), "status": "ok", "rms_error": str(rms), "amplitude_t0_error": "1e-4",
                       "trough_time": "", "steps": "10", "wall_seconds": "1", "sigma": "1", "nu": "0.0182574",
                       "a0": "0.01", "rms_doubled_sigma": "0.5"}
            t = np.linspace(0, t_end, 50)
            a = 0.01 * (prosperetti_amplitude(t, 1.0, **capillary_wave.parameters(summary)) + rms)
            return summary, [{"t": str(ti), "amplitude": repr(ai), "max_speed": "0"} for ti, ai in zip(t, a)]
        runs = {(r[0]["label"], float(r[0]["t_end"])): r for r in
                [row("csf", 32, 0.16), row("csf", 64, 0.04), row("stress", 32, 0.5), row("stress", 64, 0.8),
                 row("singularity_free", 32, 0.0402), row("singularity_free", 64, 0.0400),
                 row("csf", 32, 0.2, t_end=2.0)]}
        md, _ = capillary_wave.summary(runs)
        text = "\n".join(md)
        # the uncertainty: a(0)/a0 - 1 = 1e-4 and the box's own error at t_end 1 (no sampling error for an offset);
        # the order log2(0.16 / 0.04) with hypot(u / 0.16, u / 0.04) / log 2
        u = math.hypot(1e-4, capillary_wave.box_error_floor(runs[("capillary_wave_csf_quintic_hdx1.5_n32", 1.0)][0], 1.0))
        order = f"2.00 ± {math.hypot(u / 0.16, u / 0.04) / math.log(2):.2g}"
        self.assertIn(f"| csf | 1 | 64 | 0.0400 ± {u:.2g} | {order} |", text)
        self.assertIn(f"csf (to t = 1): rms error 0.1600 ± {u:.2g}, 0.0400 ± {u:.2g} at 32, 64 per wavelength, converging "
                      f"(orders {order})", text)
        self.assertIn(f"singularity_free (to t = 1): rms error 0.0402 ± {u:.2g}, 0.0400 ± {u:.2g} at 32, 64 per wavelength: "
                      "falling, but not by more than 2 uncertainties everywhere (orders not resolved)", text)
        self.assertIn(f"stress (to t = 1): rms error 0.5000 ± {u:.2g}, 0.8000 ± {u:.2g} at 32, 64 per wavelength: does NOT "
                      "converge", text)
        self.assertIn("csf (to t = 2): rms error 0.2000 ± 0.0037 at 32 per wavelength only", text)


class MadeBy(unittest.TestCase):
    """Each section names the commits of its results, marking dirty and stale ones."""

    def test_commits_counted_and_marked(self):
        tmp = pathlib.Path(tempfile.mkdtemp())
        for name, commit, fingerprint in (("a", "1234567890abcdef", "f" * 16), ("b", "1234567890abcdef", "0" * 16),
                                          ("c", "fedcba0987654321-dirty", "f" * 16)):
            (tmp / name).mkdir()
            (tmp / name / "provenance.json").write_text(json.dumps(
                {"schema": "sphst-study/1", "study": "x", "status": "complete",
                 "provenance": {"git_commit": commit, "physics_fingerprint": fingerprint}}))
        line = make_report.made_by([tmp / "a", tmp / "b", tmp / "c"], "f" * 16)
        self.assertIn("`1234567890` (2 results, 1 current, 1 stale)", line)
        self.assertIn("`fedcba0987`-dirty (1 result, current)", line)
        self.assertIn("-dirty: built from an uncommitted tree", line)
        self.assertEqual(make_report.with_made_by("## T\ntext", line).splitlines()[:3], ["## T", "", line])
        self.assertEqual(make_report.made_by([], "f" * 16), "")


class CaseRegistry(unittest.TestCase):
    """verification/cases: every case folder registered and whole, study names unique, inputs present, every
    section with the one signature."""

    def test_every_case_folder_is_registered_and_whole(self):
        folders = {p.parent.name for p in cases.CASES_DIR.glob("*/case.json")}
        registered = [c.name for c in cases.registered()]
        self.assertEqual(sorted(registered), sorted(folders))
        self.assertEqual(len(registered), len(set(registered)))
        for case in cases.registered():
            self.assertTrue((case.folder / "README.md").exists(), case.name)
            self.assertTrue(case.studies, case.name)

    def test_studies_are_unique_and_their_inputs_exist(self):
        names = [s.name for c in cases.registered() for s in c.studies]
        self.assertEqual(len(names), len(set(names)))
        for study in (s for c in cases.registered() for s in c.studies):
            for path in study.inputs:
                self.assertTrue(pathlib.Path(path).exists(), f"{study.name}: {path}")
            self.assertIn("{dir}", " ".join(study.args), study.name)

    def test_every_section_has_the_one_signature(self):
        import inspect
        for case in (c for c in cases.registered() if c.in_report):
            self.assertEqual(list(inspect.signature(case.section.section).parameters), ["out", "folders"], case.name)

    def test_a_grid_expands_to_its_products(self):
        accuracy = cases.case("accuracy_cost")
        rod = [s for s in accuracy.studies if s.record == "accuracy_cost_equilibrium_rod"]
        self.assertEqual(len(rod), 3 * 4 * 2 * 2)  # models x kernels x hdx x resolutions
        self.assertEqual(sum(s.quick_args is not None for s in rod), 2)
        self.assertIn("accuracy_cost_equilibrium_rod/csf_cubic_hdx1.5_n25", [s.name for s in rod])


if __name__ == "__main__":
    unittest.main()
