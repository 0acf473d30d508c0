"""V1 and V_EF studies that share the takeoff roll (issue 25): the cases of one airplane, mass and
atmosphere fly the roll once, each reject continues from the state at its own first action. The
shared result is the independent run's (brake energy, accelerate-stop distance, peak temperature,
the whole summary) to 1e-9 relative."""
from helpers import rto_conditions
import math

import pytest

pytest.importorskip("jsbsim")

from brake_model.apps.sweep import _batches  # noqa: E402
from brake_model.apps.sweep_cases import run_case, run_cases  # noqa: E402
from brake_model.errors import LiftOffError  # noqa: E402
from brake_model.hosts.jsbsim import run_rto  # noqa: E402
from brake_model.hosts.jsbsim.shared import run_rtos  # noqa: E402
from brake_model.units import KT  # noqa: E402

pytestmark = [pytest.mark.jsbsim, pytest.mark.skipif(not hasattr(__import__("os"), "fork"), reason="no fork")]

#: the summary's keys that are not results (the wall-clock time of the case's own part)
NOT_RESULTS = {"wall_time_s"}


def _rel(a, b) -> float:
    if isinstance(a, (list, tuple)):
        return max(_rel(x, y) for x, y in zip(a, b))
    if not isinstance(a, float):
        return 0.0 if a == b else math.inf
    return abs(a - b) / max(abs(a), 1e-300) if a != b else 0.0


def _same(shared: dict, alone: dict) -> float:
    """The largest relative difference over the summary's results."""
    assert shared.keys() == alone.keys()
    return max(_rel(alone[k], shared[k]) for k in alone if k not in NOT_RESULTS)


def test_shared_roll_equals_the_independent_runs(b737):
    """Five V1s (no engine failure) and two V_EFs below one V1, given out of order: each shared
    reject equals its own run; the rejects from a lower V1 stop sooner (a physical check that
    each branch flew its own case)."""
    v1s = (150.0, 118.0, 134.0, 126.0, 142.0)
    conds = [rto_conditions(mass=60_000.0, v1=v * KT, history=False, hold=False) for v in v1s]
    conds += [rto_conditions(mass=60_000.0, v1=140 * KT, vef=v * KT, history=False, hold=False) for v in (131, 122)]
    shared = run_rtos(b737, conds)
    worst = 0.0
    for c, res in zip(conds, shared):
        alone = run_rto(b737, c).summary
        worst = max(worst, _same(res.summary, alone))
        for k in ("brake_energy_worst_brake_j", "accelerate_stop_distance_m", "peak_brake_temp_c"):
            assert res.summary[k] == pytest.approx(alone[k], rel=1e-9, abs=0.0), k
    assert worst <= 1e-9
    asd = [r.summary["accelerate_stop_distance_m"] for r in shared[:5]]
    assert sorted(asd) == [asd[i] for i in sorted(range(5), key=lambda i: v1s[i])]
    # an engine failure earlier below the same V1: less thrust up to V1, the V1 reached later
    assert shared[6].summary["v1_time_s"] > shared[5].summary["v1_time_s"]


def test_a_group_with_a_hold_and_a_case_of_its_own(b737):
    """The hold after the stop runs in the branch; a case of another mass is a roll of its own;
    a history case runs alone: all as their independent runs."""
    conds = [rto_conditions(mass=60_000.0, v1=v * KT, history=False) for v in (120.0, 132.0)]
    conds.append(rto_conditions(mass=52_000.0, v1=125 * KT, history=False))
    conds.append(rto_conditions(mass=60_000.0, v1=125 * KT, history=True, hold=False))
    shared = run_rtos(b737, conds)
    for c, res in zip(conds, shared):
        alone = run_rto(b737, c)
        assert _same(res.summary, alone.summary) <= 1e-9
    assert shared[3].history is not None and len(shared[3].history) == shared[3].summary["steps"]
    assert shared[0].summary["hold_max_ground_speed_kt"] < 0.5


def test_a_case_that_fails_fails_as_on_its_own(b737):
    """A light airplane at a V1 above its lift-off speed leaves the ground (no rotation is
    commanded): in a shared roll that case reports the error its own run raises, the others of
    the roll their results; a refused case (V_EF above V1) is refused as on its own."""
    ok = rto_conditions(mass=40_000.0, v1=120 * KT, history=False, hold=False)
    high = rto_conditions(mass=40_000.0, v1=200 * KT, history=False, hold=False)
    bad = rto_conditions(mass=40_000.0, v1=120 * KT, vef=125 * KT, history=False, hold=False)
    with pytest.raises(Exception) as alone_high:
        run_rto(b737, high)
    assert isinstance(alone_high.value, LiftOffError) or "did not reach V1" in str(alone_high.value)
    res = run_rtos(b737, [high, ok, bad])
    assert type(res[0]) is type(alone_high.value) and str(res[0]) == str(alone_high.value)
    assert _same(res[1].summary, run_rto(b737, ok).summary) <= 1e-9
    with pytest.raises(Exception) as alone_bad:
        run_rto(b737, bad)
    assert type(res[2]) is type(alone_bad.value) and str(res[2]) == str(alone_bad.value)


