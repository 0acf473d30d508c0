"""The HTML reports come from Jinja2 templates with autoescaping (issue 23): a report renders its
tables and embedded pictures, and a hostile string in the data shows as text, never as markup."""
import base64
from pathlib import Path
from types import SimpleNamespace

import pandas as pd

HOSTILE = "<script>alert('x')</script>&"
ESCAPED = "&lt;script&gt;"


def _png(path: Path) -> Path:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(2, 2))
    ax.plot([0, 1], [0, 1])
    fig.savefig(path)
    plt.close(fig)
    return path


def test_results_report_escapes_and_embeds(tmp_path):
    from brake_model.apps.report import write_report
    df = pd.DataFrame({"mass_kg": [5e4, 5e4, 6e4, 6e4], "braking_distance_m": [900.0, 800.0, 1000.0, 900.0]})
    results = tmp_path / "hostile <script>alert('x')<b>name.csv"     # the file's name is the page's title
    df.to_csv(results, index=False)
    page = write_report(results, tmp_path / "rep").read_text()
    assert "<script>" not in page and "<b>name" not in page
    assert page.count(ESCAPED) == 2 and "&lt;b&gt;name.csv" in page           # the title and the heading
    assert page.count("<table") == 1 and "<td>braking_distance_m</td>" in page   # the columns' table
    srcs = [s.split('"')[0] for s in page.split('<img src="')[1:]]
    assert srcs and all(s.startswith("data:image/png;base64,") for s in srcs)
    assert base64.b64decode(srcs[0].split(",", 1)[1])[:8] == b"\x89PNG\r\n\x1a\n"


def test_validation_report_escapes_and_embeds(tmp_path):
    from brake_model.apps import validate as V
    row = {"figure": "fig07", "item": HOSTILE, "reference_value": 1.0, "model_value": 1.0, "unit": "-",
           "tolerance": 0.1, "criterion": "within 10 %", "passed": True, "basis": "paper", "known_deviation": "",
           "note": ""}
    summary = pd.DataFrame([row, {**row, "item": "a physics row", "basis": "physics", "passed": False,
                                  "known_deviation": "explained"}])
    png = _png(tmp_path / "fig07.png")
    sections = [("fig07", f"Figure 7 {HOSTILE}", png, f"notes {HOSTILE}", summary.iloc[:1])]
    V._write_reports(tmp_path, SimpleNamespace(aircraft=HOSTILE, quick=True), summary, sections, 1.25)
    page = (tmp_path / "report.html").read_text()
    assert "<script>" not in page and page.count(ESCAPED) >= 5    # aircraft, two tables, title, notes
    assert "1 of 2 rows pass; 1 known deviations; 0 failures." in page and "quick run in 1.2 s" in page
    assert page.count("<table") == 4               # paper rows, physics rows, the section's checks, inconsistencies
    assert f'<img src="data:image/png;base64,{base64.b64encode(png.read_bytes()).decode()}"' in page
    assert all(d.split("(")[0][:40].replace("'", "&#39;") in page for d in V.DEVIATIONS)
    assert (tmp_path / "report.md").read_text().count(HOSTILE) >= 1  # the markdown stays plain text


def test_cooling_schedule_template_escapes(tmp_path):
    from brake_model.templates import render, table
    page = render("cooling_schedule.html.j2", title=HOSTILE, model="point-mass", physics="best-estimate",
                  criterion="fuse plugs", no_special_procedure_max_mftlb="16.0", caution_from="16.0", caution_to="30.0",
                  fuse_plug_melt_from_mftlb="30.0", wind_rule="per 10 kt", taxi_per_mile=0.42, taxi_profile=HOSTILE,
                  tables=[{"title": "adjusted energy", "table": table(pd.DataFrame({"oat_c": [HOSTILE]}))}],
                  version=HOSTILE, assumed=[HOSTILE], calibrated=[], conditions=None)
    assert "<script>" not in page and page.count(ESCAPED) == 6 and "0.42 million ft-lb per brake per statute mile" in page
