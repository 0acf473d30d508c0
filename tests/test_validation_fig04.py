import importlib.util
import math
from pathlib import Path

import pytest

SPEC = importlib.util.spec_from_file_location("fig04", Path(__file__).parent.parent / "validation" / "fig04_vmbe.py")
fig04 = importlib.util.module_from_spec(SPEC)
SPEC.loader.exec_module(fig04)


def test_figure4_curves(tmp_path):
    df = fig04.data()
    assert set(df["pressure_altitude_ft"]) == {0.0, 3600.0, 7500.0}
    for _, g in df.groupby("pressure_altitude_ft"):
        v = g["vmbe_keas"].to_numpy()
        m = g["mass_kg"].to_numpy()
        assert (v[1:] < v[:-1]).all()                                            # falls with weight
        assert math.log(v[-1] / v[0]) / math.log(m[-1] / m[0]) == pytest.approx(-0.5, abs=1e-9)   # W^-0.50
    sl = df[(df.pressure_altitude_ft == 0) & (df.mass_kg == 68_000)]["vmbe_keas"].item()
    assert sl == pytest.approx(171.9, abs=0.05)       # hand-computed from Eq (17)
    p = fig04.draw(df, tmp_path / "fig04.png")
    assert p.stat().st_size > 10_000
