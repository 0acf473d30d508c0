"""Write validation/validation.ipynb (committed without outputs) from the cells below; with
``--lab``, start JupyterLab on it instead (``make notebook``): headless, on 127.0.0.1 only (open
the URL it prints), ``--allow-root`` only when run as root (Jupyter refuses root without it),
with this Python's environment (``--dry-run``: print the command, start nothing)."""
import os
import shutil
import sys
from pathlib import Path

CELLS = [
    ("md", "# brake-model: a validation walk-through\n\nThe V_MBE chart (Eq 18), the Table 3 stop with the "
           "analytic and the dynamic models, and a JSBSim rejected takeoff, through the public Python API "
           "(`import brake_model as bm`: the command line's names, units in every keyword and column). "
           "Paper: Daidzic (2017), JATE 6(2) 2-25."),
    ("code", "%matplotlib inline\nimport numpy as np\nimport pandas as pd\n\nimport brake_model as bm\n\n"
             "# the paper's B737-400; 'B737-400:as-computed' is the set as the paper computed Table 3\n"
             "bm.aircraft_list()[0]['id'], bm.__version__"),
    ("md", "## V_MBE against takeoff mass (Figure 4)"),
    ("code", "rows = [dict(pressure_altitude_ft=a, mass_t=m / 1000,\n"
             "            vmbe_keas=bm.vmbe('B737-400', mass_kg=m, pressure_altitude_ft=a).summary['vmbe_keas'])\n"
             "        for a in (0, 3600, 7500) for m in np.arange(40e3, 68.1e3, 2e3)]\nchart = pd.DataFrame(rows)\n"
             "ax = chart.pivot(index='mass_t', columns='pressure_altitude_ft', values='vmbe_keas').plot(ylabel='V_MBE [KEAS]')\n"
             "# the paper's 171.9 KEAS at 68 t, sea level\n"
             "assert abs(chart.query('pressure_altitude_ft == 0 and mass_t == 68').vmbe_keas.item() - 171.9) < 0.05\n"
             "chart.head()"),
    ("md", "## The Table 3 stop: analytic (C11) and dynamic model\n\nThe paper's Figure 7 conditions are "
           "`stop`'s defaults: brakes on at 400 K, the brake's air at 350 K, 100 W/(m^2 K), 5.6 m/s^2."),
    ("code", "case = dict(mass_kg=68_000, brakes_on_gs_mps=87.51)\n"
             "ana = bm.stop('B737-400:as-computed', **case).summary\n"
             "dyn = bm.stop('B737-400:as-computed', **case, model='dynamic', braking='autobrake', history=True)\n"
             "keys = ['stop_time_s', 'braking_distance_ft', 'peak_brake_temp_c']\n"
             "pd.DataFrame({'analytic': [ana[k] for k in keys], 'dynamic': [dyn.summary[k] for k in keys]}, index=keys)"),
    ("code", "ax = dyn.history.plot(x='time_s', y=['brake_temp_0_c'], ylabel='C')\n"
             "assert dyn.summary['energy_balance_rel_error'] < 1e-3"),
    ("md", "## A JSBSim rejected takeoff"),
    ("code", "rto = bm.rto('B737-400', mass_kg=60_000, v1_kcas=130, vef_kcas=126, brake_temp_c=100, physics='paper',\n"
             "             history=True)\n"
             "pd.Series({k: v for k, v in rto.summary.items() if not isinstance(v, (list, dict))})"),
    ("code", "ax = rto.history.plot(x='time_s', y=['ground_speed_mps', 'brake_temp_left0_c'], secondary_y='brake_temp_left0_c')\n"
             "assert rto.summary['energy_balance_rel_error'] < 0.01"),
]


NOTEBOOK = Path(__file__).resolve().parent.parent / "validation" / "validation.ipynb"


def lab_command() -> list[str]:
    """JupyterLab of this environment on the notebook, listening on loopback, no browser."""
    argv = [sys.executable, "-m", "jupyter", "lab", "--ip=127.0.0.1", "--no-browser", str(NOTEBOOK)]
    if hasattr(os, "geteuid") and os.geteuid() == 0:
        argv.insert(-1, "--allow-root")
    return argv


def lab(dry_run: bool) -> None:
    argv = lab_command()
    if dry_run:
        print(" ".join(argv))
        return
    if shutil.which("jupyter-lab", path=str(Path(sys.executable).parent)) is None:
        sys.exit("make_notebook.py: JupyterLab is not in this environment: pip install -e '.[notebook]' "
                 "(make notebook does it once)")
    os.execv(argv[0], argv)          # the server in this process: Ctrl-C stops it


def main() -> None:
    if "--lab" in sys.argv[1:]:
        lab("--dry-run" in sys.argv[1:])
        return
    import nbformat as nbf
    nb = nbf.v4.new_notebook()
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    nb.cells = [nbf.v4.new_markdown_cell(src) if kind == "md" else nbf.v4.new_code_cell(src) for kind, src in CELLS]
    nbf.write(nb, NOTEBOOK)
    print(NOTEBOOK)


if __name__ == "__main__":
    main()
