"""Checks of the stability map's section (section.py) on a small synthetic map: the cell texts,
the per-axis summary derived from the rows (stable ranges, degraded and blown-up values, the largest
stable fixed dt in multiples of both limits, runs past the capillary limit judged stable), the base
case, shortened runs, and the files reports/section.py writes. Run: /usr/bin/python3 -m unittest verification/cases/stability/test_section.py
"""
import csv
import json
import pathlib
import subprocess
import sys
import tempfile
import unittest

REPORTS = pathlib.Path(__file__).resolve().parents[3] / "reports"
sys.path.insert(0, str(REPORTS))
import cases  # noqa: E402

stability_map = cases.load_section("stability")

COLUMNS = ("axis,value,model,label,sigma,sound_speed,density_ratio,hdx,particles_across,dx,t_end,dt_mode,dt,"
           "dt_over_capillary,dt_over_sound,dt_over_viscous,dt_over_force,status,degraded_reasons,blow_up_step,"
           "blow_up_time,blow_up_particle,blow_up_reason,t_final,steps,ke_early_max,ke_late_max,crossed_final,"
           "width_initial,width_final,pressure_jump,pressure_jump_expected,pressure_jump_error,capillary_number,"
           "wall_seconds").split(",")


def row(axis, value, model, status, sigma=1, c=20, ratio=1, hdx=1.5, k=None, reasons="", step="", t_end=10):
    """One map row; k: a fixed dt of k x the capillary limit (capillary limit 2 x the sound limit)."""
    label = f"{model}_sigma{sigma}_c{c}_ratio{ratio}_hdx{hdx}_t{t_end}" + (f"_dt{k}xcap" if k else "")
    blown = status == "blown_up"
    return {"axis": axis, "value": value, "model": model, "label": label, "sigma": sigma, "sound_speed": c,
            "density_ratio": ratio, "hdx": hdx, "particles_across": 25, "dx": 0.04, "t_end": t_end,
            "dt_mode": "fixed" if k else "auto", "dt": 1e-3, "dt_over_capillary": k or 0.5,
            "dt_over_sound": 2 * k if k else 1, "dt_over_viscous": 0.1, "dt_over_force": 0.1, "status": status,
            "degraded_reasons": reasons, "blow_up_step": step, "blow_up_time": 0.25 if blown else "",
            "blow_up_particle": 7 if blown else "", "blow_up_reason": "speed 20.5 exceeds the sound speed 20" if blown else "",
            "t_final": 0.25 if blown else t_end, "steps": 100, "ke_early_max": 1e-3, "ke_late_max": 1e-4,
            "crossed_final": 0, "width_initial": 0, "width_final": 0, "pressure_jump": 4.4, "pressure_jump_expected": 4,
            "pressure_jump_error": 0.1, "capillary_number": 4e-3, "wall_seconds": 1}


def synthetic_rows():
    rows = []
    for model in ("csf", "stress"):
        rows.append(row("sigma", 0.001, model, "stable", sigma=0.001))
        rows.append(row("sigma", 1, model, "stable"))
        rows.append(row("sigma", 1000, model, "blown_up", sigma=1000, step=12))
        rows.append(row("sound_speed", 20, model, "stable"))
        rows.append(row("sound_speed", 200, model, "stable", c=200, t_end=2))
    rows.append(row("dt_capillary_bound", 0.5, "csf", "stable", sigma=10, k=0.5))
    rows.append(row("dt_capillary_bound", 2, "csf", "stable", sigma=10, k=2))
    rows.append(row("dt_capillary_bound", 8, "csf", "degraded", sigma=10, k=8, reasons="ke_growth;crossed"))
    rows.append(row("dt_capillary_bound", 0.5, "stress", "degraded", sigma=10, k=0.5, reasons="widened"))
    rows.append(row("dt_capillary_bound", 2, "stress", "blown_up", sigma=10, k=2, step=40))
    rows.append(row("dt_capillary_bound", 8, "stress", "blown_up", sigma=10, k=8, step=5))
    return [{k: str(v) for k, v in r.items()} for r in rows]