def test_a_sweep_batch_shares_the_roll_and_gives_the_rows_of_the_cases_alone():
    """The sweep's JSBSim cases of one mass in one batch: their rows are those of run_case."""
    outputs = ("accelerate_stop_distance_m", "brake_energy_worst_brake_j", "peak_brake_temp_c", "steps")
    base = dict(mass_kg=60_000.0, pressure_altitude_ft=0.0, oat_c=float("nan"), wind_kt=0.0, slope_pct=0.0,
                wear=0.0, brake_temp_c=100.0, surface="dry", vef_kcas=float("nan"))
    batch = [(k, dict(base, v1_kcas=v)) for k, v in enumerate((128.0, 112.0, 120.0))]
    batch.append((3, dict(base, v1_kcas=130.0, vef_kcas=124.0)))
    rows = dict(run_cases("jsbsim", ("B737-400", "best-estimate"), batch, outputs))
    for i, x in batch:
        alone = run_case("jsbsim", ("B737-400", "best-estimate"), x, outputs)
        assert rows[i]["status"] == alone["status"] == "ok"
        for k in outputs:
            assert _rel(alone[k], rows[i][k]) <= 1e-9, k


def test_the_sweep_batches_one_roll_together():
    """Cases of one roll (all inputs but V1 and V_EF alike) go to the same tasks, ordered by
    their first action; two rolls never share a task."""
    base = dict(mass_kg=60_000.0, oat_c=float("nan"), vef_kcas=float("nan"))
    inputs = {i: dict(base, v1_kcas=150.0 - i) for i in range(50)}
    inputs.update({50 + i: dict(base, mass_kg=50_000.0, v1_kcas=120.0 + i) for i in range(10)})
    inputs[60] = dict(base, v1_kcas=140.0, vef_kcas=100.0)
    batches = _batches("jsbsim", list(inputs), inputs, 2)
    assert sorted(i for b in batches for i in b) == list(inputs)
    for b in batches:
        assert len({inputs[i]["mass_kg"] for i in b}) == 1
        firsts = [min(inputs[i]["v1_kcas"], inputs[i]["vef_kcas"]) if inputs[i]["vef_kcas"] == inputs[i]["vef_kcas"]
                  else inputs[i]["v1_kcas"] for i in b]
        assert firsts == sorted(firsts)
    heavy = [b for b in batches if inputs[b[0]]["mass_kg"] == 60_000.0]
    assert 2 <= len(heavy) <= 4 and max(map(len, heavy)) - min(map(len, heavy)) <= 1


def test_a_sweep_case_soaks_as_the_rto_command():
    """A JSBSim sweep case's fuse-plug and indicated-temperature outputs are those of `rto` for the
    same case (the one soak of :func:`heat_soak.after_hottest_brake`: the hottest brake on its own
    share of heat, from the stacks at brakes on); a sweep once soaked the certification-basis energy
    as heat, from the temperature at brake release."""
    import brake_model as bm
    from brake_model.solvers.heat_soak import SOAK_FIELDS
    x = dict(mass_kg=60_000.0, pressure_altitude_ft=0.0, oat_c=float("nan"), wind_kt=0.0, slope_pct=0.0,
             wear=0.0, brake_temp_c=100.0, surface="dry", v1_kcas=140.0, vef_kcas=126.0)
    outputs = SOAK_FIELDS + ("brake_temp_at_brakes_on_c",)
    row = run_case("jsbsim", ("B737-400", "best-estimate"), x, outputs)
    s = bm.rto("B737-400", mass_kg=60_000.0, v1_kcas=140.0, vef_kcas=126.0, brake_temp_c=100.0).summary
    assert row["status"] == "ok", row["error"]
    for k in outputs:
        assert row[k] == s[k] if not isinstance(s[k], float) else _rel(s[k], row[k]) <= 1e-9, k
    # the stacks cooled on the roll: below their temperature at brake release, above the air's
    assert 15.0 < s["brake_temp_at_brakes_on_c"] < 100.0