class CellText(unittest.TestCase):
    def test_each_status(self):
        rows = {r["label"]: r for r in synthetic_rows()}
        self.assertEqual(stability_map.cell_text(rows["csf_sigma1_c20_ratio1_hdx1.5_t10"], 10), "stable, Δp +10.0 %, Ca 4.0e-03")
        self.assertEqual(stability_map.cell_text(rows["csf_sigma10_c20_ratio1_hdx1.5_t10_dt8xcap"], 10),
                         "degraded (KE growth, particles across the interface)")
        self.assertEqual(stability_map.cell_text(rows["stress_sigma1000_c20_ratio1_hdx1.5_t10"], 10),
                         "blown up at step 12, t = 0.25 (speed exceeds the sound speed)")
        self.assertEqual(stability_map.cell_text(rows["csf_sigma1_c200_ratio1_hdx1.5_t2"], 10),
                         "stable, Δp +10.0 %, Ca 4.0e-03 [to t = 2]")
        wide = dict(rows["csf_sigma1_c20_ratio1_hdx1.5_t10"], pressure_jump_error="nan")  # hdx 2.5: R < support
        self.assertEqual(stability_map.cell_text(wide, 10), "stable, Δp n/a (R < support), Ca 4.0e-03")

    def test_unknown_status_is_an_error(self):
        bad = dict(synthetic_rows()[0], status="exploded")
        with self.assertRaises(ValueError):
            stability_map.cell_text(bad, 10)


class Summary(unittest.TestCase):
    def setUp(self):
        self.lines = stability_map.summary(synthetic_rows())
        self.text = "\n".join(self.lines)

    def test_axis_ranges(self):
        sigma = next(l for l in self.lines if "surface tension" in l)
        self.assertIn("csf stable at sigma = 0.001, 1; blown up at 1000", sigma)
        self.assertIn("stress stable at sigma = 0.001, 1; blown up at 1000", sigma)
        sound = next(l for l in self.lines if "sound speed c" in l)
        self.assertIn("csf stable at every c tested (20 to 200)", sound)

    def test_dt_axis(self):
        dt = next(l for l in self.lines if "capillary limit binds" in l)
        self.assertIn("csf stable at dt / capillary limit = 0.5, 2; degraded at 8", dt)
        self.assertIn("stress never stable; degraded at 0.5; blown up at 2, 8", dt)
        largest = next(l for l in self.lines if "Largest fixed dt" in l)
        self.assertIn("csf at 2 x the capillary limit (4 x the sound limit)", largest)
        self.assertIn("stress at none", largest)

    def test_past_the_capillary_limit(self):
        # csf at k = 2 is past the capillary limit and stable: the summary must say so, not claim all failed.
        self.assertIn("Of the 4 runs with a fixed dt above the capillary limit, 1 was judged stable: csf at 2 x capillary", self.text)
        rows = [r for r in synthetic_rows() if not (r["model"] == "csf" and r["value"] == "2")]
        self.assertIn("Every one of the 3 runs with a fixed dt above the capillary limit ended blown up or degraded",
                      "\n".join(stability_map.summary(rows)))


class Section(unittest.TestCase):
    def test_section_and_files(self):
        with tempfile.TemporaryDirectory() as tmp:
            study, out = pathlib.Path(tmp) / "study", pathlib.Path(tmp) / "out"
            study.mkdir()
            rows = synthetic_rows()
            with open(study / "stability_map.csv", "w", newline="") as f:
                writer = csv.DictWriter(f, COLUMNS)
                writer.writeheader()
                writer.writerows(rows)
            with open(study / "stability_series.csv", "w") as f:
                f.write("label,t,kinetic_energy,max_speed,pressure_jump,dividing_radius,crossed,transition_width\n")
                for r in rows:
                    f.write(f"{r['label']},0,0,0,0,0.25,0,0\n{r['label']},1,1e-3,0.1,4,0.25,0,0\n")
            (study / "provenance.json").write_text(json.dumps({"schema": "sphst-study/1", "status": "complete"}))
            subprocess.run([sys.executable, str(REPORTS / "section.py"), "stability", str(out), str(study)], check=True,
                           capture_output=True)
            md = (out / "stability.md").read_text()
            self.assertTrue((out / "stability_map.png").stat().st_size > 0)
        self.assertTrue(md.startswith("## Stability at the extremes\n"))
        self.assertNotIn("Incomplete study", md)
        self.assertIn("base case sigma = 1, c = 20, rho_drop / rho_outer = 1, hdx = 1.5", md)
        self.assertIn("Base case: csf stable, Δp +10.0 %", md)
        self.assertIn("2 cells ran to a shorter time than t = 10", md)
        self.assertIn("| dt / capillary limit | dt / sound limit | dt / viscous limit | csf | stress |", md)
        self.assertIn("| 8 | 16 | 0.1 | degraded (KE growth, particles across the interface) | blown up at step 5", md)
        self.assertIn("![stability map](stability_map.png)", md)

    def test_incomplete_study_is_marked(self):
        md = "\n".join(stability_map.map_section(synthetic_rows(), {"status": "running"}))
        self.assertIn("**Incomplete study** (status: running)", md)


if __name__ == "__main__":
    unittest.main()
